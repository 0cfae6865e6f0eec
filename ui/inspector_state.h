// The inspector's state as plain structs (what the panels edit and what persists between
// runs), the status the app reports back to the panels, and the requests panels make.
// No GL and no ImGui here; the app owns one InspectorState and rebuilds what is dirty.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "font_variations.h"
#include "method_renderer.h"
#include "overlay_catalogue.h"
#include "quality_protocol.h"
#include "settings.h"
#include "shaping_options.h"

namespace gs::ui {

constexpr int kMaxPanes = 4;

/// The text being looked at; shared by every pane.
struct DocumentState {
    std::string fontPath;            // a file; empty = fonts/OpenSans-Regular.ttf
    int face = 0;
    std::string text = "Hamburgefonstiv 0123";
    double sizePx = 48;              // layout size, px per em (the scene's intended size), 1–2000
    std::array<float, 3> fg{0, 0, 0};  // text colour, linear 0–1
    std::array<float, 3> bg{1, 1, 1};  // background
    ShapingOptions shaping;          // features, script, language, direction (text_shaper)
    std::vector<AxisValue> variations;  // a variable font's instance; empty = its default
};

/// How the layout is mapped onto a pane: view px = layout px · zoom + pan, then either the
/// 2D image transform (rotated about the pane centre) or the world-space camera.
struct ViewState {
    double zoom = 1;                 // view px per layout px; px/em on screen = sizePx · zoom
    double panX = 0, panY = 0;       // view px
    double rotateDeg = 0;            // 2D rotation about the pane centre
    bool world = false;              // text on a plane under a perspective camera
    double yawDeg = 25, pitchDeg = -35, distance = 1.6;  // cameraTransform's arguments
};

struct PaneState {
    std::string method = "sdf";
    Settings settings;
};

/// Overlays drawn on every pane, by the catalogue's rows (overlay_catalogue.h); each only where
/// the pane's method has what it needs.
using OverlayState = OverlaySet;

struct LoupeState {
    bool enabled = false;
    int radius = 5;                  // pixels each side of the centre
    bool pinned = false;             // keep the loupe at pinX/pinY instead of the cursor
    int pinX = 0, pinY = 0;          // view px of the active pane
};

/// The chart panel's run options (issue 7: the charts of `glyphscope chart`, from a run
/// started in the window).
struct ChartPanelState {
    bool open = false;                       // the chart window is shown
    std::map<std::string, bool> methods;     // method id → measured (unset: the panes' methods)
    std::string sizes = "12,24,48,96,192";   // px per em, comma-separated
    std::string glyphs;                      // protocol set: "" = printable ASCII (caps for the initials), or a string
    int benchFrames = 20;                    // a quick bench (the CLI's default is 200 frames, 3 repeats)
};

struct InspectorState {
    DocumentState doc;
    ViewState view;
    OverlayState overlays;
    LoupeState loupe;
    ChartPanelState chart;
    int paneCount = 1;               // 1, 2 or 4
    int activePane = 0;
    std::array<PaneState, kMaxPanes> panes;
    // Window layout (persisted).
    int windowW = 1280, windowH = 800;
    float panelWidth = 400;          // the side panel, window px
};

/// What the app tells the panels about one pane.
struct PaneStatus {
    std::string label;               // methodLabel of the state drawn
    std::string builtMethod;         // the method of the renderer now drawn ("" = none)
    std::string error;               // the last failure (kept last good state), or ""
    bool building = false;           // a build runs (off the UI thread): shown as a progress indicator
    std::string buildStage;          // its stage ("" until it reports one)
    double buildFraction = 0;        // of that stage, 0–1
    double buildSeconds = 0;         // since it started
    int buildFrames = 0;             // frames drawn while the last finished build ran
    int builds = 0;                  // renderers built so far (tests check the view was rebuilt)
    MethodStats stats;
    CurveApproximation curves;       // the scene's glyphs: quadratics drawn against the font's cubics
    std::string worstCurveGlyph;     // the glyph of curves.errorEm ("" when it is 0)
    double rebuildMs = 0;            // wall time of the last build job (prepare on the worker to upload), shaders excluded
    double changeMs = 0;             // the last method, parameter or font change to the first frame showing it
    double drawMs = 0;               // smoothed time of the text draw
    OverlayAvailability available{};  // by Overlay: what the built method's row has
    double errorRmse = -1;           // grey levels, when the error overlay is on
    int width = 0, height = 0;       // pane size, framebuffer px
};

/// A pane's rectangle in window px.
struct PaneRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
    bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

/// The panes right of the side panel: one, two stacked, or a 2 × 2 grid, 2 px apart,
/// whole pixels of a `windowW` × `windowH` window.
std::array<PaneRect, kMaxPanes> paneRects(const InspectorState& s, float windowW, float windowH);

/// One pixel under the loupe.
struct LoupePixel {
    double rendered = 0;             // coverage read back from the view (0–1)
    double reference = 0;            // exact coverage
    float rgb[3] = {1, 1, 1};        // what is shown on screen
};

struct LoupeData {
    bool valid = false;
    int pane = 0;
    int centreX = 0, centreY = 0;    // view px of the centre pixel
    int radius = 0;
    std::vector<LoupePixel> pixels;  // (2r+1)², row-major, top row first
    std::string methodValue;         // the method's own value at the centre (distance, winding)
    std::string glyphInfo;           // the glyph under the centre and the characters of its cluster
};

/// What the app tells the chart panel about its run.
struct ChartStatus {
    bool running = false;
    int stepsDone = 0, stepCount = 0;        // configurations (method variant, size)
    std::string current;                     // what runs next, e.g. "Slug 48 px"
    std::string error;                       // why the last run stopped, or ""
    std::string note;                        // e.g. "CPU-timed (software renderer)"
    unsigned textureId = 0;                  // the chart image (GL texture), 0 = none yet
    int width = 0, height = 0;               // its size, px
    std::string savedTo;                     // the last saved PNG
};

struct InspectorStatus {
    std::array<PaneStatus, kMaxPanes> panes;
    std::vector<std::string> fonts;  // files under fonts/
    std::string fontError;           // the last font failure ("" = none)
    std::string fontName;            // the font drawn now
    std::vector<std::string> missing;  // characters the font lacks
    std::string shapingError;        // why the typed shaping options are refused ("" = in use)
    std::vector<std::string> unusedFeatures;  // features the font has in neither GSUB nor GPOS
    std::vector<VariationAxis> axes;   // the font's, for the sliders
    std::vector<NamedInstance> instances;
    std::vector<double> coords;        // the instance drawn, one per axis
    std::string timerLabel;          // "GPU time (timer query)" or "CPU time (software renderer)"
    std::string device;
    std::string lastScreenshot;      // path of the last saved screenshot
    std::string lastExport;          // the folder of the last export
    std::string command;             // the equivalent `glyphscope render` line of the active pane
    std::string message;             // a transient note (copied, saved, ...)
    LoupeData loupe;
    ChartStatus chart;
};

/// Requests a panel makes of the app this frame.
struct UiRequests {
    bool screenshot = false;
    bool copyCommand = false;
    bool resetView = false;
    bool fitView = false;            // zoom and pan so the text fills the pane, centred
    std::string openFont;            // a path to load
    bool startChart = false;         // run quality and bench for the chart
    bool cancelChart = false;
    bool saveChart = false;          // the chart PNG and its JSON into the screenshots folder
    bool exportPane = false;         // `glyphscope export` of the active pane into the screenshots folder
};

/// The parameter values of a pane's method, registry order (key → value as typed).
std::vector<std::pair<std::string, std::string>> paneParams(const PaneState& pane);

/// Screen px per em of the view.
inline double displayPxPerEm(const InspectorState& s) { return s.doc.sizePx * s.view.zoom; }

}  // namespace gs::ui
