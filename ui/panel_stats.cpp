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
    row("curves", [](const PaneStatus& p) {
        if (p.curves.cubics == 0) ImGui::Text("%zu quadratic", p.curves.quadratics);
        else ImGui::Text("%zu quad / %zu cubic", p.curves.quadratics, p.curves.cubics);
    });
    const double sizePx = s.doc.sizePx;
    row("cubic error", [sizePx](const PaneStatus& p) {
        if (p.curves.cubics == 0) ImGui::TextDisabled("none (quadratic font)");
        else ImGui::Text("%.2g em, %.3f px ('%s')", p.curves.errorEm, p.curves.errorEm * sizePx, p.worstCurveGlyph.c_str());
    });
    ImGui::EndTable();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("build ms: the renderer's CPU and GL stages; rebuild ms: the whole job, waits included");
    ImGui::TextDisabled("curves: of the text's glyphs, the quadratics the methods draw and the font's own cubics; "
                        "cubic error: the largest distance between them (font.cubic_tolerance_em), px at the text "
                        "size. The exact reference draws the cubics.");
    ImGui::PopTextWrapPos();
}

}  // namespace gs::ui
