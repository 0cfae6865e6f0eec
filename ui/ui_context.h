// Per-session UI bookkeeping shared by the panels: the screen rectangle of each named widget
// (so tests and --ui-script can drive the UI by name), slider values being dragged and the
// errors of parameters that did not apply. Owned by the app; no static UI state.
#pragma once
#include <array>
#include <map>
#include <string>

namespace gs::ui {

/// The UI font's size at a content scale of 1 (ImGui's size, ascender to descender: about
/// 12.5 px per em of Open Sans); app/inspector/inspector.cpp loads it times the monitor's scale.
constexpr float kUiFontPx = 17;
/// A width or height written for the font at kUiFontPx, scaled with the font in use.
float uiPx(float px);

struct UiContext {
    std::map<std::string, std::array<float, 4>> items;  // id → x0, y0, x1, y1 (window px)
    std::map<std::string, double> editing;              // param key → value while its slider is held
    std::map<std::string, std::string> paramErrors;     // param key → why the last value was refused
    bool liveParams = true;                             // apply slider moves while dragging (fast builds)
    std::string fontPathEdit;                           // the font path being typed
    double zoomTarget = 0;                              // smooth zoom: where the wheel is heading (0 = none)
    float zoomAnchorX = 0, zoomAnchorY = 0;             // pane px kept still while zooming
    bool building = false;                              // a pane build or the chart run is in flight (set each frame)

    /// Records the last ImGui item's rectangle under `id`.
    void mark(const std::string& id);
};

}  // namespace gs::ui
