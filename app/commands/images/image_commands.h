// The subcommands that write image files (render, reference, compare, export) and the inspector entry.
#pragma once
#include <string>
#include <vector>

namespace gs::cli {

int runRender(const std::vector<std::string>& args, const std::string& commandLine);
int runReference(const std::vector<std::string>& args, const std::string& commandLine);
int runCompare(const std::vector<std::string>& args, const std::string& commandLine);
/// `export`: a method's textures, layout, shaders and manifest as files (app/commands/export/scene_export.h).
int runExport(const std::vector<std::string>& args, const std::string& commandLine);
/// The inspector window; with no display, renders the default comparison headless.
int runInspector(const std::vector<std::string>& args, const std::string& commandLine);

}  // namespace gs::cli
