// The screenshot panel: save the view (F12) as PNG with a JSON of every setting beside it,
// "copy as command": the `glyphscope render` line that reproduces the active pane, and
// "Export": the `glyphscope export` of the active pane (app/inspector/inspector_export.cpp).
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

void drawScreenshotPanel(const InspectorStatus& status, UiRequests& req, UiContext& ui);

}  // namespace gs::ui
