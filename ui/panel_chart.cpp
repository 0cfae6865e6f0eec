#include "panel_chart.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdint>

namespace gs::ui {

bool chartMeasures(const InspectorState& s, const std::string& id) {
    auto it = s.chart.methods.find(id);
    if (it != s.chart.methods.end()) return it->second;
    for (int i = 0; i < s.paneCount; ++i)
        if (s.panes[i].method == id) return true;
    return false;
}

void drawChartPanel(InspectorState& s, const InspectorStatus& status, UiRequests& req, UiContext& ui) {
    ChartPanelState& c = s.chart;
    const ChartStatus& st = status.chart;
    ImGui::TextWrapped("GPU time (ratio to the atlas) against RMSE, as `glyphscope chart`, for this font; "
                       "each method with the parameters of the pane that draws it.");
    int column = 0;
    for (const auto& m : methodList()) {
        bool on = chartMeasures(s, m.id);
        if (column++ % 2) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f + ImGui::GetStyle().WindowPadding.x);
        if (ImGui::Checkbox(m.id.c_str(), &on)) c.methods[m.id] = on;
        ui.mark("chart.method." + m.id);
    }
    ImGui::SetNextItemWidth(-uiPx(110));
    ImGui::InputText("sizes px/em", &c.sizes);
    ui.mark("chart.sizes");
    ImGui::SetNextItemWidth(-uiPx(110));
    ImGui::InputTextWithHint("glyphs", "printable ASCII", &c.glyphs);
    ui.mark("chart.glyphs");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("ascii, caps, or the characters to measure (the quality protocol's set if empty)");
    ImGui::SetNextItemWidth(-uiPx(110));
    ImGui::SliderInt("bench frames", &c.benchFrames, 1, 200);
    ui.mark("chart.frames");
    ImGui::BeginDisabled(st.running);
    if (ImGui::Button("Run")) {
        req.startChart = true;
        c.open = true;
    }
    ui.mark("chart.run");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!st.running);
    if (ImGui::Button("Cancel")) req.cancelChart = true;
    ui.mark("chart.cancel");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox("show chart", &c.open);
    ui.mark("chart.open");
    // One frame-high line, running or not (nothing below moves while a run goes on).
    float f = st.stepCount > 0 ? static_cast<float>(st.stepsDone) / static_cast<float>(st.stepCount) : 0.0f;
    std::string overlay = st.running ? std::to_string(st.stepsDone) + " / " + std::to_string(st.stepCount) + ": " + st.current
                          : st.stepCount > 0 ? "done: " + std::to_string(st.stepCount) + " configurations"
                                             : "not run";
    ImGui::ProgressBar(f, ImVec2(-1, 0), overlay.c_str());
    ui.mark("chart.progress");
    if (!st.note.empty()) ImGui::TextDisabled("%s", st.note.c_str());
    if (!st.error.empty()) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", st.error.c_str());
        ImGui::PopTextWrapPos();
    }
}

void drawChartWindow(InspectorState& s, const InspectorStatus& status, UiRequests& req, UiContext& ui) {
    if (!s.chart.open) return;
    const ChartStatus& st = status.chart;
    ImVec2 d = ImGui::GetIO().DisplaySize;
    float x0 = s.panelWidth + 8;
    ImGui::SetNextWindowPos(ImVec2(x0, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::max(300.0f, d.x - x0 - 8), std::min(d.y - 16, 600.0f)), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Chart", &s.chart.open, ImGuiWindowFlags_HorizontalScrollbar)) {
        ImGui::End();
        return;
    }
    ui.mark("chart.window");
    if (st.textureId == 0) {
        ImGui::TextUnformatted(st.running ? "measuring ..." : "no chart yet: pick methods and sizes, then Run");
    } else {
        if (ImGui::Button("Save PNG + JSON")) req.saveChart = true;
        ui.mark("chart.save");
        if (!st.savedTo.empty()) {
            ImGui::SameLine();
            ImGui::TextDisabled("%s", st.savedTo.c_str());
        }
        // 1:1, so the chart's pixels are those `glyphscope chart` draws.
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(st.textureId)),
                     ImVec2(static_cast<float>(st.width), static_cast<float>(st.height)));
        ui.mark("chart.image");
    }
    ImGui::End();
}

}  // namespace gs::ui
