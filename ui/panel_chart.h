// The chart panel (issue 7): picks the methods, sizes and glyphs of a quality + quick bench
// run for the current font, starts and follows it with a progress bar, and shows the
// speed-vs-accuracy chart of `glyphscope chart` in its own window. The run is the app's.
#pragma once
#include "inspector_state.h"
#include "ui_context.h"

namespace gs::ui {

/// Whether method `id` is measured: as ticked, else whether a shown pane draws it.
bool chartMeasures(const InspectorState& s, const std::string& id);

/// The options and the run's progress, in the side panel.
void drawChartPanel(InspectorState& s, const InspectorStatus& status, UiRequests& req, UiContext& ui);

/// The chart window (when open): the chart image at 1:1, and a button to save it.
void drawChartWindow(InspectorState& s, const InspectorStatus& status, UiRequests& req, UiContext& ui);

}  // namespace gs::ui
