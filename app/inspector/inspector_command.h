// "Copy as command": the `glyphscope render` line that reproduces a pane's image — the
// zoom and pan become --size and --origin, the rotation or camera, colours, overlays and
// every parameter of the method as --set. Inspector-only overlays (wireframe, field texels)
// have no command-line form and are left out. And the `glyphscope export` arguments of a pane
// (its Export button).
#pragma once
#include <string>
#include <vector>

#include "font_loader.h"
#include "inspector_state.h"
#include "shaping_options.h"

namespace gs::inspector {

/// Single-quotes `s` for a POSIX shell.
std::string shellQuote(const std::string& s);

/// The render line of pane `pane` at `width` × `height` px, drawn with `font`; `--out` is `out`.
/// An overlay the pane's renderer lacks (`available`, by Overlay) is left out, as the view does.
std::string renderCommand(const ui::InspectorState& s, int pane, const Font& font, int width, int height,
                          const OverlayAvailability& available, const std::string& out = "view.png");

/// `glyphscope export`'s arguments for pane `pane` drawn with `font` (an instance of a variable
/// font: doc.variations) and `shaping`: its method and every parameter, the text at the layout's
/// size (its characters and the glyphs its shaping draws), into `outDir`.
std::vector<std::string> exportArgs(const ui::InspectorState& s, int pane, const Font& font,
                                    const ShapingOptions& shaping, const std::string& outDir);
/// "glyphscope export" and the arguments, each quoted for a POSIX shell.
std::string exportCommandLine(const std::vector<std::string>& args);

/// rrggbb of a 0–1 colour (rounded like the view draws it).
std::string hexColour(const std::array<float, 3>& c);

}  // namespace gs::inspector
