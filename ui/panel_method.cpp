#include "panel_method.h"

#include <imgui.h>

#include <cmath>

#include "param_widget.h"

namespace gs::ui {

void drawPaneStatusLine(const PaneStatus& p) {
    if (p.building) {
        const char* spin = "|/-\\";
        ImGui::TextColored(ImVec4(0.4f, 0.8f, 1, 1), "building %s %c", p.label.c_str(),
                           spin[static_cast<int>(ImGui::GetTime() * 8) % 4]);
    }
    if (!p.error.empty()) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", p.error.c_str());
        if (!p.builtMethod.empty())
            ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "showing the last good state (%s).", p.builtMethod.c_str());
        ImGui::PopTextWrapPos();
    }
}

bool drawMethodPanel(InspectorState& s, const InspectorStatus& status, UiContext& ui) {
    bool changed = false;
    PaneState& pane = s.panes[s.activePane];
    if (s.paneCount > 1) ImGui::Text("editing pane %d of %d", s.activePane + 1, s.paneCount);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##method", pane.method.c_str())) {
        for (const auto& m : methodList()) {
            std::string item = m.id + "  (thesis " + m.thesis + ")";
            if (ImGui::Selectable(item.c_str(), m.id == pane.method) && m.id != pane.method) {
                pane.method = m.id;
                changed = true;
            }
            ui.mark("method=" + m.id);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m.description.c_str());
        }
        ImGui::EndCombo();
    }
    ui.mark("method");
    for (const auto& m : methodList())
        if (m.id == pane.method) ImGui::TextWrapped("%s", m.description.c_str());
    const PaneStatus& ps = status.panes[s.activePane];
    drawPaneStatusLine(ps);
    ImGui::Checkbox("apply while dragging", &ui.liveParams);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("off: a slider applies when released (for slow builds)");
    ImGui::Separator();
    std::string prefix = "param." + std::to_string(s.activePane) + ".";
    for (const auto& key : paramsOf(pane.method)) {
        const ParamSpec* p = findParam(key);
        if (p && drawParam(*p, pane.settings, ui, prefix)) changed = true;
    }
    return changed;
}

}  // namespace gs::ui
