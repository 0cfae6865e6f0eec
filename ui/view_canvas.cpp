#include "view_canvas.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "panel_view.h"

namespace gs::ui {

void paneToZoomSpace(const InspectorState& s, double paneW, double paneH, double& x, double& y) {
    if (s.view.world) {
        // The camera looks at the pane centre; zooming and panning happen about it.
        x = paneW / 2, y = paneH / 2;
        return;
    }
    double a = -s.view.rotateDeg * M_PI / 180.0, cx = paneW / 2, cy = paneH / 2;
    double dx = x - cx, dy = y - cy;
    // imageTransform rotates counter-clockwise in layout (y down) px by rotateDeg; undo it.
    x = cx + dx * std::cos(a) - dy * std::sin(a);
    y = cy + dx * std::sin(a) + dy * std::cos(a);
}

void stepSmoothZoom(InspectorState& s, UiContext& ui, double paneW, double paneH) {
    if (ui.zoomTarget <= 0) return;
    double z = s.view.zoom;
    double target = std::clamp(ui.zoomTarget, minZoom(s), maxZoom(s));
    double next = std::abs(std::log(target / z)) < 2e-3 ? target : z * std::pow(target / z, 0.35);
    double ax = ui.zoomAnchorX, ay = ui.zoomAnchorY;
    paneToZoomSpace(s, paneW, paneH, ax, ay);
    s.view.panX = ax - (ax - s.view.panX) * (next / z);
    s.view.panY = ay - (ay - s.view.panY) * (next / z);
    s.view.zoom = next;
    if (next == target) ui.zoomTarget = 0;
}

ViewPointer drawViewCanvas(InspectorState& s, const InspectorStatus& status, const std::array<PaneRect, kMaxPanes>& rects,
                           float fbScale, UiContext& ui) {
    ViewPointer ptr;
    ImGuiIO& io = ImGui::GetIO();
    float x0 = rects[0].x0, x1 = io.DisplaySize.x, y1 = io.DisplaySize.y;
    ImGui::SetNextWindowPos(ImVec2(x0, 0));
    ImGui::SetNextWindowSize(ImVec2(std::max(1.0f, x1 - x0), std::max(1.0f, y1)));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
    ImGui::Begin("##view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::InvisibleButton("canvas", ImVec2(std::max(1.0f, x1 - x0), std::max(1.0f, y1)),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    ui.mark("view");
    bool hovered = ImGui::IsItemHovered();
    ImVec2 m = io.MousePos;
    for (int i = 0; i < s.paneCount; ++i)
        if (rects[i].contains(m.x, m.y)) {
            ptr.pane = i;
            ptr.x = (m.x - rects[i].x0) * fbScale;
            ptr.y = (m.y - rects[i].y0) * fbScale;
        }
    const PaneRect& r0 = rects[0];
    double pw = r0.width() * fbScale, ph = r0.height() * fbScale;
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1.0f)) {
        double dx = io.MouseDelta.x * fbScale, dy = io.MouseDelta.y * fbScale;
        if (!s.view.world) {
            // Pan in Z space, so a rotated view follows the cursor.
            double a = -s.view.rotateDeg * M_PI / 180.0;
            double rx = dx * std::cos(a) - dy * std::sin(a), ry = dx * std::sin(a) + dy * std::cos(a);
            dx = rx, dy = ry;
        }
        s.view.panX += dx;
        s.view.panY += dy;
    } else if (ImGui::IsItemDeactivated() && ptr.pane >= 0) {
        // A click without a drag picks the pane the method panel edits.
        ImVec2 d = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f);
        if (d.x * d.x + d.y * d.y < io.MouseDragThreshold * io.MouseDragThreshold) s.activePane = ptr.pane;
    }
    if (hovered && ptr.pane >= 0 && io.MouseWheel != 0) {
        double from = ui.zoomTarget > 0 ? ui.zoomTarget : s.view.zoom;
        ui.zoomTarget = std::clamp(from * std::pow(1.25, io.MouseWheel), minZoom(s), maxZoom(s));
        ui.zoomAnchorX = static_cast<float>(ptr.x);
        ui.zoomAnchorY = static_cast<float>(ptr.y);
    }
    if (hovered && ptr.pane >= 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
        s.loupe.enabled = true;
        s.loupe.pinned = true;
        s.activePane = ptr.pane;
        s.loupe.pinX = static_cast<int>(std::floor(ptr.x));
        s.loupe.pinY = static_cast<int>(std::floor(ptr.y));
    }
    stepSmoothZoom(s, ui, pw, ph);

    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (int i = 0; i < s.paneCount; ++i) {
        const PaneRect& r = rects[i];
        const PaneStatus& p = status.panes[i];
        if (s.paneCount > 1) {
            std::string label = std::to_string(i + 1) + "  " + p.label;
            ImVec2 ts = ImGui::CalcTextSize(label.c_str());
            dl->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x0 + ts.x + 12, r.y0 + ts.y + 6), IM_COL32(30, 30, 36, 210));
            dl->AddText(ImVec2(r.x0 + 6, r.y0 + 3), IM_COL32(235, 235, 235, 255), label.c_str());
            if (i == s.activePane)
                dl->AddRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), IM_COL32(255, 150, 40, 200), 0, 0, 1.5f);
        }
        std::string note;
        ImU32 colour = IM_COL32(120, 200, 255, 255);
        if (p.building) {
            char b[64];
            std::snprintf(b, sizeof b, " %.0f%%", 100 * p.buildFraction);
            note = "building " + p.label + (p.buildStage.empty() ? std::string(" ...") : ": " + p.buildStage + b);
        }
        if (!p.error.empty()) {
            note = p.error + (p.builtMethod.empty() ? "" : "  (showing the last good state)");
            colour = IM_COL32(255, 110, 100, 255);
        }
        if (!note.empty()) {
            float wrap = r.width() - 16;
            ImVec2 ts = ImGui::CalcTextSize(note.c_str(), nullptr, false, wrap);
            ImVec2 a(r.x0 + 4, r.y1 - ts.y - 10);
            dl->AddRectFilled(a, ImVec2(a.x + ts.x + 8, a.y + ts.y + 6), IM_COL32(20, 20, 24, 225));
            dl->AddText(nullptr, 0, ImVec2(a.x + 4, a.y + 3), colour, note.c_str(), nullptr, wrap);
            if (p.building && p.error.empty()) {
                // A bar along the note's top edge: the stage's fraction done.
                float w = ts.x + 8, f = static_cast<float>(std::clamp(p.buildFraction, 0.0, 1.0));
                dl->AddRectFilled(ImVec2(a.x, a.y - 4), ImVec2(a.x + w, a.y), IM_COL32(60, 60, 70, 230));
                dl->AddRectFilled(ImVec2(a.x, a.y - 4), ImVec2(a.x + w * f, a.y), colour);
            }
        }
    }
    // The loupe's pixels, outlined on the view.
    if (s.loupe.enabled && status.loupe.valid && status.loupe.pane < s.paneCount) {
        const PaneRect& r = rects[status.loupe.pane];
        float k = 1.0f / fbScale, rad = static_cast<float>(status.loupe.radius);
        ImVec2 a(r.x0 + (status.loupe.centreX - rad) * k - 1, r.y0 + (status.loupe.centreY - rad) * k - 1);
        ImVec2 b(r.x0 + (status.loupe.centreX + rad + 1) * k + 1, r.y0 + (status.loupe.centreY + rad + 1) * k + 1);
        dl->AddRect(a, b, IM_COL32(255, 140, 0, 255));
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
    return ptr;
}

}  // namespace gs::ui
