// Slug's exact-area anti-aliasing (slug.aa=exact) on the GPU (Mesa llvmpipe through EGL): against
// the exact reference pixel by pixel on the fonts, under rotation and shear (where it is exact),
// at sizes where a pixel spans many bands, on the torture outlines (overlaps stated), in
// perspective (the affine footprint's error stated), and its cell shortcut and debug views.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "gpu_test_env.h"
#include "quality_runner.h"
#include "reference_rasterizer.h"
#include "scene_reference.h"
#include "slug_gpu_helpers.h"

using namespace gs;
using namespace gs::test::slug;

namespace {

class SlugExactGpu : public test::GpuTest {};

struct Diff {
    double rmse = 0, worst = 0;
    int worstX = -1, worstY = -1;
};

Diff diff(const GreyImage& img, const CoverageImage& ref) {
    Diff d;
    double sum2 = 0;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            double e = std::abs(img.at(x, y) - 255.0 * (1.0 - ref.at(x, y)));
            sum2 += e * e;
            if (e > d.worst) d.worst = e, d.worstX = x, d.worstY = y;
        }
    d.rmse = std::sqrt(sum2 / (static_cast<double>(ref.width) * ref.height));
    return d;
}

// A short run of glyphs at `size` with a fractional pen, and its size in pixels.
Scene textScene(const std::shared_ptr<Font>& font, const std::u32string& text, double size, int& w, int& h) {
    Scene scene{font, {}, size};
    double x = 3.3;
    for (char32_t ch : text) {
        scene.glyphs.push_back({font->glyphIndex(ch), Vec2(x, 1.1 * size + 2.6)});
        x += 1.05 * size;
    }
    w = static_cast<int>(x) + 6;
    h = static_cast<int>(1.5 * size) + 8;
    return scene;
}

std::vector<PlacedOutline> placed(const Scene& s) {
    std::vector<PlacedOutline> out;
    for (const auto& g : s.glyphs) out.push_back({g.glyph, g.penPx});
    return out;
}

}  // namespace

// [SECTION] quality

TEST_F(SlugExactGpu, QualityMatchesTheReferencePixelByPixel) {
    // The protocol's canvases at the protocol's sizes. With 32-bit curves the only errors left are
    // fp32 round-off and the 8-bit output (±½ grey a pixel): every pixel within one grey level
    // and the mean RMSE at most 0.3. A wrong area integral (a sign, a missed piece, a band seam)
    // shows as pixels off by many levels. 16-bit curves move points by up to 2^-12 em: stated.
    // (The CFF font is left out: its reference will rasterize the true cubics, which the curves
    // only approximate; the CLI's `quality` measures it.)
    const double sizes[5] = {12, 24, 48, 96, 192};
    struct Case {
        const char* font;
        const char* glyphs;
        double bound16[5];  // mean RMSE with 16-bit curves (12, 48, 192 px): measured on llvmpipe plus ~20%
    } cases[] = {
        {"OpenSans-Regular.ttf", "aBgkmQRS&@", {0.2, 0, 0.2, 0, 0.3}},
        {"Blankenburg_UNZ1A.ttf", "aBgkmQRS&@", {0.2, 0, 0.25, 0, 0.5}},
        {"EBGaramond-Initials.ttf", "ADGQ", {0.35, 0, 0.75, 0, 1.6}},
    };
    for (const auto& c : cases) {
        auto font = test::loadFont(c.font);
        ASSERT_TRUE(font) << c.font;
        GlyphSet set = protocolGlyphs(*font, c.glyphs);
        ASSERT_GE(set.glyphs.size(), 4u);
        ReferenceCache refs;
        OffscreenTarget target;
        double mean[2][5], worst[2][5];
        for (int p = 0; p < 2; ++p) {
            auto r = makeSlug(SlugAa::Exact, p == 0 ? 32 : 16);
            ASSERT_TRUE(r);
            for (int s = 0; s < 5; ++s) {
                mean[p][s] = worst[p][s] = NAN;
                if (p == 1 && (s == 1 || s == 3)) continue;  // 16-bit: stated at 12, 48, 192 px
                auto run = runQuality(*r, font, set, sizes[s], refs, target);
                ASSERT_TRUE(run.ok()) << run.error();
                mean[p][s] = run.value().rmse.mean;
                worst[p][s] = 0;
                for (const auto& g : run.value().glyphs) worst[p][s] = std::max(worst[p][s], g.error.maxAbs);
                if (p == 0) {
                    EXPECT_LE(mean[p][s], 0.3) << c.font << " " << sizes[s] << " px";
                    EXPECT_LE(worst[p][s], 1.0) << c.font << " " << sizes[s] << " px";
                } else {
                    EXPECT_LE(mean[p][s], c.bound16[s]) << c.font << " " << sizes[s] << " px, 16-bit";
                }
            }
        }
        std::printf("%-24s exact: RMSE (worst pixel)   12 / 24 / 48 / 96 / 192 px\n", c.font);
        for (int p = 0; p < 2; ++p) {
            std::printf("  %d-bit ", p == 0 ? 32 : 16);
            for (int s = 0; s < 5; ++s)
                if (std::isnan(mean[p][s])) std::printf("  —");
                else std::printf(" %.3f (%.0f)", mean[p][s], worst[p][s]);
            std::printf("\n");
        }
    }
}

