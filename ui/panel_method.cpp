#include "panel_method.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "param_widget.h"

namespace gs::ui {

void drawPaneStatusLine(const PaneStatus& p) {
    // Always one frame-high line, building or not, so the widgets below never move while a
    // build runs off the UI thread (the view keeps the last state until it is done).
    if (p.building) {
        const char* spin = "|/-\\";
        char overlay[256];
        std::snprintf(overlay, sizeof overlay, "%c building %s: %s %.0f%% (%.1f s)",
                      spin[static_cast<int>(ImGui::GetTime() * 8) % 4], p.label.c_str(),
                      p.buildStage.empty() ? "starting" : p.buildStage.c_str(), 100 * p.buildFraction, p.buildSeconds);
        ImGui::PushStyleColor(ImGuiCol_PlotHistogram, ImVec4(0.25f, 0.55f, 0.85f, 1));
        ImGui::ProgressBar(static_cast<float>(p.buildFraction), ImVec2(-1, 0), overlay);
        ImGui::PopStyleColor();
    } else {
        ImGui::AlignTextToFramePadding();
        if (p.builds > 0) ImGui::TextDisabled("built in %.0f ms", p.rebuildMs);
        else ImGui::TextDisabled("not built");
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
