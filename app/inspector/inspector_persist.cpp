#include "inspector_persist.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace gs::inspector {

using nlohmann::json;

std::string configDir() {
    std::filesystem::path dir;
    if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) dir = std::filesystem::path(x) / "glyphscope";
    else if (const char* h = std::getenv("HOME"); h && *h) dir = std::filesystem::path(h) / ".config" / "glyphscope";
    else return "";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return ec ? "" : dir.string();
}

json stateToJson(const ui::InspectorState& s) {
    json j;
    j["version"] = 1;
    j["doc"] = {{"font", s.doc.fontPath}, {"face", s.doc.face},   {"text", s.doc.text},
                {"size_px", s.doc.sizePx}, {"fg", s.doc.fg},      {"bg", s.doc.bg},
                {"features", s.doc.shaping.features}, {"script", s.doc.shaping.script},
                {"language", s.doc.shaping.language}, {"direction", directionName(s.doc.shaping.direction)},
                {"variations", formatVariations(s.doc.variations)}};
    const ui::ViewState& v = s.view;
    j["view"] = {{"zoom", v.zoom},         {"pan", {v.panX, v.panY}}, {"rotate_deg", v.rotateDeg}, {"world", v.world},
                 {"yaw_deg", v.yawDeg},    {"pitch_deg", v.pitchDeg}, {"distance", v.distance}};
    j["overlays"] = json::object();  // every catalogue row by name: on or off
    for (const auto& o : overlayCatalogue()) j["overlays"][o.name] = s.overlays.has(o.id);
    j["loupe"] = {{"enabled", s.loupe.enabled}, {"radius", s.loupe.radius}, {"pinned", s.loupe.pinned},
                  {"pin", {s.loupe.pinX, s.loupe.pinY}}};
    j["pane_count"] = s.paneCount;
    j["active_pane"] = s.activePane;
    j["panes"] = json::array();
    for (int i = 0; i < ui::kMaxPanes; ++i) {
        // Every registry key, so a pane switched to another method keeps its tuning.
        json params = json::object();
        for (const auto& p : paramRegistry()) params[p.key] = p.get(s.panes[i].settings);
        json used = json::object();
        for (const auto& [k, val] : ui::paneParams(s.panes[i])) used[k] = val;
        j["panes"].push_back({{"method", s.panes[i].method}, {"params", used}, {"all_params", params}});
    }
    j["window"] = {{"width", s.windowW}, {"height", s.windowH}, {"panel_width", s.panelWidth}};
    return j;
}

