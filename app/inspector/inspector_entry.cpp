// The inspector's entry: with a display, the window (app/inspector/inspector.cpp); without one, the
// default comparison rendered headless into screenshots/, and its path printed.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "commands.h"
#include "image_commands.h"

namespace gs::cli {

int runInspectorWindow(const std::vector<std::string>& args, const std::string& commandLine);

int runInspector(const std::vector<std::string>& args, const std::string& commandLine) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display && *display) || (wayland && *wayland)) return runInspectorWindow(args, commandLine);
    std::string dir = std::string(GS_SOURCE_DIR) + "/screenshots";
    std::filesystem::create_directories(dir);
    std::string out = dir + "/compare-default.png";
    std::fprintf(stderr, "glyphscope: no display; rendering the default comparison headless.\n");
    return runCompare({"--font", std::string(GS_SOURCE_DIR) + "/fonts/OpenSans-Regular.ttf", "--methods", "all",
                       "--out", out},
                      commandLine);
}

}  // namespace gs::cli
