// The stats panel: per pane, the time of the text draw (GPU timer query, or CPU time on a
// software renderer, labelled so), glyph count, build time, GPU memory, draw calls, and how far
// the quadratics drawn are from a CFF font's cubics.
#pragma once
#include "inspector_state.h"

namespace gs::ui {

void drawStatsPanel(const InspectorState& s, const InspectorStatus& status);

}  // namespace gs::ui
