// The SDF/Slug hybrids on the GPU (Mesa llvmpipe through EGL): each against the exact reference
// with RMSE bounds, the region view's Slug fraction (zero for a glyph without corners, above
// zero with them), the stencil pass covering the corner triangles' area, and the tiles covering
// each glyph's quad exactly once.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gpu_test_env.h"
#include "hybrid_regions.h"
#include "hybrid_renderer.h"
#include "offscreen_render.h"
#include "quality_runner.h"
#include "render_test_helpers.h"
#include "test_helpers.h"

using namespace gs;

namespace {

class HybridGpu : public test::GpuTest {};

const char* kHybrids[] = {"hybrid-stencil", "hybrid-tiles", "hybrid-combined", "hybrid-error"};

// One glyph at `sizePx`, pen at an integer position, rendered in the region view.
RegionCounts regionsOf(MethodRenderer& r, const std::shared_ptr<const Font>& font, char32_t cp, double sizePx,
                       Vec2 pen = {8, 8}) {
    int w = static_cast<int>(1.5 * sizePx) + 16, h = static_cast<int>(1.5 * sizePx) + 16;
    Scene scene{font, {{font->glyphIndex(cp), pen + Vec2(0, sizePx)}}, sizePx};
    auto ok = r.setScene(scene);
    EXPECT_TRUE(ok.ok()) << (ok.ok() ? "" : ok.error());
    std::vector<uint8_t> rgba = test::drawRgba(r, w, h, imageTransform(w, h), DebugView::Regions);
    return rgba.empty() ? RegionCounts{} : countHybridRegions(rgba, w, h);
}

}  // namespace

// Mean RMSE (grey levels) on a corner-rich subset of Open Sans. Measured on llvmpipe: the hybrids
// at 48 px 1.64–1.96 and at 192 px 0.95–1.09, where the 8-bit SDF alone is at 4.04; the bounds
// (2.5 and 1.35) leave ~25% for driver differences, and at 192 px each must beat that SDF by 2.5×.
TEST_F(HybridGpu, EachHybridMatchesTheReference) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    GlyphSet set = protocolGlyphs(*font, "AHOgkw3");
    ASSERT_EQ(set.glyphs.size(), 7u);
    ReferenceCache refs;
    OffscreenTarget target;
    auto sdf = test::makeRenderer("sdf");
    ASSERT_TRUE(sdf);
    auto sdf192 = runQuality(*sdf, font, set, 192, refs, target);
    ASSERT_TRUE(sdf192.ok()) << sdf192.error();
    for (const char* id : kHybrids) {
        auto r = test::makeRenderer(id);
        ASSERT_TRUE(r);
        for (double size : {48.0, 192.0}) {
            auto run = runQuality(*r, font, set, size, refs, target);
            ASSERT_TRUE(run.ok()) << id << ": " << run.error();
            double bound = size == 48 ? 2.5 : 1.35;
            EXPECT_LT(run.value().rmse.mean, bound) << id << " at " << size << " px";
            EXPECT_LT(run.value().rmse.max, 2 * bound) << id << " at " << size << " px";
            std::printf("%s %.0f px: mean %.3f max %.3f (sdf at 192 px: %.3f)\n", id, size, run.value().rmse.mean,
                        run.value().rmse.max, sdf192.value().rmse.mean);
            if (size == 192) {
                EXPECT_LT(2.5 * run.value().rmse.mean, sdf192.value().rmse.mean) << id;
            }
        }
        // Last drawn at 192 px: hybrid-error's selector tiles (3 px a texel) make it two too.
        const std::string m = id;
        EXPECT_EQ(r->stats().drawCalls, m == "hybrid-stencil" || m == "hybrid-tiles" || m == "hybrid-error" ? 2 : 1) << m;
    }
}

