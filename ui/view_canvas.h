// The view itself as an invisible ImGui window over the panes: drag pans, the wheel zooms
// smoothly about the cursor, a click picks the active pane, right-click pins the loupe.
// It draws only labels, borders and status text over the panes; the app draws the text.
#pragma once
#include <array>

#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

struct ViewPointer {
    int pane = -1;                 // the pane under the cursor, -1 = none
    double x = 0, y = 0;           // its pane px (framebuffer px from the pane's top-left)
};

/// `fbScale` converts window px to framebuffer px (the panes' own px).
ViewPointer drawViewCanvas(InspectorState& s, const InspectorStatus& status, const std::array<PaneRect, kMaxPanes>& rects,
                           float fbScale, UiContext& ui);

/// Moves the zoom a step towards the wheel's target, keeping the anchor still (call once a frame).
void stepSmoothZoom(InspectorState& s, UiContext& ui, double paneW, double paneH);

/// The view transform's inverse for the 2D modes: pane px → Z space (layout px · zoom + pan).
void paneToZoomSpace(const InspectorState& s, double paneW, double paneH, double& x, double& y);

}  // namespace gs::ui
