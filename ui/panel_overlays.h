// The overlays panel: error against the exact reference (with its signed colour scale),
// control and on-curve points, the drawn triangles as wireframe, the distance-field texels,
// and the renderer debug views (regions, cost, bands) where the renderer supports them.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// Full colour of the signed error scale, grey levels (matches `render --overlay error`).
constexpr double kErrorScaleGrey = 64;

/// True when an overlay changed.
bool drawOverlaysPanel(InspectorState& s, const InspectorStatus& status, UiContext& ui);

}  // namespace gs::ui
