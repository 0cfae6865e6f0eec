// Slug on the GPU (Mesa llvmpipe through EGL): quality against the exact reference on the three
// fonts, robustness on torture outlines where ray casting classically fails, 16- vs 32-bit
// curve textures at an em of 20,000 px, dilation under rotation and perspective, debug views.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "curve_math.h"
#include "gpu_test_env.h"
#include "offscreen_render.h"
#include "quality_runner.h"
#include "reference_rasterizer.h"
#include "scene_reference.h"
#include "slug_gpu_helpers.h"
#include "slug_renderer.h"
#include "test_helpers.h"

using namespace gs;
using namespace gs::test::slug;

namespace {

class SlugGpu : public test::GpuTest {};

}  // namespace

// [SECTION] quality on the fonts

namespace {

struct QualityCase {
    const char* font;
    const char* glyphs;
    double bound[3][5];  // [avg, ss, wa][12, 24, 48, 96, 192 px]: mean RMSE, grey levels
};

}  // namespace

TEST_F(SlugGpu, QualityOnThreeFontsAgainstTheReference) {
    const double sizes[5] = {12, 24, 48, 96, 192};
    // Bounds: our measurements on these subsets (curvy, harder than the full sets) plus 10%.
    // The full Open Sans set against the thesis's Table 7.4 is the CLI's `quality` run.
    const QualityCase cases[] = {
        {"OpenSans-Regular.ttf", "aBgkmQRS&@",
         {{12.5, 11.0, 8.4, 6.9, 4.8}, {5.8, 4.25, 3.5, 2.7, 2.15}, {7.0, 4.85, 3.65, 2.6, 1.95}}},
        {"Blankenburg_UNZ1A.ttf", "aBgkmQRS&@",
         {{15.5, 11.4, 8.7, 7.1, 4.75}, {5.8, 3.85, 3.7, 2.7, 2.3}, {7.85, 4.95, 3.65, 2.75, 2.0}}},
        {"EBGaramond-Initials.ttf", "ADGQ",
         {{27.5, 26.0, 19.9, 14.5, 10.5}, {9.25, 10.0, 8.0, 5.65, 4.3}, {21.0, 16.9, 12.0, 7.9, 5.5}}},
    };
    for (const auto& c : cases) {
        auto font = test::loadFont(c.font);
        ASSERT_TRUE(font) << c.font;
        GlyphSet set = protocolGlyphs(*font, c.glyphs);
        ASSERT_GE(set.glyphs.size(), 4u) << c.font;
        ReferenceCache refs;
        OffscreenTarget target;
        double mean[3][5];
        for (int m = 0; m < 3; ++m) {
            auto r = makeSlug(static_cast<SlugAa>(m));
            ASSERT_TRUE(r);
            for (int s = 0; s < 5; ++s) {
                auto run = runQuality(*r, font, set, sizes[s], refs, target);
                ASSERT_TRUE(run.ok()) << run.error();
                mean[m][s] = run.value().rmse.mean;
                EXPECT_LE(mean[m][s], c.bound[m][s]) << c.font << " " << aaName(static_cast<SlugAa>(m)) << " "
                                                     << sizes[s] << " px";
                int speckles = 0;
                for (const auto& g : run.value().glyphs) speckles += g.error.speckles;
                EXPECT_EQ(speckles, 0) << c.font << " " << sizes[s] << " px";
            }
        }
        std::printf("%-24s RMSE    12      24      48      96     192 px\n", c.font);
        for (int m = 0; m < 3; ++m)
            std::printf("  %-4s %8.2f%8.2f%8.2f%8.2f%8.2f\n", aaName(static_cast<SlugAa>(m)), mean[m][0], mean[m][1],
                        mean[m][2], mean[m][3], mean[m][4]);
        // Super-sampling and weighting beat the plain average where pixels are large (12–48 px).
        for (int s = 0; s < 3; ++s) {
            EXPECT_LT(mean[1][s], mean[0][s]) << c.font << " " << sizes[s] << " px";
            EXPECT_LT(mean[2][s], mean[0][s]) << c.font << " " << sizes[s] << " px";
        }
    }
}

