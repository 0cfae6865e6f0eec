#include "panel_overlays.h"

#include <imgui.h>

namespace gs::ui {

namespace {

// The error legend: blue (too dark) ← white → red (too light), ±kErrorScaleGrey.
void drawErrorScale() {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    ImVec2 p = ImGui::GetCursorScreenPos();
    float w = ImGui::GetContentRegionAvail().x, h = 12;
    dl->AddRectFilledMultiColor(p, ImVec2(p.x + w / 2, p.y + h), IM_COL32(0, 0, 255, 255), IM_COL32(255, 255, 255, 255),
                                IM_COL32(255, 255, 255, 255), IM_COL32(0, 0, 255, 255));
    dl->AddRectFilledMultiColor(ImVec2(p.x + w / 2, p.y), ImVec2(p.x + w, p.y + h), IM_COL32(255, 255, 255, 255),
                                IM_COL32(255, 0, 0, 255), IM_COL32(255, 0, 0, 255), IM_COL32(255, 255, 255, 255));
    ImGui::Dummy(ImVec2(w, h));
    ImGui::Text("-%.0f (too dark)", kErrorScaleGrey);
    ImGui::SameLine(w / 2 - 4);
    ImGui::TextUnformatted("0");
    ImGui::SameLine(w - 110);
    ImGui::Text("+%.0f (too light)", kErrorScaleGrey);
}

}  // namespace

bool drawOverlaysPanel(InspectorState& s, const InspectorStatus& status, UiContext& ui) {
    OverlayState& o = s.overlays;
    bool changed = false;
    const PaneStatus& active = status.panes[s.activePane];
    // Whether any shown pane's method has what the overlay needs.
    auto anyPane = [&](Overlay id) {
        for (int p = 0; p < s.paneCount; ++p)
            if (status.panes[p].available[static_cast<std::size_t>(id)]) return true;
        return false;
    };
    // The composites and inspector-only overlays as checkboxes, in catalogue order.
    for (const auto& row : overlayCatalogue()) {
        if (row.kind == OverlayKind::DebugView) continue;
        bool on = o.has(row.id);
        ImGui::BeginDisabled(row.needs != OverlayNeeds::Nothing && !anyPane(row.id) && !on);
        if (ImGui::Checkbox(row.label.c_str(), &on)) {
            o.set(row.id, on);
            changed = true;
        }
        ui.mark("overlay." + row.name);
        ImGui::EndDisabled();
        if (!row.tooltip.empty() && ImGui::IsItemHovered())
            ImGui::SetTooltip("%s", row.tooltip.c_str());
        if (row.id == Overlay::Error && on) {
            drawErrorScale();
            for (int i = 0; i < s.paneCount; ++i)
                if (status.panes[i].errorRmse >= 0)
                    ImGui::Text("pane %d: RMSE %.3f grey levels", i + 1, status.panes[i].errorRmse);
        }
    }
    // The renderer debug views: one at a time, or none.
    ImGui::TextUnformatted("renderer debug view");
    const DebugView current = o.debugView();
    if (ImGui::RadioButton("none", current == DebugView::None) && current != DebugView::None) {
        for (const auto& row : overlayCatalogue())
            if (row.kind == OverlayKind::DebugView) o.set(row.id, false);
        changed = true;
    }
    ui.mark("overlay.debug=none");
    for (const auto& row : overlayCatalogue()) {
        if (row.kind != OverlayKind::DebugView) continue;
        ImGui::SameLine();
        bool on = o.has(row.id);
        ImGui::BeginDisabled(!anyPane(row.id) && !on);
        if (ImGui::RadioButton(row.label.c_str(), on) && !on) {
            o.set(row.id, true);
            changed = true;
        }
        ui.mark("overlay.debug=" + row.name);
        ImGui::EndDisabled();
        if (!row.tooltip.empty() && ImGui::IsItemHovered())
            ImGui::SetTooltip("%s", row.tooltip.c_str());
    }
    for (const auto& row : overlayCatalogue())
        if (o.has(row.id) && row.needs != OverlayNeeds::Nothing && !active.available[static_cast<std::size_t>(row.id)])
            ImGui::TextDisabled("%s does not have the %s view", s.panes[s.activePane].method.c_str(), row.name.c_str());
    return changed;
}

}  // namespace gs::ui
