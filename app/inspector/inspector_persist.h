// The inspector's state as JSON: saved between runs (settings and window layout, under
// $XDG_CONFIG_HOME/glyphscope or ~/.config/glyphscope) and written beside every screenshot.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "inspector_state.h"

namespace gs::inspector {

/// The config directory (created on demand); empty when neither variable gives one.
std::string configDir();

nlohmann::json stateToJson(const ui::InspectorState& s);
/// Reads what it recognises; a bad method or value keeps the default and is listed in `warnings`.
void stateFromJson(const nlohmann::json& j, ui::InspectorState& s, std::vector<std::string>& warnings);

/// Loads configDir()/inspector.json into `s` when present; false (with `why`) on a broken file.
bool loadState(ui::InspectorState& s, std::string& why);
/// Saves `s` to configDir()/inspector.json; false (with `why`) when it cannot.
bool saveState(const ui::InspectorState& s, std::string& why);

}  // namespace gs::inspector
