#include "hybrid_renderer.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <set>

#include "build_cache.h"
#include "glyph_atlas.h"
#include "hybrid_regions.h"
#include "hybrid_regions_error.h"
#include "sdf_generator.h"
#include "stopwatch.h"

namespace gs {

namespace {

/// hybrid-error draws selector tiles (see create()) where one field texel covers at least this
/// many pixels, and one quad per glyph below. Measured on the H100 (Open Sans, one-texel tiles
/// against one quad, Slug + WA = 1): 0.642 against 0.563 at 48 px (0.75 px a texel), 0.412
/// against 0.600 at 96 px (1.5 px), 0.417 against 0.694 at 192 px (3 px); at 24 px tiles of
/// 0.375 px took 2.6 times as long. It is also the smallest side of a tile in pixels when tiles
/// are forced at every size (GS_HYBRID_SELECTOR_TILES=1): the finest level of 2^L texels that
/// reaches it.
constexpr double kSelectorTilePx = 1.5;

}  // namespace

// [SECTION] region counts

double RegionCounts::slugFraction() const {
    long all = slugPixels + sdfPixels;
    return all ? static_cast<double>(slugPixels) / static_cast<double>(all) : 0.0;
}

double RegionCounts::slugInkFraction() const {
    long all = slugInk + sdfInk;
    return all ? static_cast<double>(slugInk) / static_cast<double>(all) : 0.0;
}

RegionCounts countHybridRegions(const std::vector<uint8_t>& rgba, int width, int height) {
    RegionCounts c;
    for (std::size_t i = 0; i < static_cast<std::size_t>(width) * height; ++i) {
        uint8_t r = rgba[4 * i], g = rgba[4 * i + 1], b = rgba[4 * i + 2];
        // hybrid_common.glsl: Slug (g, g, 255), SDF (255, g, g), g = 200 · (1 − coverage).
        bool slug = b == 255 && r == g && r <= 200, sdf = r == 255 && b == g && b <= 200;
        bool ink = g < 200;
        if (slug) ++c.slugPixels, c.slugInk += ink;
        if (sdf) ++c.sdfPixels, c.sdfInk += ink;
    }
    return c;
}

std::string describeRegions(const RegionCounts& c) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "regions: Slug %.1f%% / SDF %.1f%% of the %ld pixels drawn; of the %ld with ink, Slug %.1f%% (blue: Slug, red: SDF)",
                  100 * c.slugFraction(), 100 * (1 - c.slugFraction()), c.slugPixels + c.sdfPixels,
                  c.slugInk + c.sdfInk, 100 * c.slugInkFraction());
    return buf;
}

// [SECTION] creation

