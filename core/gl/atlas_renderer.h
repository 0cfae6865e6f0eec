// `atlas`: pre-rasterized coverage bitmaps packed in one R8 texture, drawn bilinearly
// (thesis 1.4.1). atlas.px=auto rasterizes at the display size, like a glyph cache.
#pragma once
#include <map>
#include <optional>

#include "atlas_texture.h"
#include "gl_objects.h"
#include "glyph_store.h"
#include "method_renderer.h"
#include "quad_batch.h"

namespace gs {

class AtlasRenderer : public StagedRenderer<AtlasRenderer> {
public:
    static Result<std::unique_ptr<MethodRenderer>> create(const Settings& s, BuildCache* cache = nullptr);
    std::string id() const override { return "atlas"; }
    /// CPU stage: the bitmaps not yet rasterized at this size; upload() packs and uploads them.
    Result<std::shared_ptr<PreparedScene>> prepare(const Scene& scene, BuildProgress* progress) const override;
    void draw(const DrawParams& params) override;
    MethodStats stats() const override { return stats_; }
    std::vector<ProgramSource> programs() const override { return {{"main", "atlas.vert", "atlas.frag", {}}}; }
    /// The last scene's atlas (GL_R8, rows top-down: a bitmap's row 0 is its top).
    AtlasTexture atlasTexture() const { return {texture_.get(), GL_R8, atlasW_, atlasH_, rects_}; }
    /// A glyph's bitmap of the last scene: x, y of its top-left pixel relative to the pen (y
    /// down) and its size, at bitmapSizePx(); none for an empty glyph.
    std::optional<AtlasRect> bitmapBox(uint32_t glyph) const;
    double bitmapSizePx() const { return bitmaps_.sizePx(); }

private:
    friend class StagedRenderer<AtlasRenderer>;
    struct Bitmap {
        int x0 = 0, y0 = 0, w = 0, h = 0;  // pixel box relative to the pen, y down
        std::vector<uint8_t> coverage;     // 0 = empty, 255 = covered
    };
    struct Prepared : PreparedScene {
        double sizePx = 0;        // the bitmaps' size, px per em
        GlyphsMade<Bitmap> made;  // bitmaps the renderer did not have
        int wanted = 0;           // distinct glyphs of the scene
        double cpuMs = 0;
    };
    /// GL stage: packs the scene's bitmaps into one texture, and its quads.
    Result<void> uploadPrepared(const Scene& scene, Prepared& p);
    AtlasSettings settings_;
    BuildCache* cache_ = nullptr;
    std::string bitmapsKey_;  // stageKey "bitmaps" of the settings: the BuildCache's key of a bitmap
    std::shared_ptr<const Program> program_;
    StageLog createLog_;
    Texture texture_;
    QuadBatch quads_;
    GlyphStore<Bitmap> bitmaps_;           // of one font at bitmapSizePx()
    std::map<uint32_t, AtlasRect> rects_;  // the last scene's glyphs in texture_
    int atlasW_ = 0, atlasH_ = 0;
    int maxTexture_ = 0;  // GL_MAX_TEXTURE_SIZE, read at create() (prepare() makes no GL call)
    MethodStats stats_;
};

}  // namespace gs