void stateFromJson(const json& j, ui::InspectorState& s, std::vector<std::string>& warnings) {
    auto get = [&](const json& o, const char* k, auto& out) {
        if (o.is_object() && o.contains(k)) {
            try {
                o.at(k).get_to(out);
            } catch (const json::exception&) {
                warnings.push_back(std::string("saved state: '") + k + "' has the wrong type; kept the default.");
            }
        }
    };
    if (j.contains("doc")) {
        const json& d = j["doc"];
        get(d, "font", s.doc.fontPath);
        get(d, "face", s.doc.face);
        get(d, "text", s.doc.text);
        get(d, "size_px", s.doc.sizePx);
        get(d, "fg", s.doc.fg);
        get(d, "bg", s.doc.bg);
        get(d, "features", s.doc.shaping.features);
        get(d, "script", s.doc.shaping.script);
        get(d, "language", s.doc.shaping.language);
        std::string direction = directionName(s.doc.shaping.direction), variations;
        get(d, "direction", direction);
        if (auto dir = parseDirection(direction); dir.ok()) s.doc.shaping.direction = dir.value();
        else warnings.push_back("saved state: " + dir.error() + " Kept auto.");
        get(d, "variations", variations);
        if (auto v = parseVariations(variations); v.ok()) s.doc.variations = v.value();
        else warnings.push_back("saved state: " + v.error() + " Kept the default instance.");
    }
    if (j.contains("view")) {
        const json& v = j["view"];
        get(v, "zoom", s.view.zoom);
        std::array<double, 2> pan{s.view.panX, s.view.panY};
        get(v, "pan", pan);
        s.view.panX = pan[0], s.view.panY = pan[1];
        get(v, "rotate_deg", s.view.rotateDeg);
        get(v, "world", s.view.world);
        get(v, "yaw_deg", s.view.yawDeg);
        get(v, "pitch_deg", s.view.pitchDeg);
        get(v, "distance", s.view.distance);
    }
    if (j.contains("overlays")) {
        const json& o = j["overlays"];
        for (const auto& row : overlayCatalogue()) {
            bool on = s.overlays.has(row.id);
            get(o, row.name.c_str(), on);
            s.overlays.set(row.id, on);
        }
        // Files saved before the catalogue: the debug view by name, the selector as field channel 1.
        std::string debug;
        get(o, "debug", debug);
        if (const OverlayInfo* v = findOverlay(debug); v && v->kind == OverlayKind::DebugView) s.overlays.set(v->id, true);
        int channel = 0;
        get(o, "field_channel", channel);
        if (channel == 1 && s.overlays.has(Overlay::Field)) s.overlays.set(Overlay::Selector, true);
    }
    if (j.contains("loupe")) {
        const json& l = j["loupe"];
        get(l, "enabled", s.loupe.enabled);
        get(l, "radius", s.loupe.radius);
        get(l, "pinned", s.loupe.pinned);
        std::array<int, 2> pin{s.loupe.pinX, s.loupe.pinY};
        get(l, "pin", pin);
        s.loupe.pinX = pin[0], s.loupe.pinY = pin[1];
        s.loupe.radius = std::clamp(s.loupe.radius, 1, 12);  // the panel's slider range
    }
    get(j, "pane_count", s.paneCount);
    if (s.paneCount != 1 && s.paneCount != 2 && s.paneCount != 4) s.paneCount = 1;
    get(j, "active_pane", s.activePane);
    if (s.activePane < 0 || s.activePane >= s.paneCount) s.activePane = 0;
    if (j.contains("panes") && j["panes"].is_array())
        for (std::size_t i = 0; i < j["panes"].size() && i < ui::kMaxPanes; ++i) {
            const json& p = j["panes"][i];
            std::string method;
            get(p, "method", method);
            if (isMethod(method)) s.panes[i].method = method;
            else if (!method.empty()) warnings.push_back("saved state: method '" + method + "' is not in this build; kept " + s.panes[i].method + ".");
            for (const char* field : {"all_params", "params"})
                if (p.contains(field) && p[field].is_object())
                    for (const auto& [k, val] : p[field].items()) {
                        const ParamSpec* spec = findParam(k);
                        if (!spec || !val.is_string()) continue;
                        auto r = spec->set(s.panes[i].settings, val.get<std::string>());
                        if (!r.ok()) warnings.push_back("saved state: " + r.error());
                    }
        }
    if (j.contains("window")) {
        const json& w = j["window"];
        get(w, "width", s.windowW);
        get(w, "height", s.windowH);
        get(w, "panel_width", s.panelWidth);
    }
}

bool loadState(ui::InspectorState& s, std::string& why) {
    std::string dir = configDir();
    if (dir.empty()) return true;
    std::ifstream in(dir + "/inspector.json");
    if (!in) return true;
    try {
        json j = json::parse(in);
        std::vector<std::string> warnings;
        stateFromJson(j, s, warnings);
        for (const auto& w : warnings) why += w + " ";
        return warnings.empty();
    } catch (const json::exception& e) {
        why = dir + "/inspector.json is not valid JSON (" + e.what() + "); starting from the defaults.";
        return false;
    }
}

bool saveState(const ui::InspectorState& s, std::string& why) {
    std::string dir = configDir();
    if (dir.empty()) {
        why = "no HOME or XDG_CONFIG_HOME: the inspector's settings are not saved.";
        return false;
    }
    std::ofstream out(dir + "/inspector.json");
    out << stateToJson(s).dump(2) << "\n";
    if (!out) {
        why = "could not write " + dir + "/inspector.json.";
        return false;
    }
    return true;
}

}  // namespace gs::inspector
