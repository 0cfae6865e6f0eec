// "Copy as command": the `glyphscope render` line that reproduces a pane's image — the
// zoom and pan become --size and --origin, the rotation or camera, colours, overlays and
// every parameter of the method as --set. Inspector-only overlays (wireframe, field texels)
// have no command-line form and are left out.
#pragma once
#include <string>

#include "font_loader.h"
#include "inspector_state.h"

namespace gs::inspector {

/// Single-quotes `s` for a POSIX shell.
std::string shellQuote(const std::string& s);

/// The render line of pane `pane` at `width` × `height` px, drawn with `font`; `--out` is `out`.
/// An overlay the pane's renderer lacks (`available`, by Overlay) is left out, as the view does.
std::string renderCommand(const ui::InspectorState& s, int pane, const Font& font, int width, int height,
                          const OverlayAvailability& available, const std::string& out = "view.png");

/// rrggbb of a 0–1 colour (rounded like the view draws it).
std::string hexColour(const std::array<float, 3>& c);

}  // namespace gs::inspector
