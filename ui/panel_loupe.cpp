#include "panel_loupe.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "panel_overlays.h"

namespace gs::ui {

namespace {

ImU32 grey(double coverage) {
    int v = static_cast<int>(std::lround(255.0 * (1.0 - std::clamp(coverage, 0.0, 1.0))));
    return IM_COL32(v, v, v, 255);
}

// Signed error (rendered − reference, in coverage) on the error overlay's scale.
ImU32 errorColour(double renderedCov, double referenceCov) {
    double d = 255.0 * (referenceCov - renderedCov);  // grey levels, positive = too light
    double t = std::min(1.0, std::abs(d) / kErrorScaleGrey);
    int k = static_cast<int>(std::lround(255 * (1 - t)));
    return d > 0 ? IM_COL32(255, k, k, 255) : IM_COL32(k, k, 255, 255);
}

}  // namespace

void drawLoupePanel(InspectorState& s, UiContext& ui) {
    ImGui::Checkbox("show the loupe", &s.loupe.enabled);
    ui.mark("loupe");
    ImGui::SetNextItemWidth(-uiPx(110));
    ImGui::SliderInt("radius px", &s.loupe.radius, 1, 12);
    ImGui::Checkbox("pinned (right-click the view to pin)", &s.loupe.pinned);
    ui.mark("loupe.pinned");
}

void drawLoupeWindow(InspectorState& s, const InspectorStatus& status, UiContext& ui) {
    if (!s.loupe.enabled) return;
    const LoupeData& d = status.loupe;
    // First placed in the bottom-right corner; its size is known only once drawn, so estimate it.
    ImVec2 display = ImGui::GetIO().DisplaySize;
    float estW = 3 * 160 + 40, estH = 160 + 120;
    ImGui::SetNextWindowPos(ImVec2(std::max(0.0f, display.x - estW - 12), std::max(0.0f, display.y - estH - 12)),
                            ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Loupe", &s.loupe.enabled, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    ui.mark("loupe.window");
    if (!d.valid) {
        ImGui::TextUnformatted("move the cursor over a pane (right-click pins)");
        ImGui::End();
        return;
    }
    int n = 2 * d.radius + 1;
    float cell = std::max(6.0f, std::floor(150.0f / n));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const char* titles[] = {"rendered", "exact reference", "error"};
    int hoverIndex = -1;
    ImGui::Text("pane %d, pixel (%d, %d)", d.pane + 1, d.centreX, d.centreY);
    for (int g = 0; g < 3; ++g) {
        if (g) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::TextUnformatted(titles[g]);
        ImVec2 o = ImGui::GetCursorScreenPos();
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const LoupePixel& p = d.pixels[static_cast<std::size_t>(y) * n + x];
                ImU32 c = g == 0 ? IM_COL32(static_cast<int>(p.rgb[0] * 255), static_cast<int>(p.rgb[1] * 255),
                                            static_cast<int>(p.rgb[2] * 255), 255)
                        : g == 1 ? grey(p.reference)
                                 : errorColour(p.rendered, p.reference);
                ImVec2 a(o.x + x * cell, o.y + y * cell), b(a.x + cell, a.y + cell);
                dl->AddRectFilled(a, b, c);
                if (ImGui::IsMouseHoveringRect(a, b)) hoverIndex = y * n + x;
            }
        ImVec2 c0(o.x + d.radius * cell, o.y + d.radius * cell);
        dl->AddRect(c0, ImVec2(c0.x + cell, c0.y + cell), IM_COL32(255, 140, 0, 255), 0, 0, 2);
        dl->AddRect(o, ImVec2(o.x + n * cell, o.y + n * cell), IM_COL32(90, 90, 90, 255));
        ImGui::Dummy(ImVec2(n * cell, n * cell));
        ImGui::EndGroup();
    }
    int shown = hoverIndex >= 0 ? hoverIndex : d.radius * n + d.radius;
    const LoupePixel& p = d.pixels[static_cast<std::size_t>(shown)];
    int px = d.centreX + shown % n - d.radius, py = d.centreY + shown / n - d.radius;
    ImGui::Text("(%d, %d)  rendered %.4f  reference %.4f  error %+.1f grey", px, py, p.rendered, p.reference,
                255.0 * (p.reference - p.rendered));
    if (hoverIndex < 0 && !d.methodValue.empty()) ImGui::TextUnformatted(d.methodValue.c_str());
    if (!d.glyphInfo.empty()) ImGui::TextUnformatted(d.glyphInfo.c_str());
    ImGui::End();
}

}  // namespace gs::ui
