// One interface for every rendering method: build the GPU data a scene needs (only its
// glyphs, cached by the parameters they depend on), then draw it with a transform.
// Renderers output premultiplied coverage × colour; blending and the target are the caller's.
#pragma once
#include <atomic>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "distance_field.h"
#include "font_loader.h"
#include "method_table.h"
#include "parallel.h"
#include "result.h"
#include "settings.h"

namespace gs {

class BuildCache;

/// A glyph of the scene: pen position in layout pixels (y down) at `sizePx` per em.
struct GlyphInstance {
    uint32_t glyph = 0;
    Vec2 penPx{0.0};
};

struct Scene {
    std::shared_ptr<const Font> font;
    std::vector<GlyphInstance> glyphs;
    double sizePx = 48;  // pixels per em of the layout (the intended display size)
};

struct DrawParams {
    glm::mat4 transform{1.0f};     // layout px → clip space (may be a perspective)
    glm::vec2 viewportPx{1, 1};    // target size, for dilation and derivatives
    glm::vec4 color{0, 0, 0, 1};   // text colour, straight alpha
    DebugView debug = DebugView::None;
};

/// One stage of the last build: how many of its items (glyphs, glyph sets, programs) it made and
/// how many it reused (from the renderer's own data or a BuildCache), and its time.
struct StageStat {
    std::string name;              // the method table's stage names, "upload", "program"
    int built = 0, reused = 0;
    double ms = 0;
};
using StageLog = std::vector<StageStat>;
/// Adds to stage `name` of `log` (appended in first-noted order).
inline void noteStage(StageLog& log, const std::string& name, int built, int reused, double ms) {
    for (auto& s : log)
        if (s.name == name) {
            s.built += built, s.reused += reused, s.ms += ms;
            return;
        }
    log.push_back({name, built, reused, ms});
}

struct MethodStats {
    double buildMs = 0;            // CPU time to build the GPU data of the last scene
    std::size_t gpuBytes = 0;      // textures + buffers
    int glyphCount = 0;            // glyph quads drawn
    int drawCalls = 1;
    StageLog stages;               // the last build's stages (programs: those of creation)
    double curveToleranceEm = 0;   // the cubic tolerance of the curves Slug drew when not the
                                   // scene font's (exact coverage: slugCurvesFont); 0 otherwise
};

/// The font whose quadratics a renderer's last scene drew from `font` (the scene's): `font`, or
/// the finer sibling its stats name (curveToleranceEm) — what the curve-approximation figures of
/// a report or the inspector's stats are measured on.
inline Result<std::shared_ptr<const Font>> drawnCurvesFont(const std::shared_ptr<const Font>& font, const MethodStats& stats) {
    if (stats.curveToleranceEm > 0) return font->withCubicTolerance(stats.curveToleranceEm);
    return font;
}

/// A program draw() uses (debug views aside): its shaders/ files and the defines it was built
/// with, for `glyphscope export` (core/gl/shader_source.h turns them into standalone text).
struct ProgramSource {
    std::string role;                  // "main"; the hybrids: "slug" (Slug or selecting pass), "sdf"
    std::string vertFile, fragFile;
    std::vector<std::string> defines;
};

/// What a renderer's CPU stage made for one scene (fields, bands, regions, vertices); opaque.
struct PreparedScene {
    virtual ~PreparedScene() = default;
};

/// Where a CPU stage is, for a progress indicator; it may also ask the stage to stop.
class BuildProgress {
public:
    virtual ~BuildProgress() = default;
    /// `stage`: a short name ("fields", "Slug bands"); `fraction` 0–1. Called from several threads at once.
    virtual void report(const char* stage, double fraction) = 0;
    /// True once the result is no longer wanted: the stage may stop early with an error.
    virtual bool cancelled() const { return false; }
};

/// One glyph's distance field as the renderer samples it, for the inspector's texel view and loupe.
struct FieldTexels {
    const FieldGrid* grid = nullptr;  // null: no field for this glyph
    /// Channel `channel` of texel (u, v) as the GPU reads it, 0–1.
    std::function<double(int u, int v, int channel)> value;
    /// The signed distance the fragment shader reconstructs at em point `p`, texels, inside > 0
    /// (the CPU model of its filtering: msdf_generator.h's reconstructTexels, hybrid_regions_error.h's hybridSdfTexels).
    std::function<double(Vec2 p)> distanceTexels;
};

class MethodRenderer {
public:
    virtual ~MethodRenderer() = default;
    virtual std::string id() const = 0;
    /// Builds or reuses the data for the scene; an error leaves the renderer unable to draw.
    virtual Result<void> setScene(const Scene& scene) = 0;
    /// setScene in two stages, so a window can build off its GL thread: prepare() makes no GL
    /// call and changes nothing draw() reads, so it may run on a worker while this renderer
    /// draws its last scene; upload() then runs on the GL thread with its result. Between the
    /// two the caller calls neither setScene() nor upload(). Null (the default) means the
    /// renderer has no separate CPU stage, and upload() does all of setScene().
    virtual Result<std::shared_ptr<PreparedScene>> prepare(const Scene&, BuildProgress*) const {
        return std::shared_ptr<PreparedScene>();
    }
    virtual Result<void> upload(const Scene& scene, std::shared_ptr<PreparedScene>) { return setScene(scene); }
    /// Binds its state and issues its draw calls into the bound framebuffer.
    virtual void draw(const DrawParams& params) = 0;
    virtual MethodStats stats() const = 0;
    /// Whether draw() honours this debug view: the method table's row says (regions: hybrids;
    /// cost and bands: Slug).
    bool supports(DebugView view) const {
        const MethodInfo* m = findMethod(id());
        return view == DebugView::None || (m && m->hasDebugView(view));
    }
    /// The field of `glyph` in the current scene, for methods whose row has field views.
    virtual FieldTexels fieldTexels(uint32_t /*glyph*/) const { return {}; }
    /// The programs draw() uses without a debug view, in the order it draws with them.
    virtual std::vector<ProgramSource> programs() const { return {}; }
};

/// setScene() for a renderer with both stages: prepare() then upload() on this thread.
inline Result<void> setSceneInStages(MethodRenderer& renderer, const Scene& scene) {
    auto prepared = renderer.prepare(scene, nullptr);
    if (!prepared.ok()) return makeError(prepared.error());
    return renderer.upload(scene, std::move(prepared.value()));
}

/// The base of a renderer with both stages (`class R : public StagedRenderer<R>`). R has a
/// nested `Prepared`, the PreparedScene its prepare() makes, and `uploadPrepared(scene,
/// Prepared&)`, its upload() of one (both visible to this base). setScene() is
/// setSceneInStages(); upload() of no prepared scene is setScene(), of another renderer's an error.
template <class R>
class StagedRenderer : public MethodRenderer {
public:
    Result<void> setScene(const Scene& scene) final { return setSceneInStages(*this, scene); }
    Result<void> upload(const Scene& scene, std::shared_ptr<PreparedScene> prepared) final {
        if (!prepared) return setScene(scene);
        auto* own = dynamic_cast<typename R::Prepared*>(prepared.get());
        if (!own) return makeError(id() + ": upload() was given another renderer's prepared scene.");
        return static_cast<R&>(*this).uploadPrepared(scene, *own);
    }
};

/// parallelFor over a prepare() stage's `n` items, reporting `stage` to `progress` (may be
/// null) as items finish and skipping the rest once it is cancelled. False when cancelled.
template <class F>
bool parallelForWithProgress(std::size_t n, BuildProgress* progress, const char* stage, F&& fn) {
    std::atomic<std::size_t> done{0};
    if (progress) progress->report(stage, 0);
    parallelFor(n, [&](std::size_t i) {
        if (progress && progress->cancelled()) return;
        fn(i);
        if (progress) progress->report(stage, static_cast<double>(++done) / static_cast<double>(n));
    });
    return !(progress && progress->cancelled());
}

/// One row of the renderer factory (renderer_factory.cpp): a method id and how to make its renderer.
struct RendererRow {
    std::string id;
    /// `cache` may be null: then everything is built afresh.
    std::function<Result<std::unique_ptr<MethodRenderer>>(const Settings&, BuildCache* cache)> create;
};
/// The factory's rows, in the method table's order (a test checks both hold the same ids).
const std::vector<RendererRow>& rendererTable();

/// Creates the renderer of method `id` (docs/cli.md ids) from its row, with its settings;
/// compiles its shaders. With a `cache` (build_cache.h, which must outlive the renderer) it
/// reuses programs and the CPU stages whose inputs are unchanged since an earlier build.
Result<std::unique_ptr<MethodRenderer>> createRenderer(const std::string& id, const Settings& settings,
                                                       BuildCache* cache = nullptr);

/// Tests only: adds `row` to the factory until the returned guard is destroyed (with a
/// ScopedMethodRow, a dummy method). Not thread-safe.
class ScopedRendererRow {
public:
    explicit ScopedRendererRow(RendererRow row);
    ~ScopedRendererRow();
    ScopedRendererRow(const ScopedRendererRow&) = delete;
    ScopedRendererRow& operator=(const ScopedRendererRow&) = delete;

private:
    std::string id_;
};

/// The standard 2D transform: layout px of a width × height image (y down) → clip space,
/// optionally rotated by `rotateDeg` about the image centre.
glm::mat4 imageTransform(double width, double height, double rotateDeg = 0);

/// The same mapping as a point function in double precision: layout px → image px
/// (perspective divide included), for references of transformed scenes.
std::function<Vec2(Vec2)> layoutToImage(const glm::mat4& transform, double width, double height);

/// A perspective view of the layout on a plane: yaw and pitch in degrees, distance in
/// multiples of the image height; layout centre at the origin.
glm::mat4 cameraTransform(double width, double height, double yawDeg, double pitchDeg, double distance);

}  // namespace gs
