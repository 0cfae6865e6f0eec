// The `slug` method (thesis 4, Lengyel 2017): curve and band textures from core/slug_bands,
// one dilated quad per glyph, coverage from the curves in the pixel shader (shaders/slug*).
// SlugTextures is the GPU half of the data on its own, for other methods that draw with
// slug_common.glsl (the hybrids). Neither builds SDFs nor decides which pixels use Slug.
#pragma once
#include "gl_objects.h"
#include "method_renderer.h"
#include "slug_bands.h"
#include "slug_vertex.h"
#include "triangle_buffer.h"

namespace gs {

/// The curve (RGBA16F / RGBA32F), band (RG16UI) and inline list (RGBA32UI) textures of a SlugData.
class SlugTextures {
public:
    /// Uploads `data`; the error names the GPU limit it passes.
    Result<void> upload(const SlugData& data);
    /// Binds the textures to units `curveUnit`, `bandUnit` and `bandUnit` + 1, and sets
    /// uSlugCurves, uSlugBands, uSlugInline, uSlugInlineStride and uSlugGrowEm of `program` (current).
    void bind(GLuint program, int curveUnit = 0, int bandUnit = 1) const;
    std::size_t gpuBytes() const { return bytes_; }

private:
    Texture curves_, bands_, inline_;
    int stride_ = 1;
    float growEm_ = 0;
    std::size_t bytes_ = 0;
};

/// The auto band count's entry budget: kSlugAutoBudget, or GS_SLUG_AUTO_BUDGET (a developer
/// experiment that changes speed, not coverage).
double slugAutoBudget();
/// The shader defines of the settings' AA mode and fill rule (SLUG_AA_SS, SLUG_AA_WA, SLUG_AA_EXACT,
/// SLUG_EVEN_ODD).
std::vector<std::string> slugDefines(SlugAa aa, bool evenOdd);

class SlugRenderer : public StagedRenderer<SlugRenderer> {
public:
    /// `plain`: the thesis's band walk only (SLUG_PLAIN: no cell shortcut, rays towards +x, +y);
    /// the same coverage, slower — for comparisons.
    static Result<std::unique_ptr<MethodRenderer>> create(const Settings& settings, bool plain = false,
                                                          BuildCache* cache = nullptr);
    std::string id() const override { return "slug"; }
    /// CPU stage: curve and band data and the vertices; upload() makes the textures and buffer.
    Result<std::shared_ptr<PreparedScene>> prepare(const Scene& scene, BuildProgress* progress) const override;
    void draw(const DrawParams& params) override;
    MethodStats stats() const override { return stats_; }
    std::vector<ProgramSource> programs() const override { return {{"main", "slug.vert", "slug.frag", defines_}}; }
    /// The data of the last scene (glyph order: ascending glyph index), for overlays and reports.
    const SlugData& data() const { return *data_; }
    /// Tests: draw() writes (raw coverage, 1 where a root was NaN or infinite, curves evaluated, 1)
    /// unblended, for a float target.
    void setProbe(bool on) { probe_ = on; }

private:
    friend class StagedRenderer<SlugRenderer>;
    struct Prepared : PreparedScene {
        std::shared_ptr<const SlugData> data;
        double curveToleranceEm = 0;  // MethodStats::curveToleranceEm
        StageLog stages;
        std::vector<SlugVertex> verts;
        int drawn = 0;
        double cpuMs = 0;
    };
    /// GL stage: the curve and band textures and the vertex buffer.
    Result<void> uploadPrepared(const Scene& scene, Prepared& p);
    SlugSettings settings_;
    FontSettings fontSettings_;  // which curves exact coverage draws (slugCurvesFont)
    BuildCache* cache_ = nullptr;
    std::vector<std::string> defines_;  // program_'s
    std::shared_ptr<const Program> program_, debugProgram_;
    StageLog createLog_;
    SlugTextures textures_;
    std::shared_ptr<const SlugData> data_ = std::make_shared<const SlugData>();
    TriangleBuffer buffer_;
    float sizePx_ = 1;
    bool probe_ = false;
    MethodStats stats_;
};

}  // namespace gs
