// The text panel: font picker (fonts/, a typed path, a dropped file), the text, its size,
// shaping options and a variable font's instance (panel_shaping), and colours. Edits DocumentState; a font path goes to the app as a request.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// True when the document changed (text, size, shaping, instance, colours); a new font path goes in `req`.
bool drawTextPanel(InspectorState& s, const InspectorStatus& status, UiRequests& req, UiContext& ui);

}  // namespace gs::ui
