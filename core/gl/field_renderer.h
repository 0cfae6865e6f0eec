// The distance-field methods (`sdf`, `msdf`): per-glyph fields from a generator, packed in
// one atlas (R8 for SDF, RGBA8 for MSDF/MTSDF), one quad per glyph covering the field.
// Which generator and fragment shader is the caller's choice (see renderer_factory.cpp).
#pragma once
#include <functional>
#include <map>

#include "atlas_texture.h"
#include "distance_field.h"
#include "gl_objects.h"
#include "method_renderer.h"
#include "quad_batch.h"

namespace gs {

struct FieldMethod {
    std::string id;                                   // "sdf", "msdf"
    std::string fragShader;                           // "sdf.frag", "msdf.frag"
    std::vector<std::string> defines;                 // e.g. "SMOOTH_STEP"
    std::function<DistanceField(const Outline&)> generate;
};

class FieldRenderer : public MethodRenderer {
public:
    static Result<std::unique_ptr<MethodRenderer>> create(FieldMethod method);
    std::string id() const override { return method_.id; }
    Result<void> setScene(const Scene& scene) override;
    /// CPU stage: the fields of the glyphs not yet built (the expensive part); upload() packs
    /// the atlas and makes the texture and quads.
    Result<std::shared_ptr<PreparedScene>> prepare(const Scene& scene, BuildProgress* progress) const override;
    Result<void> upload(const Scene& scene, std::shared_ptr<PreparedScene> prepared) override;
    void draw(const DrawParams& params) override;
    MethodStats stats() const override { return stats_; }
    std::vector<ProgramSource> programs() const override {
        return {{"main", "sdf.vert", method_.fragShader, method_.defines}};
    }
    /// The last scene's atlas (GL_R8 for one channel, GL_RGBA8 for more; rows bottom-up: a
    /// field's row v = 0 is its bottom).
    AtlasTexture atlasTexture() const {
        return {texture_.get(), static_cast<GLenum>(channels_ == 1 ? GL_R8 : GL_RGBA8), atlasW_, atlasH_, rects_};
    }
    /// The field of a glyph of the current scene (for overlays and the loupe), or null.
    const DistanceField* field(uint32_t glyph) const;
    FieldTexels fieldTexels(uint32_t glyph) const override;
    /// Mean generation time per glyph of the fields built so far, ms.
    double msPerGlyph() const;

private:
    FieldMethod method_;
    Program program_;
    Texture texture_;
    QuadBatch quads_;
    std::map<uint32_t, DistanceField> fields_;
    std::shared_ptr<const Font> fieldsFont_;  // the font fields_ belongs to (glyph indices are per font)
    int atlasW_ = 0, atlasH_ = 0, channels_ = 1;
    std::map<uint32_t, AtlasRect> rects_;  // the last scene's glyphs in texture_
    float spread_ = 4;
    MethodStats stats_;
};

}  // namespace gs
