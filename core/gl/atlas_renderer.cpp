#include "atlas_renderer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "build_cache.h"
#include "glyph_atlas.h"
#include "reference_rasterizer.h"
#include "stopwatch.h"

namespace gs {

Result<std::unique_ptr<MethodRenderer>> AtlasRenderer::create(const Settings& s, BuildCache* cache) {
    std::unique_ptr<AtlasRenderer> r(new AtlasRenderer());
    r->settings_ = s.atlas;
    r->cache_ = cache;
    r->bitmapsKey_ = stageKey("atlas", "bitmaps", s);
    auto prog = cachedProgram(cache, "atlas.vert", "atlas.frag", {}, r->createLog_);
    if (!prog.ok()) return makeError(prog.error());
    r->program_ = std::move(prog.value());
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &r->maxTexture_);
    return std::unique_ptr<MethodRenderer>(std::move(r));
}

Result<std::shared_ptr<PreparedScene>> AtlasRenderer::prepare(const Scene& scene, BuildProgress* progress) const {
    auto start = std::chrono::steady_clock::now();
    const Font& font = *scene.font;
    // Bitmaps are per font and per size: another font or size reuses nothing.
    const double S = settings_.px > 0 ? settings_.px : scene.sizePx;
    const std::set<uint32_t> wanted = distinctGlyphs(scene);
    // Refused before rasterizing: at 100,000 px per em one bitmap would take gigabytes.
    auto fits = checkAtlasBitmaps(font, std::vector<uint32_t>(wanted.begin(), wanted.end()), S, maxTexture_);
    if (!fits.ok()) return makeError("atlas: " + fits.error());
    // Bitmaps the BuildCache has (the same bitmaps stage keys, size, font and glyph) are shared.
    char sizeKey[40];
    std::snprintf(sizeKey, sizeof sizeKey, "|size=%.17g|", S);
    GlyphBuild how{id(), "bitmaps", progress, bitmapsKey_.empty() ? nullptr : cache_,
                   bitmapsKey_ + sizeKey + fontKey(scene.font.get())};
    auto rasterize = [&](uint32_t g) -> Result<Bitmap> {
        auto glyph = font.glyph(g);
        if (!glyph.ok()) return makeError(glyph.error());
        Bitmap bm;
        if (settings_.source == AtlasSource::Reference) {
            Box b = glyph.value()->outline.bounds();
            if (b.empty()) return bm;
            // One pixel of padding keeps bilinear filtering from reading a neighbour.
            bm.x0 = static_cast<int>(std::floor(b.lo.x * S)) - 1;
            bm.y0 = static_cast<int>(std::floor(-b.hi.y * S)) - 1;
            bm.w = static_cast<int>(std::ceil(b.hi.x * S)) + 1 - bm.x0;
            bm.h = static_cast<int>(std::ceil(-b.lo.y * S)) + 1 - bm.y0;
            CoverageImage img(bm.w, bm.h);
            rasterizeReference(glyph.value()->outline, placeGlyph(Vec2(-bm.x0, -bm.y0), S), S, img);
            bm.coverage.resize(img.coverage.size());
            for (std::size_t k = 0; k < img.coverage.size(); ++k)
                bm.coverage[k] = static_cast<uint8_t>(std::lround(255.0 * std::clamp(img.coverage[k], 0.0, 1.0)));
            return bm;
        }
        auto ft = font.renderFreeType(g, S, settings_.source == AtlasSource::FreeTypeHinted, Vec2(0.0));
        if (!ft.ok()) return makeError(ft.error());
        const FreeTypeBitmap& f = ft.value();
        if (f.width == 0 || f.height == 0) return bm;
        bm.x0 = f.left - 1;
        bm.y0 = f.top - 1;
        bm.w = f.width + 2;
        bm.h = f.height + 2;
        bm.coverage.assign(static_cast<std::size_t>(bm.w) * bm.h, 0);
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x)
                bm.coverage[static_cast<std::size_t>(y + 1) * bm.w + x + 1] = f.pixels[static_cast<std::size_t>(y) * f.width + x];
        return bm;
    };
    auto made = bitmaps_.makeMissing(wanted, scene.font, S, how, rasterize,
                                     [](const Bitmap& bm) { return bm.coverage.size() + 64; });
    if (!made.ok()) return makeError(made.error());
    auto out = std::make_shared<Prepared>();
    out->sizePx = S;
    out->made = std::move(made.value());
    out->wanted = static_cast<int>(wanted.size());
    out->cpuMs = msSince(start);
    return std::shared_ptr<PreparedScene>(std::move(out));
}

