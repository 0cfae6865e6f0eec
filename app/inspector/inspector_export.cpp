// The inspector's Export button: `glyphscope export` of the active pane, in process. Its
// arguments are the ones the command would be given (inspector_command.h exportArgs), read by
// the command's own reader, so the folder holds the files the command writes; the manifest
// records the command line. The font is the pane's (the same file, face, tolerance and
// instance the command loads); the build runs on the UI thread, in the window's GL context.
#include <ctime>
#include <filesystem>

#include "inspector_app.h"
#include "inspector_command.h"
#include "scene_export.h"
#include "text_layout.h"

namespace gs::inspector {

Result<std::string> InspectorApp::exportActivePane(const std::string& dir) {
    const int a = state_.activePane;
    std::shared_ptr<const Font> shown = paneFont(a);
    if (!shown) return makeError("export: the pane has no font to export (" + status_.fontError + ").");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    std::string base = dir + "/export-" + state_.panes[a].method + "-" + stamp, out = base;
    for (int n = 2; std::filesystem::exists(out); ++n) out = base + "-" + std::to_string(n);

    const std::vector<std::string> args = exportArgs(state_, a, *shown, shaping(), out);
    auto request = cli::readExportRequest(args, exportCommandLine(args));
    if (!request.ok()) return makeError(request.error());
    const cli::ExportRequest& r = request.value();
    auto font = loadFont(r.fontPath, r.face, outlineToleranceEm(r.settings.font), r.variations);
    if (!font.ok()) return makeError(font.error());
    auto summary = cli::exportMethod(r, font.value());
    if (!summary.ok()) return makeError(summary.error());
    std::string missing;
    for (char32_t c : summary.value().missing) missing += encodeUtf8(c);
    note("exported " + r.method + " (" + std::to_string(summary.value().glyphs) + " glyphs, " +
         std::to_string(summary.value().files.size()) + " files) to " + out +
         (missing.empty() ? "" : "; the font lacks '" + missing + "' (.notdef)"));
    return out;
}

}  // namespace gs::inspector