TEST_F(SlugExactGpu, ExactUnderRotationAndShear) {
    // An affine view keeps the footprint a parallelogram, so the coverage stays exact: rotated
    // (three slabs a pixel) and at the right angles (one).
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    auto r = makeSlug(SlugAa::Exact, 32);
    ASSERT_TRUE(r);
    for (double size : {11.0, 37.0}) {
        int w, h;
        Scene scene = textScene(font, U"aQ@g", size, w, h);
        w = h = std::max(w, h);
        ASSERT_TRUE(r->setScene(scene).ok());
        for (double deg : {7.5, 30.0, 45.0, 90.0, 123.0}) {
            glm::mat4 m = imageTransform(w, h, deg);
            CoverageImage ref(w, h);
            rasterizeScene(*font, placed(scene), size, layoutToImage(m, w, h), 1.0, ref);
            Diff d = diff(test::drawGrey(*r, w, h, m), ref);
            EXPECT_LE(d.rmse, 0.3) << size << " px " << deg << "°";
            EXPECT_LE(d.worst, 1.5) << size << " px " << deg << "° at (" << d.worstX << ", " << d.worstY << ")";
        }
    }
}

TEST_F(SlugExactGpu, PixelsSpanningManyBandsAddUpOnce) {
    // 32 bands a glyph at 3–7 px per em (below slug.ss_min_px, so past the lists' growth): a pixel
    // spans up to ten bands, each integrating its own heights. At 37 px a pixel straddling a
    // boundary reads its centre band's grown list alone.
    auto font = test::loadFont("Blankenburg_UNZ1A.ttf");
    ASSERT_TRUE(font);
    auto r = makeSlug(SlugAa::Exact, 32, false, false, 32);
    ASSERT_TRUE(r);
    for (double size : {3.0, 4.5, 7.0, 37.0}) {
        int w, h;
        Scene scene = textScene(font, U"gBm", size, w, h);
        ASSERT_TRUE(r->setScene(scene).ok());
        glm::mat4 m = imageTransform(w, h);
        CoverageImage ref(w, h);
        rasterizeScene(*font, placed(scene), size, layoutToImage(m, w, h), 1.0, ref);
        Diff d = diff(test::drawGrey(*r, w, h, m), ref);
        EXPECT_LE(d.worst, 1.0) << size << " px at (" << d.worstX << ", " << d.worstY << ")";
    }
}

// [SECTION] torture outlines

