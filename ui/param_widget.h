// One widget per registry parameter, built from its ParamSpec alone (kind, range, choices,
// unit, default), so methods added to the registry appear in the inspector with no UI code.
#pragma once
#include <string>
#include <vector>

#include "settings.h"
#include "ui_context.h"

namespace gs::ui {

/// What a ParamSpec allows, as a widget shows it: named values and/or one numeric interval.
struct ParamShape {
    std::vector<std::string> names;  // e.g. {"avg", "ss", "wa"} or {"auto"}
    bool hasRange = false;
    double lo = 0, hi = 0;
    bool integer = false;            // whole numbers only
    bool logarithmic = false;        // the interval spans more than 50×
};
ParamShape shapeOf(const ParamSpec& p);

/// Draws the widget of `p` editing `s`; returns true when a new value was applied.
/// A refused value leaves `s` unchanged and its reason in ui.paramErrors.
bool drawParam(const ParamSpec& p, Settings& s, UiContext& ui, const std::string& idPrefix);

}  // namespace gs::ui
