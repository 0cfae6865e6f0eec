#include "panel_screenshot.h"

#include <imgui.h>

namespace gs::ui {

void drawScreenshotPanel(const InspectorStatus& status, UiRequests& req, UiContext& ui) {
    if (ImGui::Button("Save screenshot (F12)")) req.screenshot = true;
    ui.mark("screenshot");
    ImGui::SameLine();
    if (ImGui::Button("Copy as command")) req.copyCommand = true;
    ui.mark("copycommand");
    if (!status.lastScreenshot.empty()) ImGui::TextWrapped("saved %s", status.lastScreenshot.c_str());
    ImGui::TextDisabled("glyphscope render line of the active pane:");
    ImGui::PushTextWrapPos(0);
    ImGui::TextUnformatted(status.command.c_str());
    ImGui::PopTextWrapPos();
}

}  // namespace gs::ui