TEST_F(SlugExactGpu, TortureOutlinesMatchTheReference) {
    // The torture shapes at three sizes and 4 × 4 quarter-pixel offsets: every pixel within 1.5
    // grey levels of the reference, NaN-free, and the ink within what the output's rounding
    // allows (½ grey a partly covered pixel). That includes the overlapping contours (a square
    // crossing another, one repeated exactly): exact draws their union's boundary
    // (core/overlap_removal.h), where summing the areas would count the doubled parts twice
    // (test OverlapRemoval.ExactAreaOfAnOverlappingGlyphMatchesTheReference).
    const double sizes[] = {17, 32, 61.5};
    auto r = makeSlug(SlugAa::Exact, 32);
    ASSERT_TRUE(r);
    for (const auto& shape : tortureShapes()) {
        auto font = shapeFont(shape.name, shape.outline);
        const Outline& outline = font->glyph(kShape).value()->outline;
        double worstShape = 0;
        for (double size : sizes) {
            int cell = 0;
            Scene scene = tortureGrid(font, size, cell);
            int w = 4 * cell, h = 4 * cell;
            CoverageImage ref(w, h);
            for (const CoverageImage& one : glyphReferences(outline, scene, w, h))
                for (std::size_t k = 0; k < one.coverage.size(); ++k) ref.coverage[k] += one.coverage[k];
            ASSERT_TRUE(r->setScene(scene).ok());
            GreyImage img = test::drawGrey(*r, w, h, imageTransform(w, h));
            Probe probe = renderProbe(*r, w, h, imageTransform(w, h));
            int bad = 0, partial = 0;
            double ink = 0, inkRef = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    double rv = 255.0 * (1.0 - ref.at(x, y));
                    double e = std::abs(img.at(x, y) - rv);
                    ink += 255 - img.at(x, y);
                    inkRef += 255 - rv;
                    partial += ref.at(x, y) > 1e-9 && ref.at(x, y) < 1 - 1e-9;
                    if (e > 1.5 && bad++ < 3)
                        ADD_FAILURE() << shape.name << " " << size << " px: pixel (" << x << ", " << y << ") off by " << e;
                    worstShape = std::max(worstShape, e);
                }
            EXPECT_EQ(probe.nans(), 0) << shape.name << " " << size << " px";
            EXPECT_GT(inkRef, 255.0 * 16 * 2) << shape.name;
            EXPECT_NEAR(ink, inkRef, 0.5 * partial + 1e-3 * inkRef) << shape.name << " " << size << " px";
        }
        std::printf("  %-18s worst pixel %.2f grey\n", shape.name, worstShape);
    }
}

// [SECTION] perspective

namespace {

// ρ = |∇q| / q at image point (x, y) (px⁻¹) for a view m of the layout plane, where the layout
// point under a screen point is N(s) / q(s) with N and q affine in s (the plane's homography
// inverted). Then, with d the offset from the pixel's centre c, the exact map's image of c + d
// seen through the tangent (affine) map lands at c + d / (1 + ∇q·d / q) (exact for a
// homography): the outline as the footprint sees it moves by |d|² ρ / (1 − |d| ρ) ≤ ½ρ / (1 − ρ)
// px within the pixel (|d| ≤ √½). A one-sided difference (dFdxFine across the 2 × 2 quad) takes
// the tangent map half a pixel off the centre, which about doubles that: ε ≤ ρ / (1 − ρ).
double rhoAt(const glm::mat4& m, int w, int h, double x, double y) {
    glm::dmat3 H(glm::dvec3(m[0].x, m[0].y, m[0].w), glm::dvec3(m[1].x, m[1].y, m[1].w),
                 glm::dvec3(m[3].x, m[3].y, m[3].w));
    glm::dmat3 R = glm::inverse(H);
    glm::dvec2 n(2.0 * x / w - 1.0, 1.0 - 2.0 * y / h);
    double q = R[0][2] * n.x + R[1][2] * n.y + R[2][2];
    glm::dvec2 grad(R[0][2] * 2.0 / w, -R[1][2] * 2.0 / h);
    return glm::length(grad) / std::abs(q);
}

}  // namespace

