#include "panel_text.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

#include "panel_shaping.h"

namespace gs::ui {

bool drawTextPanel(InspectorState& s, const InspectorStatus& status, UiRequests& req, UiContext& ui) {
    bool changed = false;
    DocumentState& d = s.doc;
    std::string shown = status.fontName.empty() ? "(none)" : status.fontName;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##font", shown.c_str())) {
        for (const auto& path : status.fonts) {
            std::string name = std::filesystem::path(path).filename().string();
            if (ImGui::Selectable(name.c_str(), path == d.fontPath)) req.openFont = path;
            ui.mark("font=" + name);
        }
        ImGui::EndCombo();
    }
    ui.mark("font");
    std::string& typed = ui.fontPathEdit;
    ImGui::SetNextItemWidth(-uiPx(60));
    bool enter = ImGui::InputTextWithHint("##fontpath", "any font file path (or drop one on the window)", &typed,
                                          ImGuiInputTextFlags_EnterReturnsTrue);
    ui.mark("fontpath");
    ImGui::SameLine();
    if ((ImGui::Button("Open") || enter) && !typed.empty()) req.openFont = typed;
    ui.mark("fontopen");
    if (!status.fontError.empty()) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", status.fontError.c_str());
        ImGui::PopTextWrapPos();
    }
    ImGui::TextUnformatted("Text");
    changed |= ImGui::InputTextMultiline("##text", &d.text, ImVec2(-1, ImGui::GetTextLineHeight() * 3.2f));
    ui.mark("text");
    if (!status.missing.empty()) {
        std::string m;
        for (const auto& c : status.missing) m += c + " ";
        ImGui::TextColored(ImVec4(1, 0.7f, 0.2f, 1), "not in the font (drawn as .notdef): %s", m.c_str());
    }
    float size = static_cast<float>(d.sizePx);
    ImGui::SetNextItemWidth(-uiPx(110));
    if (ImGui::SliderFloat("size px/em", &size, 4, 1000, "%.1f", ImGuiSliderFlags_Logarithmic)) {
        d.sizePx = size;
        changed = true;
    }
    ui.mark("size");
    changed |= drawShapingControls(s, status, ui);
    changed |= ImGui::ColorEdit3("text colour", d.fg.data(), ImGuiColorEditFlags_NoInputs);
    ui.mark("fg");
    ImGui::SameLine();
    changed |= ImGui::ColorEdit3("background", d.bg.data(), ImGuiColorEditFlags_NoInputs);
    ui.mark("bg");
    ImGui::SameLine();
    if (ImGui::SmallButton("b/w")) {
        d.fg = {0, 0, 0};
        d.bg = {1, 1, 1};
        changed = true;
    }
    return changed;
}

}  // namespace gs::ui
