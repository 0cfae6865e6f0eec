#include "panel_stats.h"

#include <imgui.h>

namespace gs::ui {

void drawStatsPanel(const InspectorState& s, const InspectorStatus& status) {
    ImGui::TextWrapped("%s", status.device.c_str());
    ImGui::TextDisabled("draw time: %s", status.timerLabel.c_str());
    if (!ImGui::BeginTable("stats", 1 + s.paneCount, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame))
        return;
    ImGui::TableSetupColumn("");
    for (int i = 0; i < s.paneCount; ++i) ImGui::TableSetupColumn(s.paneCount > 1 ? status.panes[i].label.c_str() : "value");
    ImGui::TableHeadersRow();
    auto row = [&](const char* name, auto&& cell) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(name);
        for (int i = 0; i < s.paneCount; ++i) {
            ImGui::TableNextColumn();
            cell(status.panes[i]);
        }
    };
    row("method", [](const PaneStatus& p) { ImGui::TextUnformatted(p.label.c_str()); });
    row("draw ms", [](const PaneStatus& p) { ImGui::Text("%.3f", p.drawMs); });
    row("glyphs", [](const PaneStatus& p) { ImGui::Text("%d", p.stats.glyphCount); });
    row("draw calls", [](const PaneStatus& p) { ImGui::Text("%d", p.stats.drawCalls); });
    row("build ms", [](const PaneStatus& p) { ImGui::Text("%.1f", p.stats.buildMs); });
    row("rebuild ms", [](const PaneStatus& p) { ImGui::Text("%.1f", p.rebuildMs); });
    row("GPU bytes", [](const PaneStatus& p) {
        double kib = static_cast<double>(p.stats.gpuBytes) / 1024.0;
        ImGui::Text(kib < 1024 ? "%.1f KiB" : "%.2f MiB", kib < 1024 ? kib : kib / 1024.0);
    });
    row("pane px", [](const PaneStatus& p) { ImGui::Text("%d×%d", p.width, p.height); });
    ImGui::EndTable();
    ImGui::TextDisabled("build ms: the renderer's CPU and GL stages; rebuild ms: the whole job, waits included");
}

}  // namespace gs::ui
