// A folder that appears whole or not at all, for `glyphscope export`: files go into a temporary
// folder beside the target and are renamed onto it by commit(); a failure, or destruction before
// commit(), removes the temporary folder. It replaces only an earlier export or an empty folder.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "result.h"

namespace gs::cli {

class ExportFolder {
public:
    /// Creates the temporary folder beside `target` (and `target`'s parents). The error names
    /// the folder: it cannot be created, or `target` exists and is neither empty nor an export
    /// (a folder whose manifest.json says "kind": "glyphscope-export").
    static Result<std::unique_ptr<ExportFolder>> open(const std::string& target);
    ~ExportFolder();
    ExportFolder(const ExportFolder&) = delete;
    ExportFolder& operator=(const ExportFolder&) = delete;

    /// Where file `name` goes (in the temporary folder); records it in files().
    std::string path(const std::string& name);
    Result<void> writeText(const std::string& name, const std::string& text);
    Result<void> writeBytes(const std::string& name, const void* data, std::size_t bytes);
    /// Moves the folder onto the target (an earlier export there is replaced).
    Result<void> commit();

    const std::string& target() const { return target_; }
    /// The files written so far, in order, relative to the folder.
    const std::vector<std::string>& files() const { return files_; }

private:
    ExportFolder() = default;
    std::string target_, temp_;
    std::vector<std::string> files_;
    bool committed_ = false;
};

}  // namespace gs::cli
