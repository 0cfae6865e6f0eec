#include "param_widget.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace gs::ui {

namespace {

std::string fmt(double x) {
    char b[64];
    std::snprintf(b, sizeof b, "%g", x);
    return b;
}

bool apply(const ParamSpec& p, Settings& s, UiContext& ui, const std::string& value) {
    Settings trial = s;
    auto r = p.set(trial, value);
    if (!r.ok()) {
        ui.paramErrors[p.key] = r.error();
        return false;
    }
    ui.paramErrors.erase(p.key);
    bool changed = p.get(trial) != p.get(s);
    s = trial;
    return changed;
}

// Where a slider starts when its named value ("auto") is switched off: the geometric middle.
double typicalValue(const ParamShape& shape) {
    double v = shape.lo > 0 ? std::sqrt(shape.lo * shape.hi) : 0.5 * (shape.lo + shape.hi);
    return shape.integer ? std::round(v) : v;
}

}  // namespace

ParamShape shapeOf(const ParamSpec& p) {
    ParamShape shape;
    if (p.kind == ParamKind::Choice) {
        shape.names = p.choices;
        return shape;
    }
    if (p.orAuto) shape.names.push_back("auto");
    shape.hasRange = true;
    shape.lo = p.lo;
    shape.hi = p.hi;
    shape.integer = p.kind == ParamKind::Integer;
    shape.logarithmic = shape.lo > 0 && shape.hi / shape.lo > 50;
    return shape;
}

bool drawParam(const ParamSpec& p, Settings& s, UiContext& ui, const std::string& idPrefix) {
    ParamShape shape = shapeOf(p);
    std::string id = idPrefix + p.key;
    std::string current = p.get(s);
    bool changed = false;
    ImGui::PushID(id.c_str());
    std::string label = p.key + (p.unit.empty() ? "" : " [" + p.unit + "]");
    ImGui::TextUnformatted(label.c_str());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\nrange %s, default %s", p.meaning.c_str(), p.rangeText().c_str(), p.defaultValue.c_str());
    ImGui::SetNextItemWidth(-uiPx(60));
    if (!shape.hasRange) {
        if (ImGui::BeginCombo("##v", current.c_str())) {
            for (const auto& name : shape.names) {
                bool selected = name == current;
                if (ImGui::Selectable(name.c_str(), selected)) changed = apply(p, s, ui, name) || changed;
                ui.mark(id + "=" + name);
            }
            ImGui::EndCombo();
        }
        ui.mark(id);
    } else {
        // A named value (e.g. "auto") is a checkbox beside the slider.
        bool named = false;
        for (const auto& name : shape.names) named = named || name == current;
        ImGui::BeginDisabled(named);
        auto held = ui.editing.find(p.key);
        double value = held != ui.editing.end() ? held->second : (named ? typicalValue(shape) : p.read(s));
        ImGuiSliderFlags flags = shape.logarithmic ? ImGuiSliderFlags_Logarithmic : 0;
        bool edited = false;
        if (shape.integer) {
            int v = static_cast<int>(std::lround(value));
            edited = ImGui::SliderInt("##v", &v, static_cast<int>(shape.lo), static_cast<int>(shape.hi), "%d", flags);
            value = v;
        } else {
            float v = static_cast<float>(value);
            edited = ImGui::SliderFloat("##v", &v, static_cast<float>(shape.lo), static_cast<float>(shape.hi), "%.4g",
                                        flags);
            value = v;
        }
        ui.mark(id);
        if (ImGui::IsItemActive()) ui.editing[p.key] = value;
        bool release = ImGui::IsItemDeactivated();
        if ((edited && ui.liveParams) || release) {
            // Sliders work in float; round to what the value shows so the state reads cleanly.
            char b[64];
            std::snprintf(b, sizeof b, shape.integer ? "%.0f" : "%.4g", value);
            changed = apply(p, s, ui, b) || changed;
        }
        if (release) ui.editing.erase(p.key);
        ImGui::EndDisabled();
        for (const auto& name : shape.names) {
            ImGui::SameLine();
            bool on = name == current;
            if (ImGui::Checkbox(name.c_str(), &on))
                changed = apply(p, s, ui, on ? name : fmt(typicalValue(shape))) || changed;
            ui.mark(id + "=" + name);
        }
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("def")) changed = apply(p, s, ui, p.defaultValue) || changed;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("back to the default, %s", p.defaultValue.c_str());
    auto err = ui.paramErrors.find(p.key);
    if (err != ui.paramErrors.end()) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", err->second.c_str());
    ImGui::PopID();
    return changed;
}

}  // namespace gs::ui