Result<std::unique_ptr<MethodRenderer>> HybridRenderer::create(HybridMode mode, const Settings& s, BuildCache* cache) {
    std::unique_ptr<HybridRenderer> r(new HybridRenderer());
    r->cache_ = cache;
    r->mode_ = mode;
    r->settings_ = s;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &r->maxTexture_);  // for prepare(), which makes no GL call
    // Selector tiles: the quads of combined shading and hybrid-error split into tiles where the
    // selector can pick Slug, drawn with the selecting shader, and the rest, drawn with the plain
    // SDF shader (core/hybrid_regions.h selectorTiles): the same pixels, two draw calls.
    // hybrid-error uses them where a texel covers kSelectorTilePx pixels or more; combined
    // shading keeps the thesis's one quad per glyph. For A/B timing on a GPU (like
    // GS_SLUG_DEFINES): GS_HYBRID_SELECTOR_TILES=0 never, =1 at every size (both methods), and
    // GS_HYBRID_SELECTOR_TILE_PX the smallest tile side in pixels.
    const char* tilesEnv = std::getenv("GS_HYBRID_SELECTOR_TILES");
    const std::string tiles = tilesEnv ? tilesEnv : "";
    const bool selecting = mode == HybridMode::Combined || mode == HybridMode::Error;
    r->selectorTiles_ = !selecting || tiles == "0" ? SelectorTiles::Never
                        : tiles == "1"             ? SelectorTiles::Always
                        : mode == HybridMode::Error ? SelectorTiles::Large
                                                    : SelectorTiles::Never;
    const char* tilePxEnv = std::getenv("GS_HYBRID_SELECTOR_TILE_PX");
    r->selectorTilePx_ = tilePxEnv && *tilePxEnv ? std::max(0.0, std::atof(tilePxEnv)) : kSelectorTilePx;
    std::vector<std::string> defines = slugDefines(s.hybrid.slugAa, false);
    if (s.sdf.smoothStep) defines.push_back("SMOOTH_STEP");
    if (mode == HybridMode::Error) defines.push_back("HYBRID_ERROR");
    auto build = [&](const std::string& frag, bool debug, std::shared_ptr<const Program>& out) -> Result<void> {
        std::vector<std::string> d = defines;
        if (debug) d.push_back("HYBRID_REGIONS");
        auto p = cachedProgram(cache, "hybrid.vert", frag, d, r->createLog_);
        if (!p.ok()) return makeError(p.error());
        out = std::move(p.value());
        if (!debug) r->programs_.push_back({&out == &r->slugProgram_ ? "slug" : "sdf", "hybrid.vert", frag, d});
        return {};
    };
    bool split = mode == HybridMode::Stencil || mode == HybridMode::Tiles;
    const std::string slugFrag = split ? "hybrid_slug.frag" : "hybrid_combined.frag";
    for (bool debug : {false, true}) {
        auto ok = build(slugFrag, debug, debug ? r->slugDebug_ : r->slugProgram_);
        if (!ok.ok()) return makeError(ok.error());
        if (!split && r->selectorTiles_ == SelectorTiles::Never) continue;
        ok = build("hybrid_sdf.frag", debug, debug ? r->sdfDebug_ : r->sdfProgram_);
        if (!ok.ok()) return makeError(ok.error());
    }
    return std::unique_ptr<MethodRenderer>(std::move(r));
}

std::string HybridRenderer::id() const {
    switch (mode_) {
        case HybridMode::Stencil: return "hybrid-stencil";
        case HybridMode::Tiles: return "hybrid-tiles";
        case HybridMode::Combined: return "hybrid-combined";
        case HybridMode::Error: return "hybrid-error";
    }
    return "hybrid";
}

FieldTexels HybridRenderer::fieldTexels(uint32_t index) const {
    FieldTexels t;
    const GlyphData* g = glyph(index);
    if (!g || g->field.grid.width == 0) return t;
    const HybridField* f = &g->field;
    t.grid = &f->grid;
    t.value = [f](int u, int v, int c) { return f->value(u, v, c); };
    t.distanceTexels = [f](Vec2 p) { return hybridSdfTexels(*f, p); };
    return t;
}

const HybridRenderer::GlyphData* HybridRenderer::glyph(uint32_t index) const { return glyphs_.find(index); }

// [SECTION] per-glyph data

namespace {

bool anyAboveHalf(const std::vector<uint8_t>& selector) {
    for (uint8_t v : selector)
        if (v > 127) return true;
    return false;
}

/// The selector tiles in cells of 1, 2, 4, … texels, up to one cell for the whole grid.
std::vector<TileRegions> selectorTileLevels(const FieldGrid& grid, const std::vector<std::vector<uint8_t>>& selectors) {
    std::vector<TileRegions> levels;
    for (int cell = 1;; cell *= 2) {
        levels.push_back(selectorTiles(grid, selectors, cell));
        if (levels.back().cols == 1 && levels.back().rows == 1) return levels;
    }
}

/// The finest level whose cell is at least `minPx` pixels at `texelPx` pixels per texel (the
/// coarsest there is when none is).
const TileRegions& selectorTileLevel(const std::vector<TileRegions>& levels, double texelPx, double minPx) {
    std::size_t level = 0;
    while (level + 1 < levels.size() && static_cast<double>(1 << level) * texelPx < minPx) ++level;
    return levels[level];
}

/// How far past the outline box the selector tiles reach, in layout px at `texelPx` px a texel:
/// they cover the field's box, whose margin is the spread + 1 texels.
double tileMarginPx(double texelPx) { return (std::ceil(kHybridSpreadTexels) + 1) * texelPx; }

/// Whether selector tiles draw the one quad's pixels under `p`. The view must keep layout axes on
/// screen axes: then a tile's corner on a neighbour's edge lands exactly on that edge, whatever
/// the rounding (rotated or in perspective, such T-junctions left hairline cracks, measured on
/// llvmpipe). And the tiles' margin past the outline box, `marginPx` layout px, must stay a pixel
/// on screen, past the one quad's half-pixel dilation.
bool tilesDrawTheQuadsPixels(const DrawParams& p, double marginPx) {
    const glm::mat4& m = p.transform;
    if (m[0].y != 0.0f || m[1].x != 0.0f || m[0].w != 0.0f || m[1].w != 0.0f || m[3].w <= 0.0f) return false;
    double sx = std::abs(m[0].x) * 0.5 * p.viewportPx.x / m[3].w, sy = std::abs(m[1].y) * 0.5 * p.viewportPx.y / m[3].w;
    return marginPx * std::min(sx, sy) >= 1.0;
}

}  // namespace

