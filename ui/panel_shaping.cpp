#include "panel_shaping.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>

namespace gs::ui {

namespace {

/// The document's settings as the value of every axis (the font's defaults where unset).
std::vector<AxisValue> allAxes(const InspectorStatus& status) {
    std::vector<AxisValue> v;
    for (std::size_t i = 0; i < status.axes.size(); ++i)
        v.push_back({status.axes[i].tag, i < status.coords.size() ? status.coords[i] : status.axes[i].defaultValue});
    return v;
}

bool drawAxes(InspectorState& s, const InspectorStatus& status, UiContext& ui) {
    if (status.axes.empty()) return false;
    bool changed = false;
    std::vector<AxisValue> values = allAxes(status);
    // The named instance whose coordinates are drawn, if any.
    std::string current = "(custom)";
    for (const auto& inst : status.instances)
        if (inst.coords == status.coords) current = inst.name;
    ImGui::SetNextItemWidth(-110);
    if (ImGui::BeginCombo("instance", current.c_str())) {
        for (const auto& inst : status.instances) {
            if (ImGui::Selectable(inst.name.c_str(), inst.name == current)) {
                s.doc.variations.clear();
                for (std::size_t i = 0; i < inst.coords.size() && i < status.axes.size(); ++i)
                    s.doc.variations.push_back({status.axes[i].tag, inst.coords[i]});
                changed = true;
            }
            ui.mark("instance=" + inst.name);
        }
        ImGui::EndCombo();
    }
    ui.mark("instance");
    ImGui::SameLine();
    if (ImGui::SmallButton("reset")) {
        changed = !s.doc.variations.empty();
        s.doc.variations.clear();
    }
    ui.mark("instance.default");
    for (std::size_t i = 0; i < status.axes.size(); ++i) {
        const VariationAxis& a = status.axes[i];
        if (a.hidden) continue;
        const std::string id = "axis." + a.tag;
        // While held the slider shows its own value; the instance changes on release (each
        // instance is a font of its own: every renderer rebuilds).
        auto held = ui.editing.find(id);
        float v = static_cast<float>(held != ui.editing.end() ? held->second : values[i].value);
        char label[96];
        std::snprintf(label, sizeof label, "%s %s", a.tag.c_str(), a.name.c_str());
        ImGui::SetNextItemWidth(-110);
        if (ImGui::SliderFloat(label, &v, static_cast<float>(a.minValue), static_cast<float>(a.maxValue), "%.1f"))
            ui.editing[id] = v;
        if (ImGui::IsItemDeactivatedAfterEdit()) {
            ui.editing.erase(id);
            values[i].value = std::clamp(static_cast<double>(v), a.minValue, a.maxValue);
            s.doc.variations = values;
            changed = true;
        }
        ui.mark(id);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s (%s): %g to %g, default %g", a.name.c_str(), a.tag.c_str(), a.minValue, a.maxValue,
                              a.defaultValue);
    }
    return changed;
}

}  // namespace

bool drawShapingControls(InspectorState& s, const InspectorStatus& status, UiContext& ui) {
    bool changed = false;
    ShapingOptions& o = s.doc.shaping;
    ImGui::SetNextItemWidth(-110);
    changed |= ImGui::InputTextWithHint("features", "kern=0,liga=0,smcp", &o.features);
    ui.mark("features");
    ImGui::SetNextItemWidth(60);
    changed |= ImGui::InputTextWithHint("script", "auto", &o.script);
    ui.mark("script");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(60);
    changed |= ImGui::InputTextWithHint("language", "none", &o.language);
    ui.mark("language");
    const char* directions[] = {"auto", "ltr", "rtl"};
    int d = static_cast<int>(o.direction);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo("##direction", &d, directions, 3)) {
        o.direction = static_cast<TextDirection>(d);
        changed = true;
    }
    ui.mark("direction");
    if (!status.shapingError.empty()) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", status.shapingError.c_str());
        ImGui::PopTextWrapPos();
    }
    if (!status.unusedFeatures.empty()) {
        std::string list;
        for (const auto& f : status.unusedFeatures) list += f + " ";
        ImGui::TextColored(ImVec4(1, 0.7f, 0.2f, 1), "not in the font (no effect): %s", list.c_str());
    }
    changed |= drawAxes(s, status, ui);
    return changed;
}

}  // namespace gs::ui
