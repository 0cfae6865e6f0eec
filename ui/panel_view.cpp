#include "panel_view.h"

#include <imgui.h>

#include <algorithm>

namespace gs::ui {

double minZoom(const InspectorState& s) { return 4.0 / s.doc.sizePx; }
double maxZoom(const InspectorState& s) { return 8000.0 / s.doc.sizePx; }

void drawViewPanel(InspectorState& s, UiRequests& req, UiContext& ui) {
    ViewState& v = s.view;
    float pxPerEm = static_cast<float>(displayPxPerEm(s));
    ImGui::SetNextItemWidth(-uiPx(110));
    if (ImGui::SliderFloat("screen px/em", &pxPerEm, 4, 8000, "%.1f", ImGuiSliderFlags_Logarithmic)) {
        v.zoom = std::clamp(pxPerEm / s.doc.sizePx, minZoom(s), maxZoom(s));
        ui.zoomTarget = 0;
    }
    ui.mark("zoom");
    ImGui::Text("zoom %.3g×; wheel zooms at the cursor, drag pans", v.zoom);
    float pan[2] = {static_cast<float>(v.panX), static_cast<float>(v.panY)};
    ImGui::SetNextItemWidth(-uiPx(110));
    if (ImGui::DragFloat2("pan px", pan, 1.0f)) v.panX = pan[0], v.panY = pan[1];
    ui.mark("pan");
    if (ImGui::Button("Reset view (R)")) req.resetView = true;
    ui.mark("reset");
    ImGui::SameLine();
    if (ImGui::Button("Fit text (F)")) req.fitView = true;
    ui.mark("fit");
    ImGui::BeginDisabled(v.world);
    float rot = static_cast<float>(v.rotateDeg);
    ImGui::SetNextItemWidth(-uiPx(110));
    if (ImGui::SliderFloat("rotate deg", &rot, -180, 180, "%.1f")) v.rotateDeg = rot;
    ui.mark("rotate");
    ImGui::EndDisabled();
    ImGui::Checkbox("world space (perspective camera)", &v.world);
    ui.mark("world");
    ImGui::BeginDisabled(!v.world);
    float yaw = static_cast<float>(v.yawDeg), pitch = static_cast<float>(v.pitchDeg), dist = static_cast<float>(v.distance);
    ImGui::SetNextItemWidth(-uiPx(110));
    if (ImGui::SliderFloat("yaw deg", &yaw, -85, 85, "%.1f")) v.yawDeg = yaw;
    ui.mark("yaw");
    ImGui::SetNextItemWidth(-uiPx(110));
    if (ImGui::SliderFloat("pitch deg", &pitch, -85, 85, "%.1f")) v.pitchDeg = pitch;
    ui.mark("pitch");
    ImGui::SetNextItemWidth(-uiPx(110));
    if (ImGui::SliderFloat("distance", &dist, 0.2f, 20, "%.2f", ImGuiSliderFlags_Logarithmic)) v.distance = dist;
    ui.mark("distance");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("in pane heights");
    ImGui::EndDisabled();
}

}  // namespace gs::ui
