// The inspector's application core between the panels and the GL: owns the state, the
// fonts, the panes and their rebuilds, runs one frame of UI, and saves screenshots.
// The GLFW window and the ImGui backends are app/inspector/inspector.cpp's; this needs only a context.
#pragma once
#include <nlohmann/json.hpp>

#include <array>
#include <map>
#include <memory>
#include <string>

#include "gl_context.h"
#include "inspector_chart.h"
#include "inspector_pane.h"
#include "inspector_state.h"
#include "ui_context.h"

struct GLFWwindow;

namespace gs::inspector {

class InspectorApp {
public:
    InspectorApp(GLFWwindow* window, ui::InspectorState state, std::string commandLine);
    /// Runs the UI and renders the panes for one frame (between ImGui::NewFrame and Render).
    void frame();
    /// Draws the panes into the window framebuffer (before ImGui's draw data).
    void present(int fbWidth, int fbHeight);
    /// True while a pane still waits for a build.
    bool busy() const;
    /// True while a pane's build runs (busy() without the pending font and fit).
    bool building() const;

    /// The panes as one image (the view, gaps included) in `dir`, with a JSON beside it; the PNG path.
    Result<std::string> saveViewScreenshot(const std::string& dir);
    /// The whole window (read from the back buffer) at `path`, with `path`.json.
    Result<void> saveWindowScreenshot(const std::string& path, int fbWidth, int fbHeight);
    /// `glyphscope export` of the active pane into a new folder of `dir` (app/inspector/inspector_export.cpp);
    /// the folder.
    Result<std::string> exportActivePane(const std::string& dir);
    /// A dropped file: opened as the font.
    void dropFile(const std::string& path) { pendingFont_ = path; }
    /// Fits the text into the panes once it is laid out.
    void requestFit() { fitPending_ = true; }
    void setShotsDir(const std::string& dir) { shotsDir_ = dir; }
    /// A one-line note for stderr and the window (startup warnings).
    void note(const std::string& line);

    ui::InspectorState& state() { return state_; }
    ui::UiContext& ui() { return ui_; }
    const ui::InspectorStatus& status() const { return status_; }
    /// Window px of pane 1's top-left (for scripts).
    float viewX() const { return rects_[0].x0; }
    float viewY() const { return rects_[0].y0; }

private:
    Result<std::shared_ptr<const Font>> loadFont(const std::string& path, int face, double toleranceEm,
                                                 const std::vector<AxisValue>& variations = {});
    std::shared_ptr<const Font> paneFont(int pane);
    void openFont(const std::string& path);
    void drawSidePanel(ui::UiRequests& req);
    void updatePanes();
    void handleRequests(const ui::UiRequests& req);
    void refreshStatus();
    void fitView();
    nlohmann::json screenshotJson(const std::string& image) const;
    void startChart();
    void stepChart();
    void saveChart();
    PaneFrame paneFrame(int pane, const std::shared_ptr<const Font>& font) const;

    GLFWwindow* window_;
    ui::InspectorState state_;
    ui::UiContext ui_;
    ui::InspectorStatus status_;
    std::string commandLine_;
    // What the panes' builds reuse (programs, fields, regions, bands); before panes_, so it
    // outlives their renderers and jobs. GS_BUILD_CACHE=0 turns it off (A/B timing).
    BuildCache buildCache_;
    std::array<PaneView, ui::kMaxPanes> panes_;
    std::array<ui::PaneRect, ui::kMaxPanes> rects_{};
    /// The document's shaping options if they validate, else the last that did (the reason shown).
    const ShapingOptions& shaping();
    std::map<std::string, std::shared_ptr<const Font>> fonts_;  // by path|face|tolerance|instance
    ShapingOptions shaping_;                                    // the last valid document options
    std::string pendingFont_;
    bool fitPending_ = false;
    std::string shotsDir_ = std::string(GS_SOURCE_DIR) + "/screenshots";
    float fbScale_ = 1;
    long frames_ = 0;  // frames run so far (screenshots record it)
    std::unique_ptr<ChartRun> chartRun_;       // the chart panel's run, one configuration a frame
    nlohmann::json chartQuality_, chartBench_;  // the last finished run's reports
    RgbImage chartImage_;
    Texture chartTexture_;
    std::shared_ptr<const Font> labelFont_;   // the chart's labels (Open Sans)
    DeviceInfo device_;
};

}  // namespace gs::inspector
