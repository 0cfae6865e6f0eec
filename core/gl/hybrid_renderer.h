// The SDF/Slug hybrids (thesis 5 and our error-driven variant): `hybrid-stencil` (Slug corner
// triangles marking the stencil, then SDF quads), `hybrid-tiles` (Slug and SDF tiles, two
// buffers), `hybrid-combined` (one quad, corner-distance selector) and `hybrid-error` (one quad,
// measured-error selector). Regions come from core/hybrid_regions*; this file only builds GPU
// data and draws. The region view colours Slug pixels blue and SDF pixels red.
#pragma once
#include <map>

#include "atlas_texture.h"
#include "corner_detection.h"
#include "hybrid_regions.h"
#include "hybrid_regions_field.h"
#include "gl_objects.h"
#include "glyph_store.h"
#include "hybrid_batch.h"
#include "method_renderer.h"
#include "slug_renderer.h"

namespace gs {

enum class HybridMode { Stencil, Tiles, Combined, Error };

/// Stencil triangles reach this far (SDF texels) past the outline, so the corner's anti-aliased
/// fringe is drawn by Slug too (thesis 5.2: "scaled slightly"). Measured on Open Sans, 48/96/192
/// px: 0 → 1.19/1.12/1.07, 0.25 → 1.30/1.04/0.77, 0.5 → 1.50/1.09/0.80 grey RMSE; a margin in
/// pixels (1 px: 1.85/1.38/1.19 with an 8-bit field) grows the Slug area where Slug + WA is worse.
constexpr double kStencilMarginTexels = 0.25;
/// The hybrids' SDF spread, texels: the SDF method's default, which covers the ramp at 12 px.
constexpr double kHybridSpreadTexels = 4.0;

/// Pixels of a DebugView::Regions image by the path that drew them; "ink" counts only those
/// with coverage above zero.
struct RegionCounts {
    long slugPixels = 0, sdfPixels = 0;
    long slugInk = 0, sdfInk = 0;
    double slugFraction() const;     // of all pixels the glyph primitives drew
    double slugInkFraction() const;  // of the pixels with ink
};
/// Reads back the classes of the region view (RGBA8, any row order).
RegionCounts countHybridRegions(const std::vector<uint8_t>& rgba, int width, int height);
/// One line for `render --overlay regions`.
std::string describeRegions(const RegionCounts& counts);

class HybridRenderer : public StagedRenderer<HybridRenderer> {
public:
    /// With a `cache`, the programs, the hybrids' SDFs (shared by the four modes), each glyph's
    /// regions and the Slug data whose inputs are unchanged are reused.
    static Result<std::unique_ptr<MethodRenderer>> create(HybridMode mode, const Settings& settings,
                                                          BuildCache* cache = nullptr);
    std::string id() const override;
    /// The per-glyph fields, selectors and regions, Slug bands, the packed atlas and the
    /// vertices (no GL); upload() makes the textures and buffers from them.
    Result<std::shared_ptr<PreparedScene>> prepare(const Scene& scene, BuildProgress* progress) const override;
    void draw(const DrawParams& params) override;
    MethodStats stats() const override { return stats_; }
    /// The hybrids' SDF in channel 0, the selectors (combined, error) after it.
    FieldTexels fieldTexels(uint32_t glyph) const override;

