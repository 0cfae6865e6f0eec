// The method panel: the method list and every registry parameter of the active pane's
// method, with its units and range. Methods and parameters come from settings.h alone.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// True when the active pane's method or a parameter changed.
bool drawMethodPanel(InspectorState& s, const InspectorStatus& status, UiContext& ui);

/// Shows a pane's build state: a progress indicator while building, the last failure in red.
void drawPaneStatusLine(const PaneStatus& p);

}  // namespace gs::ui
