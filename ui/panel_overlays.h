// The overlays panel: a checkbox per composite or inspector-only row of the overlay catalogue
// (the error with its signed colour scale), and the renderer debug views as one choice; each
// enabled where a shown pane's method has what it needs.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// Full colour of the signed error scale, grey levels (matches `render --overlay error`).
constexpr double kErrorScaleGrey = 64;

/// True when an overlay changed.
bool drawOverlaysPanel(InspectorState& s, const InspectorStatus& status, UiContext& ui);

}  // namespace gs::ui
