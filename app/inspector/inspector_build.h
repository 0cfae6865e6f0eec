// A pane's build off the GL thread: a renderer's CPU stage (MethodRenderer::prepare) runs on
// a worker while the window keeps drawing the last good state, and reports its stage and
// progress for the indicator. The GL stage (upload) and the renderer's lifetime stay with the
// caller on the GL thread; this file makes no GL call.
#pragma once
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "method_renderer.h"
#include "text_scene.h"

namespace gs::inspector {

class BuildJob {
public:
    enum class Kind {
        Renderer,  // a new renderer (method, parameter or font changed)
        Scene,     // a new scene (text or size) for the renderer already drawn
    };
    /// Starts `renderer`'s prepare(scene.scene) on a worker. `fresh` owns the renderer of a
    /// Renderer job (null for a Scene job, whose renderer the caller owns and keeps alive).
    BuildJob(Kind kind, std::string key, std::unique_ptr<MethodRenderer> fresh, MethodRenderer* renderer,
             cli::TextScene scene);
    /// Asks the stage to stop and waits for the worker.
    ~BuildJob();
    BuildJob(const BuildJob&) = delete;
    BuildJob& operator=(const BuildJob&) = delete;

    bool finished() const { return finished_.load(); }
    void cancel() { progress_.cancel.store(true); }
    bool cancelled() const { return progress_.cancel.load(); }
    /// Waits for the worker; the stage's result (null: the renderer has no CPU stage).
    Result<std::shared_ptr<PreparedScene>> take();

    Kind kind() const { return kind_; }
    const std::string& key() const { return key_; }
    MethodRenderer* renderer() const { return renderer_; }
    std::unique_ptr<MethodRenderer> releaseFresh() { return std::move(fresh_); }
    cli::TextScene& scene() { return scene_; }
    /// The stage now running ("" before the first report) and its fraction done, 0–1.
    std::string stage() const;
    double fraction() const;
    double seconds() const;
    /// Frames the window drew while this job ran (the caller counts them).
    int frames = 0;

private:
    struct Progress : BuildProgress {
        void report(const char* stage, double fraction) override;
        bool cancelled() const override { return cancel.load(); }
        mutable std::mutex mutex;
        std::string stage;
        double fraction = 0;
        std::atomic<bool> cancel{false};
    };

    Kind kind_;
    std::string key_;
    std::unique_ptr<MethodRenderer> fresh_;
    MethodRenderer* renderer_;
    cli::TextScene scene_;
    Progress progress_;
    std::chrono::steady_clock::time_point start_;
    std::atomic<bool> finished_{false};
    Result<std::shared_ptr<PreparedScene>> result_{std::shared_ptr<PreparedScene>()};
    std::thread worker_;
};

}  // namespace gs::inspector