HybridRenderer::GlyphData HybridRenderer::build(const Outline& outline, const HybridField& sdf) const {
    const HybridSettings& h = settings_.hybrid;
    GlyphData d;
    d.field = sdf;
    d.emBox = outline.bounds();
    d.corners = detectCorners(outline, h.thetaMaxDeg);
    switch (mode_) {
        case HybridMode::Stencil:
        case HybridMode::Tiles: d.anySlug = !d.corners.empty(); break;
        case HybridMode::Combined: {
            auto sel = cornerSelector(d.field.grid, d.corners, h.cornerRadiusTexels);
            d.anySlug = anyAboveHalf(sel);
            if (selectorTiles_ != SelectorTiles::Never) d.selectorTiles = selectorTileLevels(d.field.grid, {sel});
            appendSelectors(d.field, {sel});
            break;
        }
        case HybridMode::Error: {
            std::vector<std::vector<uint8_t>> selectors;
            std::vector<uint8_t> any(static_cast<std::size_t>(d.field.grid.width) * d.field.grid.height, 0);
            for (double scale : {1.0, 2.0, 4.0}) {
                ErrorMaskOptions o;
                o.maxErrorGrey = h.maxErrorGrey;
                o.scales = {scale};
                o.smoothStep = settings_.sdf.smoothStep;
                o.slugAa = h.slugAa;
                ErrorMask m = measureSdfError(outline, d.field, o);
                for (std::size_t i = 0; i < any.size(); ++i) any[i] |= m.marked[i];
                selectors.push_back(errorSelector(m));
                d.anySlug = d.anySlug || anyAboveHalf(selectors.back());
            }
            for (uint8_t v : any) d.markedTexels += v;
            if (selectorTiles_ != SelectorTiles::Never) d.selectorTiles = selectorTileLevels(d.field.grid, selectors);
            appendSelectors(d.field, selectors);
            break;
        }
    }
    return d;
}

HybridPrimitives HybridRenderer::primitivesOf(const GlyphData& d, bool slug, double sizePx) const {
    HybridPrimitives out;
    const FieldGrid& fg = d.field.grid;
    switch (mode_) {
        case HybridMode::Stencil:
            out.sdf.addBox(d.emBox.lo, d.emBox.hi, true);
            if (slug)
                for (const Triangle& t : buildStencilRegions(d.corners, settings_.hybrid, kStencilMarginTexels).triangles)
                    out.slug.addTriangle(t[0], t[1], t[2]);
            break;
        case HybridMode::Tiles: {
            TileRegions t = buildTileRegions(fg.originEm, fg.originEm + Vec2(fg.width, fg.height) / fg.res, d.corners,
                                             settings_.hybrid, sizePx);
            for (const TileRect& r : t.sdfTiles) out.sdf.addBox(t.box(r).lo, t.box(r).hi);
            if (slug)
                for (const TileRect& r : t.slugTiles) out.slug.addBox(t.box(r).lo, t.box(r).hi);
            break;
        }
        case HybridMode::Combined:
        case HybridMode::Error: {
            // Tiles cover the field's box; the one quad is the outline box dilated by half a
            // pixel. They draw the same pixels while the field's margin (spread + 1 texels)
            // is at least a pixel; below that, and where no tile is SDF-only, one quad.
            const double texelPx = sizePx / fg.res;
            const bool tiled = selectorTiles_ == SelectorTiles::Always ||
                               (selectorTiles_ == SelectorTiles::Large && texelPx >= selectorTilePx_);
            const TileRegions* t = nullptr;
            if (tiled && tileMarginPx(texelPx) >= 1.0) t = &selectorTileLevel(d.selectorTiles, texelPx, selectorTilePx_);
            if (selectorTiles_ != SelectorTiles::Never) out.quad.addBox(d.emBox.lo, d.emBox.hi, true);
            if (!t || t->sdfTiles.empty()) {
                out.slug.addBox(d.emBox.lo, d.emBox.hi, true);
                break;
            }
            for (const TileRect& r : t->sdfTiles) out.sdf.addBox(t->box(r).lo, t->box(r).hi);
            for (const TileRect& r : t->slugTiles) (slug ? out.slug : out.sdf).addBox(t->box(r).lo, t->box(r).hi);
            break;
        }
    }
    return out;
}

