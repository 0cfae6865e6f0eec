// The distance-field methods (`sdf`, `msdf`, `mtsdf`): per-glyph fields from a generator, packed
// in one atlas (R8 or R16 for SDF, RGBA8 or RGBA16 for MSDF/MTSDF: the fields' bits), one quad per
// glyph covering the field.
// Which generator and fragment shader is the caller's choice (see renderer_factory.cpp).
#pragma once
#include <functional>
#include <map>

#include "atlas_texture.h"
#include "distance_field.h"
#include "glyph_atlas.h"
#include "gl_objects.h"
#include "glyph_store.h"
#include "method_renderer.h"
#include "quad_batch.h"

namespace gs {

struct FieldMethod {
    std::string id;                                   // "sdf", "msdf", "mtsdf"
    std::string fragShader;                           // "sdf.frag", "msdf.frag"
    std::vector<std::string> defines;                 // e.g. "SMOOTH_STEP"
    std::function<DistanceField(const Outline&)> generate;
    std::vector<std::pair<std::string, float>> uniforms;  // set at every draw, e.g. {"uBlendFrom", 1}
    // Quads of the outline's box dilated by half a pixel on screen (field_dilate.vert) instead of
    // the whole field: the same pixels, without drawing the field's padding.
    bool boxQuads = false;
    std::string fieldKey;                             // the generator's inputs (stageKey "fields"); "" = not cached
};

class FieldRenderer : public StagedRenderer<FieldRenderer> {
public:
    /// With a `cache`, the program and the fields whose fieldKey, font and glyph match are reused.
    static Result<std::unique_ptr<MethodRenderer>> create(FieldMethod method, BuildCache* cache = nullptr);
    std::string id() const override { return method_.id; }
    /// CPU stage: the fields of the glyphs not yet built (the expensive part); upload() packs
    /// the atlas and makes the texture and quads.
    Result<std::shared_ptr<PreparedScene>> prepare(const Scene& scene, BuildProgress* progress) const override;
    void draw(const DrawParams& params) override;
    MethodStats stats() const override { return stats_; }
    std::vector<ProgramSource> programs() const override {
        return {{"main", method_.boxQuads ? "field_dilate.vert" : "sdf.vert", method_.fragShader, method_.defines}};
    }
    /// The float uniforms the method's settings fix, set at every draw (e.g. uBlendFrom).
    const std::vector<std::pair<std::string, float>>& fixedUniforms() const { return method_.uniforms; }
    /// Whether glyphs are drawn as box quads (field_dilate.vert) rather than the whole field's quad.
    bool drawsBoxQuads() const { return method_.boxQuads; }
    /// The last scene's atlas (GL_R8 or GL_R16 for one channel, GL_RGBA8 or GL_RGBA16 for more;
    /// rows bottom-up: a field's row v = 0 is its bottom).
    AtlasTexture atlasTexture() const {
        const GLenum format = channels_ == 1 ? (wide_ ? GL_R16 : GL_R8) : (wide_ ? GL_RGBA16 : GL_RGBA8);
        return {texture_.get(), format, atlasW_, atlasH_, rects_};
    }
    /// The field of a glyph of the current scene (for overlays and the loupe), or null.
    const DistanceField* field(uint32_t glyph) const;
    FieldTexels fieldTexels(uint32_t glyph) const override;
    /// Mean generation time per glyph of the fields built so far, ms.
    double msPerGlyph() const;

private:
    friend class StagedRenderer<FieldRenderer>;
    struct Prepared : PreparedScene {
        GlyphsMade<DistanceField> made;  // fields the renderer did not have
        StageLog stages;
        double cpuMs = 0;
    };
    /// GL stage: packs the scene's fields into one atlas texture, and its quads.
    Result<void> uploadPrepared(const Scene& scene, Prepared& p);
    // Two triangles over the outline's box of field `g` (atlas rect `r`) at the pen, for field_dilate.vert.
    void addBoxQuad(const FieldGrid& g, const AtlasRect& r, Vec2 penPx, double sizePx);
    FieldMethod method_;
    BuildCache* cache_ = nullptr;
    std::shared_ptr<const Program> program_;
    StageLog createLog_;                      // the program's compile or reuse
    Texture texture_;
    QuadBatch quads_;
    GlyphStore<DistanceField> fields_;
    int atlasW_ = 0, atlasH_ = 0, channels_ = 1;
    bool wide_ = false;  // 16-bit texels
    std::map<uint32_t, AtlasRect> rects_;  // the last scene's glyphs in texture_
    float spread_ = 4;
    float fieldRes_ = 64, sizePx_ = 1;  // texels per em, layout px per em: box quads' dilation
    MethodStats stats_;
};

}  // namespace gs
