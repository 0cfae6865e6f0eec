// One pane of the inspector: its method's renderer (rebuilt when the method, a parameter or
// the font changes; the scene re-set when only the text or size does), its view target,
// the draw with timing, the overlay composite and the loupe's samples.
// A failed build or draw keeps the last good renderer and reports why.
#pragma once
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "build_cache.h"
#include "inspector_build.h"
#include "inspector_state.h"
#include "inspector_target.h"
#include "offscreen_render.h"
#include "text_scene.h"

namespace gs::inspector {

/// Everything a pane's image depends on, for one frame.
struct PaneFrame {
    const ui::InspectorState* state = nullptr;
    int pane = 0;                // which of state->panes
    std::shared_ptr<const Font> font;
    int width = 0, height = 0;   // pane px
    glm::mat4 transform{1.0f};   // layout px → clip
    double maxScale = 1;         // magnification bound, for the reference
    bool software = false;       // time with the CPU clock instead of timer queries
};

class PaneView {
public:
    ~PaneView();
    /// Once a frame: starts, follows and finishes this pane's builds — a new renderer when the
    /// method, a parameter or the font changed, a new scene when only the text or size did.
    /// The CPU stage runs on a worker (BuildJob) while the last good state stays drawn; one
    /// build at a time, a superseded one is cancelled. A failure keeps the last good state.
    void update(const ui::PaneState& want, const std::shared_ptr<const Font>& font, const std::string& text,
                double sizePx, const ShapingOptions& shaping);
    /// Asks a running build to stop (the pane is hidden); update() drops it when it has.
    void cancelBuild() {
        if (job_) job_->cancel();
    }
    /// Draws this frame's image of the state built so far.
    void render(const PaneFrame& f);
    /// The loupe: (2r + 1)² pixels around (cx, cy) of this pane.
    ui::LoupeData sampleLoupe(const PaneFrame& f, int cx, int cy, int radius);

    ui::PaneStatus status;
    ViewTarget target;
    BuildCache* cache = nullptr;   // what builds may reuse (the app's); null: build everything
    const cli::TextScene* textScene() const { return scene_ ? &*scene_ : nullptr; }
    const MethodRenderer* renderer() const { return renderer_.get(); }

private:
    std::string buildKey(const ui::PaneState& want, const Font* font) const;
    void startRendererJob(const ui::PaneState& want, const std::shared_ptr<const Font>& font, const std::string& text,
                          double sizePx, const ShapingOptions& shaping, const std::string& key);
    void startSceneJob(const std::string& text, double sizePx, const ShapingOptions& shaping, const std::string& key);
    void finishJob(bool wanted);
    /// status.curves of the built scene: the cubic → quadratic approximation of its glyphs.
    void noteCurves();
    void failBuild(const std::string& key, const std::string& why);
    void renderImage(const PaneFrame& f);
    void drawDirect(const PaneFrame& f);
    void readTimer();

    std::unique_ptr<MethodRenderer> renderer_;
    std::shared_ptr<const Font> builtFont_;
    std::string builtKey_, failedKey_;
    std::optional<cli::TextScene> scene_;
    std::string sceneKey_, failedSceneKey_;
    ui::PaneState jobWant_;                    // what a Renderer job builds
    std::shared_ptr<const Font> jobFont_;
    std::string jobSceneKey_;
    int generation_ = 0;          // bumps when the renderer or its scene changes
    // A parameter, method or font change: when its renderer job started, and the generation
    // that will show it (status.changeMs is measured at the first frame that draws it).
    std::chrono::steady_clock::time_point changeStart_;
    int changeGeneration_ = -1;
    std::string compositeKey_;    // what the uploaded overlay image shows
    std::string directKey_;       // what the last direct draw showed
    std::chrono::steady_clock::time_point lastDirect_;
    std::string cleanKey_;        // what cleanGrey_ shows (the loupe's rendered coverage)
    GreyImage cleanGrey_;
    OffscreenTarget scratch_;
    std::string loupeKey_;
    ui::LoupeData loupe_;
    double lastRmse_ = -1;
    int paneIndex_ = 0;
    GLuint timerQuery_ = 0;
    bool timerPending_ = false;
    std::unique_ptr<BuildJob> job_;  // last: destroyed (cancelled, joined) before the renderer it uses
};

/// The pane's transform: view px = layout px · zoom + pan, then the 2D image transform or the camera.
glm::mat4 paneTransform(const ui::InspectorState& s, int width, int height);

}  // namespace gs::inspector
