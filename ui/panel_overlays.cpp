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
    changed |= ImGui::Checkbox("error vs exact reference", &o.error);
    ui.mark("overlay.error");
    if (o.error) {
        drawErrorScale();
        for (int i = 0; i < s.paneCount; ++i)
            if (status.panes[i].errorRmse >= 0)
                ImGui::Text("pane %d: RMSE %.3f grey levels", i + 1, status.panes[i].errorRmse);
    }
    changed |= ImGui::Checkbox("control (red) and on-curve (green) points", &o.points);
    ui.mark("overlay.points");
    changed |= ImGui::Checkbox("detected corners (orange)", &o.corners);
    ui.mark("overlay.corners");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("joints sharper than the pane's threshold: msdf.angle for msdf, hybrid.theta_max otherwise");
    changed |= ImGui::Checkbox("drawn triangles (quads, tiles, corner triangles)", &o.wireframe);
    ui.mark("overlay.wireframe");
    const PaneStatus& active = status.panes[s.activePane];
    ImGui::BeginDisabled(!active.hasField && !o.field);
    changed |= ImGui::Checkbox("distance-field texels", &o.field);
    ui.mark("overlay.field");
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the SDF/MSDF texture itself (the hybrids' SDF too), nearest-sampled, in place of the text");
    // The hybrids' second field: where combined shading and the error hybrid pick Slug.
    ImGui::SameLine();
    ImGui::BeginDisabled(!o.field || (!active.hasSelector && o.fieldChannel == 0));
    bool selector = o.fieldChannel == 1;
    if (ImGui::Checkbox("selector", &selector)) {
        o.fieldChannel = selector ? 1 : 0;
        changed = true;
    }
    ui.mark("overlay.selector");
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("hybrid-combined: the corner selector (grey); hybrid-error: its three scales as red, green, blue; Slug above 1/2");
    ImGui::TextUnformatted("renderer debug view");
    const char* names[] = {"none", "regions", "cost", "bands"};
    const DebugView views[] = {DebugView::None, DebugView::Regions, DebugView::Cost, DebugView::Bands};
    for (int i = 0; i < 4; ++i) {
        bool any = false;
        for (int p = 0; p < s.paneCount; ++p) any = any || status.panes[p].supports[i];
        if (i) ImGui::SameLine();
        ImGui::BeginDisabled(!any && o.debug != views[i]);
        if (ImGui::RadioButton(names[i], o.debug == views[i]) && o.debug != views[i]) {
            o.debug = views[i];
            changed = true;
        }
        ui.mark(std::string("overlay.debug=") + names[i]);
        ImGui::EndDisabled();
    }
    if (o.debug != DebugView::None && !active.supports[static_cast<int>(o.debug)])
        ImGui::TextDisabled("%s does not have this view", s.panes[s.activePane].method.c_str());
    return changed;
}

}  // namespace gs::ui
