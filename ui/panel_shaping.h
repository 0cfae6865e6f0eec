// The text panel's shaping and variation controls: OpenType features, script, language and
// direction as typed (checked by the app, the reason shown), a variable font's axes as sliders
// and its named instances as a menu. Edits DocumentState only.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// True when the shaping options or the instance changed.
bool drawShapingControls(InspectorState& s, const InspectorStatus& status, UiContext& ui);

}  // namespace gs::ui
