#include "panel_compare.h"

#include <imgui.h>

#include <string>

namespace gs::ui {

bool drawComparePanel(InspectorState& s, const InspectorStatus& status, UiContext& ui) {
    bool changed = false;
    for (int n : {1, 2, 4}) {
        if (n > 1) ImGui::SameLine();
        std::string label = n == 1 ? "single" : std::to_string(n) + " panes";
        if (ImGui::RadioButton(label.c_str(), s.paneCount == n) && s.paneCount != n) {
            // New panes start as copies of the active one, so a comparison begins from one change.
            for (int i = s.paneCount; i < n; ++i) s.panes[i] = s.panes[s.activePane];
            s.paneCount = n;
            if (s.activePane >= n) s.activePane = 0;
            changed = true;
        }
        ui.mark("panes=" + std::to_string(n));
    }
    if (s.paneCount == 1) return changed;
    ImGui::TextDisabled("camera locked; click a pane (or pick it here) to edit it");
    for (int i = 0; i < s.paneCount; ++i) {
        ImGui::PushID(i);
        if (ImGui::RadioButton("##edit", s.activePane == i)) s.activePane = i;
        ui.mark("pane." + std::to_string(i));
        ImGui::SameLine();
        ImGui::SetNextItemWidth(uiPx(150));
        PaneState& p = s.panes[i];
        if (ImGui::BeginCombo("##m", p.method.c_str())) {
            for (const auto& m : methodList()) {
                if (ImGui::Selectable(m.id.c_str(), m.id == p.method) && m.id != p.method) {
                    p.method = m.id;
                    changed = true;
                }
                ui.mark("pane." + std::to_string(i) + ".method=" + m.id);
            }
            ImGui::EndCombo();
        }
        ui.mark("pane." + std::to_string(i) + ".method");
        ImGui::SameLine();
        ImGui::TextUnformatted(status.panes[i].label.c_str());
        ImGui::PopID();
    }
    return changed;
}

}  // namespace gs::ui