Result<void> AtlasRenderer::uploadPrepared(const Scene& scene, Prepared& p) {
    auto start = std::chrono::steady_clock::now();
    const int rasterized = p.made.built;
    // The bitmaps changed since prepare() counted on them: build the scene again, whole.
    if (!bitmaps_.merge(std::move(p.made), scene.font, p.sizePx)) return setScene(scene);
    const double S = p.sizePx;
    const std::set<uint32_t> wanted = distinctGlyphs(scene);
    const int maxTex = maxTexture_;

    // Pack the scene's glyphs and upload one texture.
    std::vector<uint32_t> order(wanted.begin(), wanted.end());
    std::vector<AtlasRect> sizes;
    for (uint32_t g : order) {
        const Bitmap* bm = bitmaps_.find(g);
        if (!bm)
            return makeError("atlas: glyph " + std::to_string(g) +
                             " has no bitmap; the scene changed between prepare() and upload().");
        sizes.push_back({0, 0, bm->w, bm->h});
    }
    AtlasPacking pack = packAtlas(sizes, 1, 1024, maxTex);
    if (pack.width > maxTex || pack.height > maxTex)
        return makeError("atlas: the glyph atlas needs " + std::to_string(pack.width) + "×" +
                         std::to_string(pack.height) + " texels, past this GPU's limit of " + std::to_string(maxTex) + ".");
    std::vector<uint8_t> pixels(static_cast<std::size_t>(pack.width) * pack.height, 0);
    std::map<uint32_t, AtlasRect>& where = rects_;
    where.clear();
    for (std::size_t i = 0; i < order.size(); ++i) {
        const Bitmap& bm = *bitmaps_.find(order[i]);
        const AtlasRect& r = pack.rects[i];
        where[order[i]] = r;
        for (int y = 0; y < bm.h; ++y)
            std::copy_n(&bm.coverage[static_cast<std::size_t>(y) * bm.w], bm.w,
                        &pixels[static_cast<std::size_t>(r.y + y) * pack.width + r.x]);
    }
    atlasW_ = pack.width;
    atlasH_ = pack.height;
    int levels = 1;
    if (settings_.mipmaps)
        while ((std::max(pack.width, pack.height) >> levels) > 0) ++levels;
    texture_ = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(texture_.get(), levels, GL_R8, pack.width, pack.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture_.get(), 0, 0, 0, pack.width, pack.height, GL_RED, GL_UNSIGNED_BYTE, pixels.data());
    if (levels > 1) glGenerateTextureMipmap(texture_.get());
    glTextureParameteri(texture_.get(), GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(texture_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    quads_.clear();
    double k = scene.sizePx / S;
    int drawn = 0;
    for (const auto& inst : scene.glyphs) {
        const Bitmap& bm = *bitmaps_.find(inst.glyph);
        if (bm.w == 0) continue;
        const AtlasRect& r = where[inst.glyph];
        float W = static_cast<float>(pack.width), H = static_cast<float>(pack.height);
        quads_.addQuad(static_cast<float>(inst.penPx.x + bm.x0 * k), static_cast<float>(inst.penPx.y + bm.y0 * k),
                       static_cast<float>(inst.penPx.x + (bm.x0 + bm.w) * k),
                       static_cast<float>(inst.penPx.y + (bm.y0 + bm.h) * k), r.x / W, r.y / H, (r.x + r.w) / W,
                       (r.y + r.h) / H);
        ++drawn;
    }
    quads_.upload();
    stats_.glyphCount = drawn;
    stats_.gpuBytes = pixels.size() * (levels > 1 ? 4 : 3) / 3 + quads_.gpuBytes();
    // The build's CPU and GL stages, not the time the result waited between them.
    stats_.buildMs = p.cpuMs + msSince(start);
    stats_.stages = createLog_;
    noteStage(stats_.stages, "bitmaps", rasterized, p.wanted - rasterized, p.cpuMs);
    noteStage(stats_.stages, "upload", 1, 0, msSince(start));
    return {};
}

std::optional<AtlasRect> AtlasRenderer::bitmapBox(uint32_t glyph) const {
    const Bitmap* bm = bitmaps_.find(glyph);
    if (!bm || bm->w == 0) return std::nullopt;
    return AtlasRect{bm->x0, bm->y0, bm->w, bm->h};
}

void AtlasRenderer::draw(const DrawParams& p) {
    glUseProgram(program_->get());
    glUniformMatrix4fv(glGetUniformLocation(program_->get(), "uTransform"), 1, GL_FALSE, &p.transform[0][0]);
    glUniform4fv(glGetUniformLocation(program_->get(), "uColor"), 1, &p.color[0]);
    glBindTextureUnit(0, texture_.get());
    glUniform1i(glGetUniformLocation(program_->get(), "uAtlas"), 0);
    quads_.draw();
}

}  // namespace gs