    /// Per glyph of the current scene: its corners and whether any of it is drawn with Slug.
    struct GlyphData {
        HybridField field;            // SDF in channel 0, selectors after it (combined, error)
        Box emBox;                    // exact outline bounds: the quad of stencil, combined, error
        std::vector<Corner> corners;
        bool anySlug = false;
        int markedTexels = 0;         // error: texels marked at any scale
        // Combined, error with selector tiles (see create()): level L in cells of 2^L texels,
        // up to the level of one cell.
        std::vector<TileRegions> selectorTiles;
    };
    const GlyphData* glyph(uint32_t index) const;
    /// A glyph's primitives in the last scene (at its size), or null when it draws nothing.
    const HybridPrimitives* primitives(uint32_t glyph) const {
        auto it = primitives_.find(glyph);
        return it == primitives_.end() ? nullptr : &it->second;
    }
    /// The last scene's field atlas (GL_R16, GL_RG16 or GL_RGBA16; rows bottom-up) and Slug data.
    AtlasTexture atlasTexture() const {
        return {field_.get(), static_cast<GLenum>(channels_ == 1 ? GL_R16 : channels_ == 2 ? GL_RG16 : GL_RGBA16), atlasW_,
                atlasH_, rects_};
    }
    const SlugData& slugData() const { return *slugData_; }
    HybridMode mode() const { return mode_; }
    std::vector<ProgramSource> programs() const override { return programs_; }

private:
    HybridMode mode_ = HybridMode::Stencil;
    // Combined, error: where quads are split into selector and SDF-only tiles (see create()).
    enum class SelectorTiles { Never, Large, Always };
    SelectorTiles selectorTiles_ = SelectorTiles::Never;
    double selectorTilePx_ = 0;  // Large: the smallest texel in pixels; the smallest tile side
    int maxTexture_ = 0;          // GL_MAX_TEXTURE_SIZE, read at create()
    Settings settings_;
    BuildCache* cache_ = nullptr;
    std::shared_ptr<const Program> sdfProgram_, slugProgram_, sdfDebug_, slugDebug_;  // stencil, tiles; combined uses slug*
    StageLog createLog_;
    GlyphStore<GlyphData> glyphs_;
    Texture field_;
    int atlasW_ = 0, atlasH_ = 0, channels_ = 1;
    std::map<uint32_t, AtlasRect> rects_;               // the last scene's fields in field_
    std::map<uint32_t, HybridPrimitives> primitives_;   // the last scene's glyphs, em
    std::vector<ProgramSource> programs_;               // slugProgram_, then sdfProgram_ where built
    SlugTextures slugTextures_;
    std::shared_ptr<const SlugData> slugData_ = std::make_shared<const SlugData>();
    HybridBatch sdfBatch_, slugBatch_;  // combined and error draw everything from slugBatch_
    HybridBatch quadBatch_;             // combined, error with tiles: one quad per glyph (see draw())
    float sizePx_ = 1;
    MethodStats stats_;

    friend class StagedRenderer<HybridRenderer>;
    struct Prepared : PreparedScene {
        std::shared_ptr<const Font> font;  // whose curves it drew: the scene's, or slugCurvesFont's sibling
        double curveToleranceEm = 0;       // that sibling's split, MethodStats::curveToleranceEm; 0: the scene's
        GlyphsMade<GlyphData> made;  // glyphs new to this renderer
        std::shared_ptr<const SlugData> slug;
        StageLog stages;
        int atlasW = 0, atlasH = 0, channels = 1;
        std::vector<uint16_t> pixels;     // the field atlas, `channels` a texel
        HybridBatch sdfBatch, slugBatch;  // vertices only
        // Where glyphs are tiled: one quad per glyph of the whole scene, for views in which
        // tiles would not draw its pixels (see draw()).
        HybridBatch quadBatch;
        std::map<uint32_t, HybridPrimitives> primitives;  // per glyph drawn, em
        std::map<uint32_t, AtlasRect> rects;              // per glyph drawn, its field in `pixels`
        int drawn = 0;
        double sizePx = 1;
        double cpuMs = 0;
    };
    /// GL stage: the field atlas and Slug textures and the vertex buffers.
    Result<void> uploadPrepared(const Scene& scene, Prepared& p);
    /// The regions of a glyph over its hybrid SDF `sdf` (channel 0 of the result's field).
    GlyphData build(const Outline& outline, const HybridField& sdf) const;
    HybridPrimitives primitivesOf(const GlyphData& d, bool slug, double sizePx) const;
    void useProgram(GLuint program, const DrawParams& p, bool slug) const;
};

}  // namespace gs
