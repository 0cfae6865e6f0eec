// The `mtsdf` method on llvmpipe: its pixels against the exact reference at several sizes
// (DESIGN.md quality protocol on a glyph subset), beside SDF 64 and MSDF 64; each of its choices
// (16 bits, the box step, the footprint filter) against the alternative; and the paths claimed
// to draw the same pixels (hardware filter and gather of a 16-bit field, box quads and field
// quads) compared image to image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "field_gpu_helpers.h"
#include "field_renderer.h"
#include "gpu_test_env.h"
#include "msdf_generator.h"
#include "quality_test_helpers.h"
#include "render_test_helpers.h"
#include "test_helpers.h"

using namespace gs;

namespace {

const char* kGlyphs = "HMWakgs&@";  // stems, diagonals, curves, corners, a thin counter

double rmseOf(const std::string& method, const Settings& s, double size, const char* glyphs = kGlyphs) {
    return test::measureQuality(method, s, "OpenSans-Regular.ttf", size, glyphs).rmse.mean;
}

// "Rag&W" at `size` px, drawn by `renderer` under a rotation of `rotateDeg`, as grey.
GreyImage draw(MethodRenderer& renderer, double size, double rotateDeg) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    EXPECT_TRUE(font);
    if (!font) return {};
    Scene scene{font, {}, size};
    double x = 6.3;
    for (char c : std::string("Rag&W")) {
        uint32_t g = font->glyphIndex(static_cast<char32_t>(c));
        scene.glyphs.push_back({g, {x, 1.05 * size + 4.6}});
        x += 0.75 * size;
    }
    EXPECT_TRUE(renderer.setScene(scene).ok());
    int w = static_cast<int>(x + 0.5 * size), h = static_cast<int>(1.45 * size + 10);
    return test::drawGrey(renderer, w, h, imageTransform(w, h, rotateDeg));
}

GreyImage draw(const std::string& method, const Settings& s, double size, double rotateDeg = 0) {
    auto r = test::makeRenderer(method, s);
    return r ? draw(*r, size, rotateDeg) : GreyImage{};
}

}  // namespace

TEST(MtsdfGpu, BelowSdfAndMsdfAtEverySize) {
    GS_REQUIRE_GPU();
    // Measured (2026-12-17, llvmpipe) on this subset: MTSDF 1.03 / 2.17 / 0.97 / 0.76 / 0.73 at
    // 12 / 24 / 48 / 96 / 192 px; SDF 64 5.41 / 2.64 / 1.91 / 2.85 / 3.91; MSDF 64 5.92 / 3.19 /
    // 2.09 / 1.35 / 1.26.
    const double bound[] = {1.3, 2.4, 1.15, 0.9, 0.9};
    int i = 0;
    for (double size : {12.0, 24.0, 48.0, 96.0, 192.0}) {
        double m = rmseOf("mtsdf", Settings{}, size);
        EXPECT_LT(m, bound[i++]) << size;
        EXPECT_LT(m, 0.85 * std::min(rmseOf("sdf", Settings{}, size), rmseOf("msdf", Settings{}, size))) << size;
    }
}

TEST(MtsdfGpu, SixteenBitsBeatEightAtLargeSizes) {
    GS_REQUIRE_GPU();
    // The 8-bit step (2 · spread / 255 texels) is 0.14 px of edge position at 192 px; measured
    // 1.22 (8 bits, gather) and 1.93 (8 bits through llvmpipe's 8-bit filter) against 0.73.
    Settings eight;
    eight.mtsdf.bits = 8;
    eight.mtsdf.filter = FieldFilter::Gather;
    double wide = rmseOf("mtsdf", Settings{}, 192), narrow = rmseOf("mtsdf", eight, 192);
    EXPECT_LT(wide, 0.7 * narrow);
    eight.mtsdf.filter = FieldFilter::Hardware;
    EXPECT_LT(narrow, rmseOf("mtsdf", eight, 192));
}

