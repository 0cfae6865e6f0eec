// The pixel loupe: the pixels around the cursor magnified, as rendered, as the exact
// reference, and their signed error, with the values of the centre pixel and the method's
// own value there (distance, winding number). The app samples; this only draws.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// The loupe's settings inside the side panel.
void drawLoupePanel(InspectorState& s, UiContext& ui);

/// The floating loupe window (when enabled).
void drawLoupeWindow(InspectorState& s, const InspectorStatus& status, UiContext& ui);

}  // namespace gs::ui
