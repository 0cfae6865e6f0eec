#include "inspector_state.h"

#include <algorithm>
#include <cmath>

namespace gs::ui {

std::vector<std::pair<std::string, std::string>> paneParams(const PaneState& pane) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& key : paramsOf(pane.method)) out.emplace_back(key, findParam(key)->get(pane.settings));
    return out;
}

std::array<PaneRect, kMaxPanes> paneRects(const InspectorState& s, float windowW, float windowH) {
    std::array<PaneRect, kMaxPanes> r{};
    float left = std::floor(std::clamp(s.panelWidth, 0.0f, std::max(0.0f, windowW - 64)));
    const float gap = 2;
    float w = windowW - left, h = windowH;
    if (s.paneCount <= 1) {
        r[0] = {left, 0, windowW, windowH};
    } else if (s.paneCount == 2) {
        float half = std::floor((h - gap) / 2);
        r[0] = {left, 0, windowW, half};
        r[1] = {left, half + gap, windowW, half + gap + half};
    } else {
        float hw = std::floor((w - gap) / 2), hh = std::floor((h - gap) / 2);
        for (int i = 0; i < 4; ++i) {
            float x = left + (i % 2) * (hw + gap), y = (i / 2) * (hh + gap);
            r[i] = {x, y, x + hw, y + hh};
        }
    }
    return r;
}

}  // namespace gs::ui
