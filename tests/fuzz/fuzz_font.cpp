// libFuzzer target (issue 8): bytes → Font::load (FreeType) → a window of glyphs decomposed and
// validated → one glyph through the generators at small resolutions: SDF, MSDF (+ MTSDF),
// Slug curve/band data, corners, stencil/tile regions, the selector and the hybrids' field and
// error mask, and the exact reference. Inputs that start with "GSOL" are raw outlines instead
// (int16 points, see rawOutline), which reach degenerate geometry faster than mutated fonts do.
// It checks invariants (sizes, ranges, finiteness) and aborts on a violation; it times nothing.
//
// Build: cmake -DCMAKE_CXX_COMPILER=clang++ -DGLYPHSCOPE_FUZZ=ON; run: see README "Fuzzing".
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "corner_detection.h"
#include "font_loader.h"
#include "hybrid_regions.h"
#include "hybrid_regions_error.h"
#include "hybrid_regions_field.h"
#include "msdf_generator.h"
#include "reference_rasterizer.h"
#include "sdf_generator.h"
#include "slug_bands.h"
#include "text_layout.h"

namespace {

using namespace gs;

// Speed limits of the fuzzer, not of the tool: generators cost texels × curves, so glyphs
// past these run through loading and validation only (README "Limits" gives the tool's).
constexpr std::size_t kMaxCurves = 300;
constexpr double kMaxExtentEm = 4.0;
constexpr int kGlyphWindow = 128;  // glyphs loaded per input, from an offset the input's hash picks

[[noreturn]] void violated(const char* what) {
    std::fprintf(stderr, "fuzz_font: invariant violated: %s\n", what);
    std::abort();
}
#define CHECK(cond)                    \
    do {                               \
        if (!(cond)) violated(#cond);  \
    } while (0)

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void checkField(const DistanceField& f, int channels) {
    CHECK(f.grid.width > 0 && f.grid.height > 0);
    CHECK(f.grid.channels == channels);
    CHECK(f.texels.size() == static_cast<std::size_t>(f.grid.width) * f.grid.height * channels);
    CHECK(!f.is16Bit() || f.texels16.size() == f.texels.size());
}

void runGenerators(const Outline& outline, uint32_t id, uint8_t knob) {
    // SDF and MSDF at 8–16 texels per em (the knob varies resolution and options).
    SdfSettings sdf;
    sdf.res = 8 + (knob & 7);
    sdf.spreadTexels = 1 + (knob >> 6);
    sdf.bits = (knob & 2) ? 16 : 8;
    checkField(generateSdf(outline, sdf), 1);
    MsdfSettings msdf;
    msdf.res = 8 + (knob & 7);
    msdf.correction = (knob & 8) != 0;
    msdf.mtsdf = (knob & 16) != 0;
    msdf.angleDeg = (knob & 32) ? 171.9 : 90.0;
    msdf.bits = (knob & 2) ? 16 : 8;  // the 16-bit refinement's steps and clamps
    DistanceField m = generateMsdf(outline, msdf);
    checkField(m, msdf.mtsdf ? 4 : 3);
    for (int v = 0; v < m.grid.height; v += 3)
        for (int u = 0; u < m.grid.width; u += 3) {
            double d = reconstructTexels(m, m.grid.texelCenterEm(u, v));
            CHECK(std::isfinite(d));
        }

    // Slug: either precision, fixed and automatic band counts.
    for (int precision : {(knob & 4) ? 32 : 16}) {
        SlugSettings o;
        o.precision = precision;
        o.hbands = (knob & 1) ? 0 : 1 + (knob % 32);
        o.vbands = (knob & 2) ? 0 : 1 + ((knob >> 3) % 32);
        auto data = buildSlugData({&outline}, {id}, o, "fuzz");
        if (!data.ok()) continue;  // a glyph past the 16-bit band offsets is a reported error
        CHECK(data.value().glyphs.size() == 1);
        const SlugGlyphInfo& g = data.value().glyphs[0];
        CHECK(g.empty || (g.hbands >= 1 && g.hbands <= kSlugMaxBands && g.vbands >= 1 && g.vbands <= kSlugMaxBands));
        const auto& band = data.value().bandTexels;
        CHECK(band.size() == static_cast<std::size_t>(kSlugTextureWidth) * data.value().bandRows * 2);
        if (!g.empty) CHECK(static_cast<std::size_t>(g.bandStart) + g.hbands + g.vbands <= band.size() / 2);
        std::size_t curveTexels = static_cast<std::size_t>(kSlugTextureWidth) * data.value().curveRows;
        CHECK((precision == 16 ? data.value().curveHalf.size() : data.value().curveFloat.size()) == curveTexels * 4);
        if (!g.empty)
            for (int b = 0; b < g.hbands + g.vbands; ++b) {
                std::size_t h = g.bandStart + b;
                uint32_t count = band[2 * h], offset = band[2 * h + 1];
                CHECK(g.bandStart + offset + count <= band.size() / 2);
                for (uint32_t k = 0; k < count; ++k) {
                    std::size_t e = g.bandStart + offset + k;
                    std::size_t texel = band[2 * e] + static_cast<std::size_t>(band[2 * e + 1]) * kSlugTextureWidth;
                    CHECK(band[2 * e] + 1 < kSlugTextureWidth && texel + 1 < curveTexels);
                }
            }
    }

    // Corners and the hybrids' regions.
    HybridSettings hs;
    hs.sdfRes = 8 + (knob & 7);
    // 180 included: near-flat corners must still give bounded triangles (BadInputHybrid tests).
    hs.thetaMaxDeg = (knob & 64) ? 170.0 : (knob & 128) ? 180.0 : 178.0;
    std::vector<Corner> corners = detectCorners(outline, hs.thetaMaxDeg);
    for (const Corner& c : corners) {
        CHECK(finite(c.position) && finite(c.intoFromPrev) && finite(c.intoFromNext));
        CHECK(c.angleDeg >= 0.0 && c.angleDeg <= 180.0);
    }
    StencilRegions st = buildStencilRegions(corners, hs, 0.5);
    for (const auto& t : st.triangles)
        for (const Vec2& p : t) CHECK(finite(p) && std::abs(p.x) < 1e4 && std::abs(p.y) < 1e4);
    Box b = outline.bounds();
    TileRegions tiles = buildTileRegions(b.lo, b.hi, corners, hs, 12.0);
    CHECK(tiles.slugCell.size() == static_cast<std::size_t>(tiles.cols) * tiles.rows);
    for (const auto* list : {&tiles.slugTiles, &tiles.sdfTiles})
        for (const TileRect& t : *list)
            CHECK(t.col >= 0 && t.row >= 0 && t.cols > 0 && t.rows > 0 && t.col + t.cols <= tiles.cols &&
                  t.row + t.rows <= tiles.rows);
    HybridField field = generateHybridSdf(outline, hs.sdfRes, 4.0);
    CHECK(field.texels.size() == static_cast<std::size_t>(field.grid.width) * field.grid.height);
    std::vector<uint8_t> selector = cornerSelector(field.grid, corners, 2.0);
    CHECK(selector.size() == static_cast<std::size_t>(field.grid.width) * field.grid.height);
    ErrorMaskOptions eo;
    eo.scales = {1.0};
    ErrorMask mask = measureSdfError(outline, field, eo);
    CHECK(mask.marked.size() == static_cast<std::size_t>(field.grid.width) * field.grid.height);
    std::vector<uint8_t> errSel = errorSelector(mask);
    appendSelectors(field, {selector, errSel});
    CHECK(field.grid.channels == 3);
    SlugModel model(outline);
    double cov = model.coverage(0.5 * (b.lo + b.hi), 12.0, SlugAa::Wa);
    CHECK(cov >= 0.0 && cov <= 1.0);

    // The exact reference at 12 px: coverage within [0, 1] up to rounding.
    double size = 12.0;
    int w = static_cast<int>(std::ceil(b.size().x * size)) + 4, h = static_cast<int>(std::ceil(b.size().y * size)) + 4;
    CoverageImage img(w, h);
    rasterizeReference(outline, placeGlyph(Vec2(2 - b.lo.x * size, 2 + b.hi.y * size), size), size, img);
    for (double c : img.coverage) CHECK(std::isfinite(c) && c >= -1e-6 && c <= 1.0 + 1e-6);
}

bool cheapEnough(const Outline& o) {
    if (o.empty() || o.curveCount() > kMaxCurves) return false;
    Box b = o.bounds();
    return !b.empty() && b.size().x <= kMaxExtentEm && b.size().y <= kMaxExtentEm && std::abs(b.lo.x) < 8 &&
           std::abs(b.lo.y) < 8;
}

// "GSOL", one knob byte, then contours: a count byte n (1–16 curves), then n curves of two
// int16 points (control, end) in 1/1024 em; each contour is closed back to its first point.
void rawOutline(const uint8_t* d, std::size_t n) {
    if (n < 5) return;
    uint8_t knob = d[4];
    std::size_t i = 5;
    auto i16 = [&](std::size_t at) { return static_cast<int16_t>(d[at] | (d[at + 1] << 8)) / 1024.0; };
    Outline o;
    while (i < n && o.contours.size() < 8) {
        int count = 1 + d[i++] % 16;
        Contour c;
        Vec2 start, pen;
        for (int k = 0; k < count && i + 8 <= n; ++k, i += 8) {
            Vec2 ctrl(i16(i), i16(i + 2)), end(i16(i + 4), i16(i + 6));
            if (k == 0) start = pen = ctrl;  // the first point pair: start point, then the first curve
            c.curves.push_back({pen, k == 0 ? 0.5 * (pen + end) : ctrl, end});
            pen = end;
        }
        if (c.curves.empty()) break;
        c.curves.push_back({pen, 0.5 * (pen + start), start});
        o.contours.push_back(std::move(c));
    }
    if (!o.validate("raw outline").ok()) return;
    if (o.signedArea() < 0) o.reverse();
    if (cheapEnough(o)) runGenerators(o, 1, knob);
}

std::string tempFontPath() {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/gs-fuzz-font-" + std::to_string(getpid()) + ".bin";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size >= 4 && std::memcmp(data, "GSOL", 4) == 0) {
        rawOutline(data, size);
        return 0;
    }
    static const std::string path = tempFontPath();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    auto loaded = Font::load(path, 0, 0.001);
    if (!loaded.ok()) {
        CHECK(!loaded.error().empty());
        return 0;
    }
    const Font& font = *loaded.value();
    CHECK(std::isfinite(font.ascenderEm()) && std::isfinite(font.descenderEm()) && std::isfinite(font.lineHeightEm()));
    // A window of glyphs through FreeType, the decomposer and Outline::validate: where it
    // starts depends on every byte, so a mutation anywhere moves it.
    uint32_t hash = 2166136261u;
    for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 16777619u;
    int count = std::min(font.glyphCount(), kGlyphWindow);
    int first = font.glyphCount() > kGlyphWindow ? static_cast<int>(hash % (font.glyphCount() - kGlyphWindow + 1)) : 0;
    std::vector<uint32_t> candidates;
    for (int g = first; g < first + count; ++g) {
        auto glyph = font.glyph(static_cast<uint32_t>(g));
        if (!glyph.ok()) {
            CHECK(!glyph.error().empty());
            continue;
        }
        const Outline& o = glyph.value()->outline;
        CHECK(o.validate("loaded").ok());
        CHECK(std::isfinite(glyph.value()->advanceEm));
        if (cheapEnough(o)) candidates.push_back(static_cast<uint32_t>(g));
    }
    // The generators on one glyph of the window, picked by the hash.
    if (!candidates.empty()) {
        uint32_t g = candidates[(hash >> 8) % candidates.size()];
        runGenerators(font.glyph(g).value()->outline, g, static_cast<uint8_t>(hash >> 24));
    }
    // Text layout over the mapped ASCII.
    std::u32string text;
    for (char32_t c = 32; c < 127; ++c) text += c;
    auto layout = layoutText(font, text, 12.0, Vec2(8, 20), 200);
    if (layout.ok())
        for (const auto& pg : layout.value().glyphs) CHECK(finite(pg.penPx));
    return 0;
}
