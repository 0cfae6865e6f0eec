#include "export_folder.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

namespace gs::cli {

namespace fs = std::filesystem;

namespace {

bool isExport(const fs::path& dir) {
    std::ifstream in(dir / "manifest.json");
    if (!in) return false;
    auto j = nlohmann::json::parse(in, nullptr, false);
    return j.is_object() && j.value("kind", "") == "glyphscope-export";
}

std::string reason(const std::error_code& ec) { return ec.message(); }

}  // namespace

Result<std::unique_ptr<ExportFolder>> ExportFolder::open(const std::string& target) {
    if (target.empty()) return makeError("export: --out is empty.");
    fs::path t = fs::path(target).lexically_normal();
    if (t.filename().empty()) t = t.parent_path();
    std::error_code ec;
    if (fs::exists(t, ec)) {
        if (!fs::is_directory(t, ec)) return makeError("export: " + t.string() + " exists and is not a folder.");
        if (!fs::is_empty(t, ec) && !isExport(t))
            return makeError("export: " + t.string() +
                             " exists and is not an earlier export (no manifest.json of kind glyphscope-export); "
                             "give a new or empty folder.");
    }
    fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
    fs::create_directories(parent, ec);
    if (ec) return makeError("export: cannot create " + parent.string() + ": " + reason(ec) + ".");
    std::unique_ptr<ExportFolder> f(new ExportFolder());
    f->target_ = t.string();
    f->temp_ = (parent / ("." + t.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
    fs::remove_all(f->temp_, ec);
    if (!fs::create_directory(f->temp_, ec) || ec)
        return makeError("export: cannot write in " + parent.string() + ": " +
                         (ec ? reason(ec) : std::string("the temporary folder exists")) + ".");
    return f;
}

ExportFolder::~ExportFolder() {
    if (committed_ || temp_.empty()) return;
    std::error_code ec;
    fs::remove_all(temp_, ec);
}

std::string ExportFolder::path(const std::string& name) {
    files_.push_back(name);
    return (fs::path(temp_) / name).string();
}

Result<void> ExportFolder::writeBytes(const std::string& name, const void* data, std::size_t bytes) {
    std::string p = path(name);
    std::ofstream out(p, std::ios::binary);
    if (!out) return makeError("export: " + p + " cannot be written.");
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    out.close();
    if (!out) return makeError("export: writing " + p + " failed.");
    return {};
}

Result<void> ExportFolder::writeText(const std::string& name, const std::string& text) {
    return writeBytes(name, text.data(), text.size());
}

Result<void> ExportFolder::commit() {
    std::error_code ec;
    fs::path old;
    if (fs::exists(target_, ec)) {
        old = fs::path(temp_).string() + ".old";
        fs::remove_all(old, ec);
        fs::rename(target_, old, ec);
        if (ec) return makeError("export: cannot replace " + target_ + ": " + reason(ec) + ".");
    }
    fs::rename(temp_, target_, ec);
    if (ec) {
        std::error_code back;
        if (!old.empty()) fs::rename(old, target_, back);
        return makeError("export: cannot move the export onto " + target_ + ": " + reason(ec) + ".");
    }
    committed_ = true;
    if (!old.empty()) fs::remove_all(old, ec);
    return {};
}

}  // namespace gs::cli