// [SECTION] scene: prepare (CPU, any thread) then upload (GL thread)

Result<std::shared_ptr<PreparedScene>> HybridRenderer::prepare(const Scene& scene, BuildProgress* progress) const {
    auto start = std::chrono::steady_clock::now();
    auto out = std::make_shared<Prepared>();
    SlugSettings slug;  // the hybrids' Slug: default bands and precision, hybrid.slug_aa
    slug.aa = settings_.hybrid.slugAa;
    // The curves every part draws: with the exact coverage the Slug region needs a finer split
    // of a CFF font's cubics (slugCurvesFont), and the field and the error mask take the same
    // one, so that the mask weighs the field against the Slug pixels it hands over to (on
    // Linux Libertine hybrid-error reads 0.20 instead of 0.30 at 96 px, RESULTS.md).
    auto curves = slugCurvesFont(scene.font, settings_.font, slug);
    if (!curves.ok()) return makeError(curves.error());
    const std::shared_ptr<const Font>& drawn = curves.value();
    out->font = drawn;
    if (drawn != scene.font) out->curveToleranceEm = drawn->cubicToleranceEm();
    // glyphs_ is of one font (glyph indices are per font); upload() drops it for another font.
    const bool cached = glyphs_.holds(drawn);
    const std::set<uint32_t> wanted = distinctGlyphs(scene);
    const std::vector<uint32_t> missing = glyphs_.missing(wanted, drawn);
    // Per glyph two stages (so not GlyphStore::makeMissing, which makes one), each looked up in
    // the BuildCache by its inputs: the hybrids' SDF (the method table's "sdf" stage: the same
    // for the four modes) and the regions over it (the "regions" stage, with the SDF's inputs
    // and the selector-tile choice).
    const std::string font = fontKey(drawn.get());
    const std::string sdfKey = "hybrid " + stageKey(id(), "sdf", settings_) + "|" + font;
    const std::string regionsKey = id() + " " + stageKey(id(), "sdf", settings_) + " " +
                                   stageKey(id(), "regions", settings_) + "|tiles=" +
                                   std::to_string(static_cast<int>(selectorTiles_)) + "|" + font;
    std::vector<std::shared_ptr<const GlyphData>> made(missing.size());
    std::vector<std::string> errors(missing.size());
    std::atomic<int> sdfBuilt{0}, regionsBuilt{0};
    std::atomic<long> sdfMicros{0}, regionsMicros{0};
    auto buildStart = std::chrono::steady_clock::now();
    bool finished = parallelForWithProgress(missing.size(), progress, "fields and regions", [&](std::size_t i) {
        const std::string g = std::to_string(missing[i]);
        if (cache_)
            if ((made[i] = cache_->find<GlyphData>(regionsKey + g))) return;
        auto glyph = drawn->glyph(missing[i]);
        if (!glyph.ok()) {
            errors[i] = glyph.error();
            return;
        }
        const Outline& outline = glyph.value()->outline;
        if (outline.empty()) {
            made[i] = std::make_shared<const GlyphData>();
            return;
        }
        std::shared_ptr<const HybridField> sdf = cache_ ? cache_->find<HybridField>(sdfKey + g) : nullptr;
        if (!sdf) {
            auto t0 = std::chrono::steady_clock::now();
            // The hybrids' SDF: thesis 5's 64 per em, the SDF's default spread, 16 bits (hybrid_regions_field.h).
            sdf = std::make_shared<const HybridField>(generateHybridSdf(outline, settings_.hybrid.sdfRes, kHybridSpreadTexels));
            sdfMicros += static_cast<long>(1000 * msSince(t0));
            ++sdfBuilt;
            if (cache_) cache_->store(sdfKey + g, sdf, sdf->texels.size() * sizeof(uint16_t) + 64, drawn);
        }
        auto t1 = std::chrono::steady_clock::now();
        made[i] = std::make_shared<const GlyphData>(build(outline, *sdf));
        regionsMicros += static_cast<long>(1000 * msSince(t1));
        ++regionsBuilt;
        if (cache_)
            cache_->store(regionsKey + g, made[i],
                          made[i]->field.texels.size() * sizeof(uint16_t) + made[i]->corners.size() * sizeof(Corner) + 256,
                          drawn);
    });
    if (!finished) return makeError(id() + ": the build was cancelled.");
    for (const auto& e : errors)
        if (!e.empty()) return makeError(e);
    const int glyphCount = static_cast<int>(wanted.size());
    // Each stage's time is its share of the parallel section's wall time, split by the stages'
    // summed per-glyph times (the section's cache look-ups and waits go with them).
    const double sectionMs = msSince(buildStart), work = static_cast<double>(sdfMicros + regionsMicros);
    const double sdfMs = work > 0 ? sectionMs * static_cast<double>(sdfMicros) / work : 0;
    noteStage(out->stages, "sdf", sdfBuilt, glyphCount - sdfBuilt, sdfMs);
    noteStage(out->stages, "regions", regionsBuilt, glyphCount - regionsBuilt, sectionMs - sdfMs);
    std::map<uint32_t, const GlyphData*> data;
    if (cached)
        for (uint32_t g : wanted)
            if (const GlyphData* d = glyphs_.find(g)) data[g] = d;
    for (std::size_t i = 0; i < missing.size(); ++i) data[missing[i]] = made[i].get();

    // Slug data only for the glyphs that draw any pixel with Slug.
    if (progress) progress->report("Slug bands", 0);
    std::vector<uint32_t> slugGlyphs;
    for (uint32_t g : wanted)
        if (data[g]->anySlug) slugGlyphs.push_back(g);
    auto bandsStart = std::chrono::steady_clock::now();
    bool bandsReused = false;
    auto built = cachedSlugData(cache_, drawn, slugGlyphs, slug, slugAutoBudget(), bandsReused);
    if (!built.ok()) return makeError(built.error());
    out->slug = std::move(built.value());
    noteStage(out->stages, "bands", bandsReused ? 0 : 1, bandsReused ? 1 : 0, msSince(bandsStart));
    auto geometryStart = std::chrono::steady_clock::now();
    std::map<uint32_t, const SlugGlyphInfo*> slugInfo;
    for (const auto& g : out->slug->glyphs) slugInfo[g.glyph] = &g;

    // The field atlas: R16, RG16 (combined) or RGBA16 (error).
    if (progress) progress->report("atlas and regions", 0);
    std::vector<uint32_t> order;
    std::vector<AtlasRect> sizes;
    for (uint32_t g : wanted)
        if (data[g]->field.grid.width > 0) order.push_back(g), sizes.push_back({0, 0, data[g]->field.grid.width, data[g]->field.grid.height});
    AtlasPacking pack = packAtlas(sizes, 1, 1024, maxTexture_);  // padding 1 of zeros: selectorTiles relies on it
    // Refused before the pixels are filled, and before upload() changes anything.
    if (pack.width > maxTexture_ || pack.height > maxTexture_)
        return makeError(id() + ": the field atlas needs " + std::to_string(pack.width) + "×" + std::to_string(pack.height) +
                         " texels, past this GPU's limit of " + std::to_string(maxTexture_) +
                         "; lower hybrid.sdf_res or the text.");
    const int channels = mode_ == HybridMode::Combined ? 2 : mode_ == HybridMode::Error ? 4 : 1;
    out->atlasW = pack.width;
    out->atlasH = pack.height;
    out->channels = channels;
    out->pixels.assign(static_cast<std::size_t>(pack.width) * pack.height * channels, 0);
    std::map<uint32_t, AtlasRect>& where = out->rects;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const HybridField& f = data[order[i]]->field;
        const AtlasRect& r = pack.rects[i];
        where[order[i]] = r;
        for (int v = 0; v < f.grid.height; ++v)
            for (int u = 0; u < f.grid.width; ++u)
                for (int c = 0; c < channels; ++c)
                    out->pixels[(static_cast<std::size_t>(r.y + v) * pack.width + r.x + u) * channels + c] =
                        f.texels[(static_cast<std::size_t>(v) * f.grid.width + u) * channels + c];
    }

    // Region geometry depends on the intended size (margins, tile cells): once per glyph.
    const double s = scene.sizePx;
    for (uint32_t g : order) out->primitives[g] = primitivesOf(*data[g], slugInfo.count(g) > 0, s);
    for (const auto& inst : scene.glyphs) {
        auto it = where.find(inst.glyph);
        if (it == where.end()) continue;
        const FieldGrid& fg = data[inst.glyph]->field.grid;
        HybridPlacement p;
        p.penPx = inst.penPx;
        p.sizePx = s;
        p.fieldOriginEm = fg.originEm;
        p.fieldRes = fg.res;
        p.atlasTexel = Vec2(it->second.x, it->second.y);
        auto si = slugInfo.find(inst.glyph);
        p.slug = si == slugInfo.end() ? nullptr : si->second;
        const HybridPrimitives& prims = out->primitives[inst.glyph];
        out->sdfBatch.add(p, prims.sdf);
        out->slugBatch.add(p, prims.slug);
        out->quadBatch.add(p, prims.quad);
        ++out->drawn;
    }
    for (std::size_t i = 0; i < missing.size(); ++i) out->made.glyphs.emplace_back(missing[i], std::move(made[i]));
    out->made.built = regionsBuilt;
    out->made.reusesStore = cached;
    out->sizePx = s;
    noteStage(out->stages, "geometry", 1, 0, msSince(geometryStart));
    out->cpuMs = msSince(start);
    return std::shared_ptr<PreparedScene>(std::move(out));
}

