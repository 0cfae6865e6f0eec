// `glyphscope export`: what a method draws, as files an engine can load. The renderer builds
// the glyphs exactly as it does for drawing; the export then writes its textures as read back
// from the GPU, each glyph's place and metrics as JSON, the shaders as standalone GLSL and a
// manifest from which the export can be made again. Shared by the command (app/export_command)
// and the inspector's Export button; it needs a current GL context and draws nothing.
// README "Export" describes the files.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "font_loader.h"
#include "font_variations.h"
#include "result.h"
#include "settings.h"
#include "shaping_options.h"

namespace gs::cli {

struct ExportRequest {
    std::string fontPath;
    int face = 0;
    std::vector<AxisValue> variations;  // the instance of a variable font (the font given is that instance)
    std::string method;
    Settings settings;                  // used as the manifest writes them (exportSettings)
    std::vector<char32_t> codepoints;   // the characters to export (exportCharset), ascending
    std::string charset;                // how they were asked for, for the manifest: "ascii", "latin1",
                                        // a file or the characters; empty: the characters of `text`
    std::string text;
    ShapingOptions shaping;             // how `text` is shaped: its glyphs besides the characters'
    double sizePx = 48;                 // the intended size: atlas.px=auto's raster size, the hybrids' tiles
    std::string outDir;
    std::string commandLine;            // for the manifest
};

struct ExportSummary {
    std::vector<std::string> files;     // written, relative to the folder
    std::vector<char32_t> missing;      // asked for but not in the font (exported as .notdef)
    int glyphs = 0;                     // distinct glyphs exported
};

/// The characters of `charset` ("ascii": U+0020–U+007E, "latin1": those and U+00A0–U+00FF, a path
/// to an existing file: its characters, else the characters of the string itself) or, when it is
/// empty, of `text`; control characters dropped, ascending, unique. The error is a usage error.
Result<std::vector<char32_t>> exportCharset(const std::string& charset, const std::string& text);

/// `settings` as the manifest records them: every parameter of `method` written by the registry
/// and read back, so that an export and its manifest cannot differ.
Settings exportSettings(const std::string& method, const Settings& settings);

/// `glyphscope export`'s arguments (those after the command's name) as a request, a manifest's
/// (--manifest) read in; `commandLine` goes into the manifest. Every error is a usage error.
/// The command and the inspector's Export button both read their request here.
Result<ExportRequest> readExportRequest(const std::vector<std::string>& args, const std::string& commandLine);

/// Writes the export of `request` with `font` (loaded from request.fontPath with its tolerance)
/// into request.outDir; the folder appears whole or not at all. Every error is a runtime error
/// naming the file, glyph or limit.
Result<ExportSummary> exportMethod(const ExportRequest& request, const std::shared_ptr<const Font>& font);

}  // namespace gs::cli