// [SECTION] robustness

TEST_F(SlugGpu, TortureOutlinesHaveNoSpecklesStreaksOrNans) {
    // Each shape at three sizes, at 4 × 4 quarter-pixel pen offsets (one image per size), in
    // every AA mode. Pixels farther than one pixel from the outline must equal the exact
    // reference within one grey level; the worst error next to the outline is reported.
    const double sizes[] = {17, 32, 61.5};
    std::map<std::string, double> worstNear[3];
    std::unique_ptr<SlugRenderer> renderers[3] = {makeSlug(SlugAa::Avg), makeSlug(SlugAa::Ss), makeSlug(SlugAa::Wa)};
    for (const auto& r : renderers) ASSERT_TRUE(r);
    for (const auto& shape : tortureShapes()) {
        auto font = shapeFont(shape.name, shape.outline);
        const Outline& outline = font->glyph(kShape).value()->outline;
        for (double size : sizes) {
            int cell = 0;
            Scene scene = tortureGrid(font, size, cell);
            const std::size_t pens = scene.glyphs.size();
            int w = 4 * cell, h = 4 * cell;
            std::vector<CoverageImage> refs = glyphReferences(outline, scene, w, h);
            std::vector<double> dist(static_cast<std::size_t>(w) * h, INFINITY);  // px to the nearest copy
            for (std::size_t k = 0; k < pens; ++k) {
                auto curves = curvesPx(outline, scene.glyphs[k].penPx, size);
                int x0 = static_cast<int>(k % 4) * cell, y0 = static_cast<int>(k / 4) * cell;
                for (int y = y0; y < y0 + cell; ++y)
                    for (int x = x0; x < x0 + cell; ++x)
                        dist[static_cast<std::size_t>(y) * w + x] = distancePx(curves, {x + 0.5, y + 0.5});
            }
            for (int m = 0; m < 3; ++m) {
                auto& r = renderers[m];
                ASSERT_TRUE(r->setScene(scene).ok());
                GreyImage img = test::drawGrey(*r, w, h, imageTransform(w, h));
                Probe probe = renderProbe(*r, w, h, imageTransform(w, h));
                int far = 0;
                double nearMax = 0, ink = 0, inkRef = 0;
                for (std::size_t k = 0; k < pens; ++k) {
                    int x0 = static_cast<int>(k % 4) * cell, y0 = static_cast<int>(k / 4) * cell;
                    for (int y = y0; y < y0 + cell; ++y)
                        for (int x = x0; x < x0 + cell; ++x) {
                            double ref = 255.0 * (1.0 - refs[k].at(x, y));
                            double err = std::abs(img.at(x, y) - ref);
                            ink += 255 - img.at(x, y);
                            inkRef += 255 - ref;
                            if (dist[static_cast<std::size_t>(y) * w + x] > 1.0) {
                                if (err > 1.0) {
                                    if (far < 3)
                                        ADD_FAILURE() << shape.name << " " << size << " px " << aaName(SlugAa(m))
                                                      << ": pixel (" << x << ", " << y << ") off by " << err;
                                    ++far;
                                }
                            } else {
                                nearMax = std::max(nearMax, err);
                            }
                        }
                }
                // The shapes are drawn (the test would pass on nothing). Ink is only roughly right:
                // the two rays overestimate sub-pixel features and doubly wound edges.
                EXPECT_GT(inkRef, 255.0 * 16 * 2) << shape.name;
                EXPECT_GT(ink, 0.5 * inkRef) << shape.name << " " << size << " px " << aaName(SlugAa(m));
                EXPECT_LT(ink, 2.0 * inkRef) << shape.name << " " << size << " px " << aaName(SlugAa(m));
                EXPECT_EQ(far, 0) << shape.name << " " << size << " px " << aaName(SlugAa(m));
                EXPECT_EQ(probe.nans(), 0) << shape.name << " " << size << " px " << aaName(SlugAa(m));
                worstNear[m][shape.name] = std::max(worstNear[m][shape.name], nearMax);
            }
        }
    }
    std::printf("worst error within 1 px of the outline, grey levels (sizes 17, 32, 61.5 px):\n");
    std::printf("  %-18s %6s %6s %6s\n", "shape", "avg", "ss", "wa");
    for (const auto& [name, v] : worstNear[0])
        std::printf("  %-18s %6.0f %6.0f %6.0f\n", name.c_str(), v, worstNear[1][name], worstNear[2][name]);
    // Measured: avg up to 127 (a 1° spike: one ray runs along it), ss 62, wa 113 (hairlines);
    // a doubly wound edge (a contour repeated) counts its crossing twice: 191 / 116 / 191.
    const double bound[3] = {135, 70, 120}, boundDoubled[3] = {200, 125, 200};
    for (int m = 0; m < 3; ++m)
        for (const auto& [name, v] : worstNear[m])
            EXPECT_LE(v, name == "overlapping" ? boundDoubled[m] : bound[m]) << name << " " << aaName(SlugAa(m));
}