// 'O' has no joint sharper than 170° in Open Sans (tests/test_corner_detection.cpp); 'H' has 12.
TEST_F(HybridGpu, SlugRegionOnlyWhereTheRuleAsksForIt) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    for (const char* id : kHybrids) {
        auto r = test::makeRenderer(id);
        ASSERT_TRUE(r);
        ASSERT_TRUE(r->supports(DebugView::Regions));
        RegionCounts o = regionsOf(*r, font, U'O', 96), h = regionsOf(*r, font, U'H', 96);
        std::printf("%s: Slug fraction 'O' %.4f, 'H' %.4f\n", id, o.slugFraction(), h.slugFraction());
        EXPECT_GT(o.sdfPixels, 1000) << id;
        EXPECT_GT(h.slugFraction(), 0.0) << id;
        EXPECT_GT(h.slugInk, 0) << id;
        EXPECT_LT(h.slugFraction(), 0.25) << id << ": the Slug region should be a small part of 'H'";
        if (std::string(id) != "hybrid-error") {
            EXPECT_EQ(o.slugPixels, 0) << id << ": 'O' has no corners";
        } else {
            // The error rule may send curve pixels to Slug, but not many on a smooth, thick letter.
            EXPECT_LT(o.slugFraction(), 0.05) << id;
        }
    }
}

// Thesis 5.2: the Slug pass marks exactly the pixels whose centres lie in the corner triangles.
TEST_F(HybridGpu, StencilSlugPixelsMatchTheTriangleArea) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    auto r = test::makeRenderer("hybrid-stencil");
    ASSERT_TRUE(r);
    const double size = 192;
    RegionCounts c = regionsOf(*r, font, U'H', size);
    auto glyph = font->glyph(font->glyphIndex(U'H'));
    ASSERT_TRUE(glyph.ok());
    HybridSettings hs;
    StencilRegions regions = buildStencilRegions(detectCorners(glyph.value()->outline, hs.thetaMaxDeg), hs,
                                                 kStencilMarginTexels);
    double areaPx = 0;
    for (const auto& t : regions.triangles) areaPx += polygonArea(Polygon(t.begin(), t.end())) * size * size;
    ASSERT_GT(areaPx, 100);
    EXPECT_NEAR(static_cast<double>(c.slugPixels), areaPx, 0.15 * areaPx);
}

// Thesis 5.3: the SDF and Slug tiles together cover the glyph's field quad once: as many pixels
// as have their centres in it (the pen is off the half-pixel lattice, so no centre is on an edge).
TEST_F(HybridGpu, TilesCoverTheQuadExactlyOnce) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    auto tiles = test::makeRenderer("hybrid-tiles");
    ASSERT_TRUE(tiles);
    auto* hybrid = static_cast<HybridRenderer*>(tiles.get());
    const Vec2 pen(8.3, 8.3);
    for (double size : {24.0, 100.0}) {
        RegionCounts t = regionsOf(*tiles, font, U'k', size, pen);
        const HybridRenderer::GlyphData* d = hybrid->glyph(font->glyphIndex(U'k'));
        ASSERT_TRUE(d);
        const FieldGrid& g = d->field.grid;
        // Layout px of the quad (y down) and the pixel centres inside it.
        double x0 = pen.x + g.originEm.x * size, x1 = x0 + g.width / g.res * size;
        double yBase = pen.y + size;
        double y1 = yBase - g.originEm.y * size, y0 = y1 - g.height / g.res * size;
        auto centres = [](double a, double b) { return static_cast<long>(std::ceil(b - 0.5) - std::ceil(a - 0.5)); };
        EXPECT_EQ(t.slugPixels + t.sdfPixels, centres(x0, x1) * centres(y0, y1)) << size << " px";
        EXPECT_GT(t.slugPixels, 0);
    }
}

// The corner-only rule against the error-driven one on a glyph with many corners: the error rule
// draws fewer Slug pixels on Open Sans 'k' at 96 px and is at least as accurate (issue 5).
TEST_F(HybridGpu, ErrorRuleDrawsLessSlugThanCornerRule) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    auto combined = test::makeRenderer("hybrid-combined"), error = test::makeRenderer("hybrid-error");
    ASSERT_TRUE(combined && error);
    RegionCounts c = regionsOf(*combined, font, U'k', 96), e = regionsOf(*error, font, U'k', 96);
    EXPECT_LT(e.slugPixels, c.slugPixels);
    GlyphSet set = protocolGlyphs(*font, "k");
    ReferenceCache refs;
    OffscreenTarget target;
    auto rc = runQuality(*combined, font, set, 96, refs, target), re = runQuality(*error, font, set, 96, refs, target);
    ASSERT_TRUE(rc.ok() && re.ok());
    EXPECT_LE(re.value().rmse.mean, rc.value().rmse.mean * 1.05);
}