TEST(MtsdfGpu, BoxStepAndFootprintEachLowerTheError) {
    GS_REQUIRE_GPU();
    // Measured: linear step 1.52 / 0.95 at 48 / 192 px against the box step's 0.97 / 0.73; at 12 px
    // one distance a pixel 5.40 against four half-pixel distances 1.03.
    Settings linear;
    linear.mtsdf.step = FieldStep::Linear;
    for (double size : {48.0, 192.0}) EXPECT_LT(rmseOf("mtsdf", Settings{}, size), 0.85 * rmseOf("mtsdf", linear, size)) << size;
    Settings onePoint;
    onePoint.mtsdf.footprintFromTexels = 0;
    EXPECT_LT(rmseOf("mtsdf", Settings{}, 12), 0.3 * rmseOf("mtsdf", onePoint, 12));
}

TEST(MtsdfGpu, HardwareFilterOf16BitsDrawsTheGatherPixels) {
    GS_REQUIRE_GPU();
    // One filtered fetch of RGBA16 against the shader's own filter of the same texels, from
    // gathers in float: the same pixels but for rounding (measured on llvmpipe: identical).
    Settings gather;
    gather.mtsdf.filter = FieldFilter::Gather;
    for (double size : {12.0, 48.0, 150.0}) {
        GreyImage hw = draw("mtsdf", Settings{}, size), sw = draw("mtsdf", gather, size);
        ASSERT_EQ(hw.pixels.size(), sw.pixels.size());
        test::GreyDiff d = test::compareGrey(hw, sw, 1);
        EXPECT_LE(d.worst, 1) << size;
        EXPECT_LT(d.rmse, 0.05) << size;
    }
}

TEST(MtsdfGpu, BoxQuadsDrawTheFieldQuadsPixels) {
    GS_REQUIRE_GPU();
    // The outline's box dilated by half a pixel against the whole padded field: pixels outside the
    // dilated box are more than half a pixel from the outline, so both draw them empty. Upright,
    // rotated and minified (where the padding, 7 texels, is about a pixel).
    Settings s;
    for (double rotate : {0.0, 33.0})
        for (double size : {9.0, 24.0, 150.0}) {
            auto make = [&](bool box) {
                MsdfSettings m = mtsdfGeneratorSettings(s);
                FieldMethod fm{"mtsdf", "msdf.frag", {"MTSDF", "HARDWARE_FILTER", "BOX_STEP", "FOOTPRINT"},
                               [m](const Outline& o) { return generateMsdf(o, m); },
                               {{"uBlendFrom", 0.25f}, {"uBlendWidth", 1.5f}, {"uFootprintFrom", 3.0f}}, box, {}};
                auto r = FieldRenderer::create(fm);
                EXPECT_TRUE(r.ok()) << r.error();
                return r.ok() ? draw(*r.value(), size, rotate) : GreyImage{};
            };
            GreyImage box = make(true), field = make(false);
            ASSERT_EQ(box.pixels.size(), field.pixels.size());
            test::GreyDiff d = test::compareGrey(box, field, 4);
            // Measured: at most 3 grey levels apart (a few pixels at the box's edge where the
            // field, not the outline, reaches past half a pixel), RMSE at most 0.011.
            EXPECT_LE(d.worst, 4) << size << " px, " << rotate << "°";
            EXPECT_LT(d.rmse, 0.05) << size << " px, " << rotate << "°";
        }
}

TEST(MtsdfGpu, MedianOf16BitsMatchesTheCpuReconstruction) {
    GS_REQUIRE_GPU();
    // With the linear step and the true distance never mixed in, the shader draws the median of
    // the hardware-filtered 16-bit channels, which the CPU reconstruction models exactly.
    Settings s;
    s.mtsdf.step = FieldStep::Linear;
    s.mtsdf.blendFromTexels = 16;
    test::FieldView v = test::drawFieldView("mtsdf", s);
    DistanceField f = generateMsdf(v.outline, mtsdfGeneratorSettings(s));
    ASSERT_TRUE(f.is16Bit());
    test::GreyDiff d = test::againstReconstruction(v, f, 1);
    // Measured: at most 1 grey level apart.
    EXPECT_LE(d.worst, 2);
    EXPECT_LE(d.over, 3);
}