TEST_F(SlugGpu, SixteenBitCurvesFailAtAnEmOfTwentyThousandPixels) {
    // Coordinates that half floats cannot hold: stored relative to the box centre they lie
    // within 0.5 em of it, where the step is 2^-12 em, so a point moves by up to 2^-13 em =
    // 2.4 px at 20,000 px per em (0.5 px from 4,096 px per em on). float32 moves it by 2^-26 em.
    Outline o;
    o.contours.push_back(test::polygon({{0.1234567, 0.1357913}, {0.9876543, 0.2468024}, {0.5555555, 0.9753197}}));
    auto font = shapeFont("precision", o);
    const double size = 20000;
    const Vec2 focus(0.9876543, 0.2468024);  // a corner near 1 em: the largest half-float steps
    const int w = 96, h = 96;
    Vec2 pen(w / 2 - size * focus.x + 0.37, h / 2 + size * focus.y + 0.61);
    CoverageImage ref(w, h);
    rasterizeReference(o, placeGlyph(pen, size), size, ref);
    auto curves = curvesPx(o, pen, size);
    // Points are stored relative to the glyph's curve origin (its box centre on a 1/64 em grid).
    double moved16 = 0;
    const Vec2 origin = slugCurveOrigin(o);
    for (const auto& c : o.contours[0].curves)
        moved16 = std::max({moved16, std::abs(quantiseSlug(c.p0.x - origin.x, 16) - (c.p0.x - origin.x)) * size,
                            std::abs(quantiseSlug(c.p0.y - origin.y, 16) - (c.p0.y - origin.y)) * size});
    for (int precision : {16, 32}) {
        auto r = makeSlug(SlugAa::Wa, precision);
        ASSERT_TRUE(r);
        ASSERT_TRUE(r->setScene({font, {{kShape, pen}}, size}).ok());
        GreyImage img = test::drawGrey(*r, w, h, imageTransform(w, h));
        double worstDist = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double err = std::abs(img.at(x, y) - 255.0 * (1.0 - ref.at(x, y)));
                if (err > 127.5) worstDist = std::max(worstDist, distancePx(curves, {x + 0.5, y + 0.5}));
            }
        double rmse = compareToReference(img, 0, 0, ref).rmse;
        std::printf("precision %d at %.0f px/em: RMSE %.2f, wrong pixels up to %.2f px from the outline "
                    "(half-float step here moves points by up to %.2f px)\n",
                    precision, size, rmse, worstDist, moved16);
        if (precision == 32) {
            EXPECT_LE(worstDist, 1.0);
            EXPECT_LT(rmse, 3.0);
        } else {
            EXPECT_GT(worstDist, 1.0) << "16-bit should visibly fail here";
            EXPECT_LE(worstDist, moved16 + 1.0);
        }
    }
    EXPECT_GT(moved16, 1.0);
    EXPECT_LE(moved16, std::ldexp(1.0, -13) * size + 1e-9);
}