Result<void> HybridRenderer::uploadPrepared(const Scene& scene, Prepared& p) {
    auto start = std::chrono::steady_clock::now();
    // The glyphs changed since prepare() counted on them: build the scene again, whole.
    if (!glyphs_.merge(std::move(p.made), p.font)) return setScene(scene);
    slugData_ = std::move(p.slug);
    auto up = slugTextures_.upload(*slugData_);
    if (!up.ok()) return up;
    atlasW_ = p.atlasW;
    atlasH_ = p.atlasH;
    const int channels = channels_ = p.channels;
    rects_ = std::move(p.rects);
    primitives_ = std::move(p.primitives);
    const GLenum internal = channels == 1 ? GL_R16 : channels == 2 ? GL_RG16 : GL_RGBA16;
    const GLenum format = channels == 1 ? GL_RED : channels == 2 ? GL_RG : GL_RGBA;
    field_ = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(field_.get(), 1, internal, atlasW_, atlasH_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glTextureSubImage2D(field_.get(), 0, 0, 0, atlasW_, atlasH_, format, GL_UNSIGNED_SHORT, p.pixels.data());
    glTextureParameteri(field_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(field_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(field_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(field_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    sdfBatch_.takeVertices(p.sdfBatch);
    slugBatch_.takeVertices(p.slugBatch);
    sdfBatch_.upload();
    slugBatch_.upload();
    if (sdfBatch_.vertexCount() == 0) p.quadBatch.clear();  // nothing tiled: slugBatch_ is one quad per glyph
    quadBatch_.takeVertices(p.quadBatch);
    quadBatch_.upload();
    sizePx_ = static_cast<float>(p.sizePx);
    stats_.glyphCount = p.drawn;
    // Tiled glyphs take two calls in upright views (a view that rotates, tilts or shrinks them
    // takes one: see draw()).
    stats_.drawCalls = mode_ == HybridMode::Stencil || mode_ == HybridMode::Tiles || sdfBatch_.vertexCount() > 0 ? 2 : 1;
    stats_.gpuBytes = p.pixels.size() * sizeof(uint16_t) + slugTextures_.gpuBytes() + sdfBatch_.gpuBytes() +
                      slugBatch_.gpuBytes() + quadBatch_.gpuBytes();
    // The build's CPU and GL stages, not the time the result waited between them.
    stats_.buildMs = p.cpuMs + msSince(start);
    stats_.curveToleranceEm = p.curveToleranceEm;
    stats_.stages = createLog_;
    for (const auto& st : p.stages) noteStage(stats_.stages, st.name, st.built, st.reused, st.ms);
    noteStage(stats_.stages, "upload", 1, 0, msSince(start));
    return {};
}

// [SECTION] drawing

void HybridRenderer::useProgram(GLuint prog, const DrawParams& p, bool slug) const {
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "uTransform"), 1, GL_FALSE, &p.transform[0][0]);
    glUniform2f(glGetUniformLocation(prog, "uViewport"), p.viewportPx.x, p.viewportPx.y);
    glUniform1f(glGetUniformLocation(prog, "uSizePx"), sizePx_);
    glUniform1f(glGetUniformLocation(prog, "uFieldRes"), static_cast<float>(settings_.hybrid.sdfRes));
    glUniform4fv(glGetUniformLocation(prog, "uColor"), 1, &p.color[0]);
    glUniform2f(glGetUniformLocation(prog, "uAtlasSize"), static_cast<float>(atlasW_), static_cast<float>(atlasH_));
    glUniform1f(glGetUniformLocation(prog, "uSpread"), static_cast<float>(kHybridSpreadTexels));
    glBindTextureUnit(0, field_.get());
    glUniform1i(glGetUniformLocation(prog, "uField"), 0);
    if (slug) slugTextures_.bind(prog, 1, 2);
}

void HybridRenderer::draw(const DrawParams& p) {
    const bool debug = p.debug == DebugView::Regions;
    if (debug) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
    }
    auto name = [](const std::shared_ptr<const Program>& prog) { return prog ? prog->get() : 0u; };
    GLuint slugProg = name(debug ? slugDebug_ : slugProgram_);
    GLuint sdfProg = name(debug ? sdfDebug_ : sdfProgram_);
    switch (mode_) {
        case HybridMode::Stencil:
            // Thesis 5.2: the corner triangles with Slug mark the stencil; the SDF quads skip those pixels.
            glEnable(GL_STENCIL_TEST);
            glStencilMask(0xFF);
            glStencilFunc(GL_ALWAYS, 1, 0xFF);
            glStencilOp(GL_KEEP, GL_REPLACE, GL_REPLACE);
            useProgram(slugProg, p, true);
            slugBatch_.draw();
            glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
            useProgram(sdfProg, p, false);
            sdfBatch_.draw();
            glDisable(GL_STENCIL_TEST);
            break;
        case HybridMode::Tiles:
            useProgram(slugProg, p, true);
            slugBatch_.draw();
            useProgram(sdfProg, p, false);
            sdfBatch_.draw();
            break;
        case HybridMode::Combined:
        case HybridMode::Error:
            useProgram(slugProg, p, true);
            if (sdfBatch_.vertexCount() > 0 &&
                !tilesDrawTheQuadsPixels(p, tileMarginPx(static_cast<double>(sizePx_) / settings_.hybrid.sdfRes))) {
                quadBatch_.draw();
                break;
            }
            slugBatch_.draw();
            if (sdfBatch_.vertexCount() > 0) {
                useProgram(sdfProg, p, false);
                sdfBatch_.draw();
            }
            break;
    }
    if (debug) glDisable(GL_DEPTH_TEST);
}

}  // namespace gs
