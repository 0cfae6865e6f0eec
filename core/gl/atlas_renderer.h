// `atlas`: pre-rasterized coverage bitmaps packed in one R8 texture, drawn bilinearly
// (thesis 1.4.1). atlas.px=auto rasterizes at the display size, like a glyph cache.
#pragma once
#include <map>
#include <optional>

#include "atlas_texture.h"
#include "gl_objects.h"
#include "method_renderer.h"
#include "quad_batch.h"

namespace gs {

class AtlasRenderer : public MethodRenderer {
public:
    static Result<std::unique_ptr<MethodRenderer>> create(const Settings& s);
    std::string id() const override { return "atlas"; }
    Result<void> setScene(const Scene& scene) override;
    /// CPU stage: the bitmaps not yet rasterized at this size; upload() packs and uploads them.
    Result<std::shared_ptr<PreparedScene>> prepare(const Scene& scene, BuildProgress* progress) const override;
    Result<void> upload(const Scene& scene, std::shared_ptr<PreparedScene> prepared) override;
    void draw(const DrawParams& params) override;
    MethodStats stats() const override { return stats_; }
    std::vector<ProgramSource> programs() const override { return {{"main", "atlas.vert", "atlas.frag", {}}}; }
    /// The last scene's atlas (GL_R8, rows top-down: a bitmap's row 0 is its top).
    AtlasTexture atlasTexture() const { return {texture_.get(), GL_R8, atlasW_, atlasH_, rects_}; }
    /// A glyph's bitmap of the last scene: x, y of its top-left pixel relative to the pen (y
    /// down) and its size, at bitmapSizePx(); none for an empty glyph.
    std::optional<AtlasRect> bitmapBox(uint32_t glyph) const;
    double bitmapSizePx() const { return bitmapSizePx_; }

private:
    struct Bitmap {
        int x0 = 0, y0 = 0, w = 0, h = 0;  // pixel box relative to the pen, y down
        std::vector<uint8_t> coverage;     // 0 = empty, 255 = covered
    };
    struct Prepared;
    AtlasSettings settings_;
    Program program_;
    Texture texture_;
    QuadBatch quads_;
    std::map<uint32_t, Bitmap> bitmaps_;
    std::map<uint32_t, AtlasRect> rects_;      // the last scene's glyphs in texture_
    int atlasW_ = 0, atlasH_ = 0;
    std::shared_ptr<const Font> bitmapsFont_;  // the font bitmaps_ belongs to (glyph indices are per font)
    double bitmapSizePx_ = -1;
    int maxTexture_ = 0;  // GL_MAX_TEXTURE_SIZE, read at create() (prepare() makes no GL call)
    MethodStats stats_;
};

}  // namespace gs