// [SECTION] dilation and world space

TEST_F(SlugGpu, DilationCoversEveryTouchedPixelUnderRotationAndPerspective) {
    // A square filling its own box, against the same square inside a bigger box (an extra
    // triangle off screen): with enough dilation both images are the same everywhere. 32-bit
    // curves: the two boxes have different centres, so 16-bit curves would round differently.
    Outline tight = test::square(0.2, 0.2, 0.6);
    Outline loose = tight;
    loose.contours.push_back(test::polygon({{-2.5, -2.5}, {-2.4, -2.5}, {-2.4, -2.4}}));
    auto fa = shapeFont("tight", tight), fb = shapeFont("loose", loose);
    const int w = 160, h = 160;
    const double size = 64;
    // No edge on a row or column of pixel centres (there the rays' answer turns on one rounding).
    Vec2 pen(48.2, 111.6);
    struct View {
        const char* name;
        glm::mat4 m;
    } views[] = {{"identity", imageTransform(w, h)},
                 {"rotated 30", imageTransform(w, h, 30)},
                 {"rotated 7", imageTransform(w, h, 7)},
                 {"perspective", cameraTransform(w, h, 40, 35, 1.2)},
                 {"perspective steep", cameraTransform(w, h, -20, 65, 1.0)}};
    for (SlugAa aa : {SlugAa::Avg, SlugAa::Wa}) {
        auto ra = makeSlug(aa, 32), rb = makeSlug(aa, 32);
        ASSERT_TRUE(ra && rb);
        ASSERT_TRUE(ra->setScene({fa, {{kShape, pen}}, size}).ok());
        ASSERT_TRUE(rb->setScene({fb, {{kShape, pen}}, size}).ok());
        for (const auto& v : views) {
            GreyImage a = test::drawGrey(*ra, w, h, v.m), b = test::drawGrey(*rb, w, h, v.m);
            // The extra triangle may show in steep views: skip pixels within 3 px of its ink.
            CoverageImage extra(w, h);
            rasterizeScene(*fb, {{kShape, pen}}, size, layoutToImage(v.m, w, h), 3.0, extra);
            CoverageImage square(w, h);
            rasterizeScene(*fa, {{kShape, pen}}, size, layoutToImage(v.m, w, h), 3.0, square);
            auto nearExtra = [&](int x, int y) {
                for (int j = std::max(0, y - 3); j <= std::min(h - 1, y + 3); ++j)
                    for (int i = std::max(0, x - 3); i <= std::min(w - 1, x + 3); ++i)
                        if (std::abs(extra.at(i, j) - square.at(i, j)) > 1e-9) return true;
                return false;
            };
            int differ = 0, ink = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    if (nearExtra(x, y)) continue;
                    differ += std::abs(int(a.at(x, y)) - int(b.at(x, y))) > 1;
                    ink += b.at(x, y) < 255;
                }
            EXPECT_EQ(differ, 0) << v.name << " " << aaName(aa);
            EXPECT_GT(ink, 400) << v.name;
            // And against the exact reference of the transformed scene.
            EXPECT_LT(compareToReference(a, 0, 0, square).rmse, 6.0) << v.name << " " << aaName(aa);
        }
    }
}

// [SECTION] shortcuts