// hybrid.slug_aa=exact: the Slug region draws the pixel's area, and hybrid-error measures its mask
// against that Slug (core/hybrid_regions_error's model). Each hybrid is at least as close to the
// reference as with WA, at a size where the Slug region is large and one where it is small.
TEST_F(HybridGpu, ExactSlugRegionIsNoWorseThanWa) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    GlyphSet set = protocolGlyphs(*font, "AHOgkw3");
    ReferenceCache refs;
    OffscreenTarget target;
    for (const char* id : {"hybrid-stencil", "hybrid-error"}) {
        Settings wa, exact;
        exact.hybrid.slugAa = SlugAa::Exact;
        auto rw = test::makeRenderer(id, wa), re = test::makeRenderer(id, exact);
        ASSERT_TRUE(rw && re);
        for (double size : {24.0, 96.0}) {
            auto a = runQuality(*rw, font, set, size, refs, target), b = runQuality(*re, font, set, size, refs, target);
            ASSERT_TRUE(a.ok() && b.ok());
            std::printf("%s %.0f px: wa %.3f, exact %.3f\n", id, size, a.value().rmse.mean, b.value().rmse.mean);
            EXPECT_LE(b.value().rmse.mean, a.value().rmse.mean + 1e-3) << id << " at " << size << " px";
        }
    }
}

TEST_F(HybridGpu, OverlappingContoursDrawAsTheirUnion) {
    // Issue 16: two overlapping squares at 50 px. A distance field that measured to every curve
    // took the edges buried in the other square's ink for outline, and hybrid-error drew a streak
    // about 11% too light along them (its error mask missed it at that phase). Each contour pair
    // must draw as the single contour of their union does (the nonzero rule), within a few
    // grey levels, for every method with a field.
    auto square = [](double x0, double y0, double side) { return test::square(x0, y0, side).contours[0]; };
    Outline crossing, nested, unionShape;
    // Edges 0.1 px off pixel centres at 50 px, so no method's trouble with edges on sample rows
    // hides the streak.
    crossing.contours = {square(0.062, 0.062, 0.5), square(0.262, 0.262, 0.5)};
    nested.contours = {square(0.062, 0.062, 0.7), square(0.212, 0.212, 0.4)};  // the inner one filled twice
    unionShape.contours.push_back(test::polygon({{0.062, 0.062}, {0.562, 0.062}, {0.562, 0.262}, {0.762, 0.262},
                                                 {0.762, 0.762}, {0.262, 0.762}, {0.262, 0.562}, {0.062, 0.562}}));
    Outline big = test::square(0.062, 0.062, 0.7);
    auto font = Font::synthetic("overlaps.ttf",
                                {{0, "crossing", crossing, 0.8}, {0, "nested", nested, 0.8},
                                 {0, "union", unionShape, 0.8}, {0, "big", big, 0.8}},
                                {'a', 'b', 'c', 'd'});
    GlyphSet set = protocolGlyphs(*font, "abcd");
    ASSERT_EQ(set.glyphs.size(), 4u);
    ReferenceCache refs;
    OffscreenTarget target;
    for (const char* id : {"sdf", "msdf", "hybrid-stencil", "hybrid-tiles", "hybrid-combined", "hybrid-error"}) {
        auto r = test::makeRenderer(id);
        ASSERT_TRUE(r);
        auto run = runQuality(*r, font, set, 50, refs, target);
        ASSERT_TRUE(run.ok()) << run.error();
        const auto& g = run.value().glyphs;
        std::printf("%-16s max |error| crossing %.1f, nested %.1f, union %.1f, square %.1f grey\n", id, g[0].error.maxAbs,
                    g[1].error.maxAbs, g[2].error.maxAbs, g[3].error.maxAbs);
        EXPECT_LT(g[0].error.maxAbs, g[2].error.maxAbs + 6) << id << ": crossing squares vs their union";
        EXPECT_LT(g[1].error.maxAbs, g[3].error.maxAbs + 6) << id << ": nested squares vs the outer one";
        EXPECT_LT(g[0].error.rmse, g[2].error.rmse + 0.5) << id;
        EXPECT_LT(g[1].error.rmse, g[3].error.rmse + 0.5) << id;
    }
}
