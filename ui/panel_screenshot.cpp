#include "panel_screenshot.h"

#include <imgui.h>

namespace gs::ui {

void drawScreenshotPanel(const InspectorStatus& status, UiRequests& req, UiContext& ui) {
    if (ImGui::Button("Save screenshot (F12)")) req.screenshot = true;
    ui.mark("screenshot");
    ImGui::SameLine();
    if (ImGui::Button("Copy as command")) req.copyCommand = true;
    ui.mark("copycommand");
    ImGui::SameLine();
    if (ImGui::Button("Export")) req.exportPane = true;
    ui.mark("export");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("glyphscope export of the active pane: its method and parameters, the font (instance) and the\n"
                          "glyphs of the text as shaped, into the screenshots folder (textures, layout JSON, shaders, manifest)");
    if (!status.lastScreenshot.empty()) ImGui::TextWrapped("saved %s", status.lastScreenshot.c_str());
    if (!status.lastExport.empty()) ImGui::TextWrapped("exported %s", status.lastExport.c_str());
    ImGui::TextDisabled("glyphscope render line of the active pane:");
    ImGui::PushTextWrapPos(0);
    ImGui::TextUnformatted(status.command.c_str());
    ImGui::PopTextWrapPos();
}

}  // namespace gs::ui