TEST_F(SlugExactGpu, PerspectiveErrorStaysWithinTheAffineBound) {
    // A tilted plane: each pixel's footprint is a quadrilateral; the shader integrates the
    // parallelogram of its derivatives (rhoAt derives the displacement ε). A pixel whose square
    // the outline crosses with length up to 2√2 (two edges) is then off by at most 2√2 ε of its
    // area: every pixel within 255 · 2√2 ε + 1.5 grey levels (output rounding and round-off).
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    auto exact = makeSlug(SlugAa::Exact, 32), wa = makeSlug(SlugAa::Wa, 32);
    ASSERT_TRUE(exact && wa);
    const int w = 160, h = 160;
    Scene scene{font, {}, 40};
    double x = 10;
    for (char32_t ch : std::u32string(U"Qag")) {
        scene.glyphs.push_back({font->glyphIndex(ch), Vec2(x, 60.0)});
        x += 42;
    }
    scene.glyphs.push_back({font->glyphIndex(U'@'), Vec2(50, 120.0)});
    ASSERT_TRUE(exact->setScene(scene).ok());
    ASSERT_TRUE(wa->setScene(scene).ok());
    struct View {
        double yaw, pitch, dist;
    } views[] = {{0, 45, 1.5}, {40, 35, 1.2}, {-20, 65, 1.0}, {0, 75, 1.0}};
    for (const auto& v : views) {
        glm::mat4 m = cameraTransform(w, h, v.yaw, v.pitch, v.dist);
        CoverageImage ref(w, h);
        rasterizeScene(*font, placed(scene), scene.sizePx, layoutToImage(m, w, h), 3.0, ref);
        GreyImage img = test::drawGrey(*exact, w, h, m);
        Diff de = diff(img, ref), dw = diff(test::drawGrey(*wa, w, h, m), ref);
        int over = 0;
        double rhoMax = 0, worstExcess = -1e9;
        for (int y = 0; y < h; ++y)
            for (int xx = 0; xx < w; ++xx) {
                double e = std::abs(img.at(xx, y) - 255.0 * (1.0 - ref.at(xx, y)));
                if (e == 0) continue;
                double rho = rhoAt(m, w, h, xx + 0.5, y + 0.5);
                rhoMax = std::max(rhoMax, rho);
                double bound = 255.0 * 2.0 * std::sqrt(2.0) * rho / (1.0 - rho) + 1.5;
                worstExcess = std::max(worstExcess, e - bound);
                over += e > bound;
            }
        std::printf("perspective yaw %.0f pitch %.0f: exact RMSE %.3f (worst %.1f), wa %.3f; ρ up to %.4f/px "
                    "(bound %.1f grey), worst error − bound %.1f\n",
                    v.yaw, v.pitch, de.rmse, de.worst, dw.rmse, rhoMax,
                    255.0 * 2.0 * std::sqrt(2.0) * rhoMax / (1.0 - rhoMax) + 1.5, worstExcess);
        EXPECT_EQ(over, 0) << v.yaw << " " << v.pitch;
        EXPECT_LT(de.rmse, dw.rmse) << v.yaw << " " << v.pitch;
    }
}

// [SECTION] shortcuts, fill rules, debug views

