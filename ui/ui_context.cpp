#include "ui_context.h"

#include <imgui.h>

namespace gs::ui {

float uiPx(float px) { return px * ImGui::GetFontSize() / kUiFontPx; }

void UiContext::mark(const std::string& id) {
    ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    items[id] = {a.x, a.y, b.x, b.y};
}

}  // namespace gs::ui