TEST_F(SlugGpu, CellShortcutsAndTwoWayRaysChangeNoPixel) {
    // The cells' skip and the ray direction choice against the thesis's plain band walk, on
    // the fonts (several sizes, so cells are skipped at some and not others), rotated too, and
    // on the torture shapes: within one grey level everywhere.
    struct Case {
        std::shared_ptr<Font> font;
        std::u32string text;
    };
    std::vector<Case> cases = {{test::loadFont("OpenSans-Regular.ttf"), U"a@Bg%"},
                               {test::loadFont("EBGaramond-Initials.ttf"), U"AQ"}};
    for (const auto& t : tortureShapes()) cases.push_back({shapeFont(t.name, t.outline), U"A"});
    int compared = 0, skippedSome = 0;
    struct Mode {
        SlugAa aa;
        bool evenOdd;
        int bands;
        int precision;  // 32: the cells' inline texels at stride 2
    } modes[] = {{SlugAa::Avg, false, 16, 16}, {SlugAa::Avg, true, 0, 16}, {SlugAa::Ss, false, 16, 16},
                 {SlugAa::Wa, false, 0, 16},   {SlugAa::Avg, false, 16, 32}, {SlugAa::Wa, false, 0, 32}};
    for (const auto& [aa, evenOdd, bands, precision] : modes) {
                auto fast = makeSlug(aa, precision, evenOdd, false, bands), plain = makeSlug(aa, precision, evenOdd, true, bands);
                ASSERT_TRUE(fast && plain);
                for (const auto& c : cases) {
                    ASSERT_TRUE(c.font);
                    for (double size : {9.0, 33.0, 150.0}) {
                        Scene scene{c.font, {}, size};
                        double x = 3.3;
                        for (char32_t ch : c.text) {
                            scene.glyphs.push_back({c.font->glyphIndex(ch), Vec2(x, 1.1 * size)});
                            x += 1.05 * size;
                        }
                        int w = static_cast<int>(x) + 4, h = static_cast<int>(1.4 * size) + 4;
                        ASSERT_TRUE(fast->setScene(scene).ok());
                        ASSERT_TRUE(plain->setScene(scene).ok());
                        for (double deg : {0.0, 23.0}) {
                            EXPECT_EQ(pixelsApart(*fast, *plain, w, h, imageTransform(w, h, deg)), 0)
                                << aaName(aa) << (evenOdd ? " evenodd " : " ") << size << " px " << deg << "° bands "
                                << bands;
                            ++compared;
                        }
                        // The shortcut must actually fire somewhere (the probe counts no curve there).
                        double cf = renderProbe(*fast, w, h, imageTransform(w, h)).totalCost();
                        double cp = renderProbe(*plain, w, h, imageTransform(w, h)).totalCost();
                        EXPECT_LE(cf, cp);
                        skippedSome += cf < 0.9 * cp;
                    }
                }
    }
    EXPECT_GT(compared, 100);
    EXPECT_GT(skippedSome, compared / 4);
}

// [SECTION] fill rules and debug views

TEST_F(SlugGpu, EvenOddEmptiesDoublyWoundRegions) {
    for (bool evenOdd : {false, true}) {
        auto r = makeSlug(SlugAa::Avg, 16, evenOdd);
        ASSERT_TRUE(r);
        expectNestedSquaresFill(drawNestedSquares(*r, Vec2(4, 44)), evenOdd);
    }
}

TEST_F(SlugGpu, CostAndBandViewsColourThePixels) {
    auto r = makeSlug(SlugAa::Avg);
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->supports(DebugView::Cost));
    EXPECT_TRUE(r->supports(DebugView::Bands));
    EXPECT_FALSE(r->supports(DebugView::Regions));
    Probe p = probeAtSign(*r);
    EXPECT_GE(p.maxCost(), 4.0f);
    EXPECT_LE(p.maxCost(), static_cast<float>(r->data().glyphs[0].hMaxCurves + r->data().glyphs[0].vMaxCurves));
    for (DebugView view : {DebugView::Cost, DebugView::Bands}) {
        std::vector<uint8_t> rgba = test::drawRgba(*r, 80, 80, imageTransform(80, 80), view);  // the probe's view
        ASSERT_FALSE(rgba.empty());
        std::set<uint32_t> colours;
        for (std::size_t i = 0; i < rgba.size(); i += 4) colours.insert(rgba[i] | rgba[i + 1] << 8 | rgba[i + 2] << 16);
        EXPECT_GT(colours.size(), 8u);
    }
}
