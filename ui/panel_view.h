// The view panel: zoom (as screen px per em), pan, 2D rotation, reset, and the world-space
// camera (yaw, pitch, distance) that puts the text on a plane under a perspective view.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// Edits ViewState; a reset goes in `req`.
void drawViewPanel(InspectorState& s, UiRequests& req, UiContext& ui);

/// Zoom limits: 4 to 8000 screen px per em.
double minZoom(const InspectorState& s);
double maxZoom(const InspectorState& s);

}  // namespace gs::ui