TEST_F(SlugExactGpu, CellShortcutAndDirectionChoiceChangeNoPixel) {
    // Against the plain walk (no cell shortcut, every list towards +x): within one grey level,
    // upright and rotated, 16 bands and auto; the shortcut fires (fewer curves walked).
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    for (int bands : {16, 0}) {
        auto fast = makeSlug(SlugAa::Exact, 16, false, false, bands), plain = makeSlug(SlugAa::Exact, 16, false, true, bands);
        ASSERT_TRUE(fast && plain);
        for (double size : {9.0, 33.0, 150.0}) {
            int w, h;
            Scene scene = textScene(font, U"a@Bg%", size, w, h);
            ASSERT_TRUE(fast->setScene(scene).ok());
            ASSERT_TRUE(plain->setScene(scene).ok());
            for (double deg : {0.0, 23.0})
                EXPECT_EQ(pixelsApart(*fast, *plain, w, h, imageTransform(w, h, deg)), 0)
                    << size << " px " << deg << "° bands " << bands;
            double cf = renderProbe(*fast, w, h, imageTransform(w, h)).totalCost();
            double cp = renderProbe(*plain, w, h, imageTransform(w, h)).totalCost();
            EXPECT_LT(cf, 0.9 * cp) << size << " px bands " << bands;
        }
    }
}

TEST_F(SlugExactGpu, EvenOddEmptiesDoublyWoundRegions) {
    const Vec2 pen(4.3, 44.6);
    for (bool evenOdd : {false, true}) {
        auto r = makeSlug(SlugAa::Exact, 32, evenOdd);
        ASSERT_TRUE(r);
        GreyImage img = drawNestedSquares(*r, pen);
        expectNestedSquaresFill(img, evenOdd);
        // Even-odd is exact here too: every pixel holds windings 0 and 1, or 1 and 2, only.
        CoverageImage outer(img.width, img.height), inner(img.width, img.height);
        rasterizeReference(outerSquare(), placeGlyph(pen, 40), 40, outer);
        rasterizeReference(innerSquare(), placeGlyph(pen, 40), 40, inner);
        CoverageImage expect(img.width, img.height);
        for (std::size_t k = 0; k < expect.coverage.size(); ++k)
            expect.coverage[k] = evenOdd ? outer.coverage[k] - inner.coverage[k] : outer.coverage[k];
        EXPECT_LE(diff(img, expect).worst, 1.0) << (evenOdd ? "evenodd" : "nonzero");
    }
}

TEST_F(SlugExactGpu, CostViewCountsTheCurvesWalked) {
    auto r = makeSlug(SlugAa::Exact);
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->supports(DebugView::Cost));
    Probe p = probeAtSign(*r);
    EXPECT_GE(p.maxCost(), 4.0f);
    // One direction only, at most two bands at this size.
    EXPECT_LE(p.maxCost(), static_cast<float>(2 * r->data().glyphs[0].hMaxCurves));
    EXPECT_EQ(p.nans(), 0);
}

TEST_F(SlugExactGpu, CurvesWalkedPerPixelBesideWa) {
    // What bounds exact's cost: the curves it walks (one list, towards the side the cell chose,
    // one per band the footprint meets) against WA's two rays (a list each way). Mean over the
    // pixels of the glyphs' quads that walked any curve, a line of Open Sans at the protocol's sizes.
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    auto exact = makeSlug(SlugAa::Exact), wa = makeSlug(SlugAa::Wa);
    ASSERT_TRUE(exact && wa);
    std::printf("curves walked per pixel that walks any (pixels walking), Open Sans 'Hamburgefonstiv':\n");
    for (double size : {12.0, 24.0, 48.0, 96.0, 192.0}) {
        int w, h;
        Scene scene = textScene(font, U"Hamburgefonstiv", size, w, h);
        double mean[2];
        long walking[2];
        for (int m = 0; m < 2; ++m) {
            SlugRenderer& r = m == 0 ? *exact : *wa;
            ASSERT_TRUE(r.setScene(scene).ok());
            Probe p = renderProbe(r, w, h, imageTransform(w, h));
            double sum = 0;
            walking[m] = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    if (p.cost(x, y) > 0) sum += p.cost(x, y), ++walking[m];
            mean[m] = sum / std::max(1L, walking[m]);
        }
        std::printf("  %5.0f px: exact %.2f (%ld), wa %.2f (%ld)\n", size, mean[0], walking[0], mean[1], walking[1]);
        EXPECT_GT(mean[0], 0.5);
        EXPECT_LT(mean[0], mean[1]) << size << " px";
    }
}
