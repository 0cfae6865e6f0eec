// The compare panel: one, two or four panes, each with its own method and parameters, the
// same text and one locked camera; picks which pane the method panel edits.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// True when the pane count or a pane's method changed.
bool drawComparePanel(InspectorState& s, const InspectorStatus& status, UiContext& ui);

}  // namespace gs::ui
