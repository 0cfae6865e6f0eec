// MSDF renders on llvmpipe against the exact reference (docs/protocols.md quality protocol), beside
// the SDF at the same resolution, and the shader agreeing with the CPU reconstruction.
#include <gtest/gtest.h>

#include "field_gpu_helpers.h"
#include "gpu_test_env.h"
#include "msdf_generator.h"
#include "quality_test_helpers.h"

using namespace gs;


TEST(MsdfGpu, BeatsSdfAtLargeSizesOnOpenSans) {
    GS_REQUIRE_GPU();
    // On the whole ascii set (the issue's figures): MSDF 64 1.03 / 0.91 grey at 96 / 192 px
    // against SDF 64 1.98 / 2.81, and msdfgen's 1.11 / 1.04. Here a subset with many corners,
    // so it stays fast: measured MSDF 1.35 / 1.26, SDF 2.85 / 3.91.
    for (double size : {96.0, 192.0}) {
        double m = test::measureQuality("msdf", Settings{}, "OpenSans-Regular.ttf", size, "HMWakgs&@").rmse.mean;
        double s = test::measureQuality("sdf", Settings{}, "OpenSans-Regular.ttf", size, "HMWakgs&@").rmse.mean;
        EXPECT_LT(m, size == 96 ? 1.6 : 1.5) << size;
        EXPECT_LT(m * 1.5, s) << size;
    }
}

TEST(MsdfGpu, BlankenburgAndInitialsBelowSdf) {
    GS_REQUIRE_GPU();
    QualityRun m = test::measureQuality("msdf", Settings{}, "Blankenburg_UNZ1A.ttf", 192, "ABRkx4*");
    QualityRun s = test::measureQuality("sdf", Settings{}, "Blankenburg_UNZ1A.ttf", 192, "ABRkx4*");
    // Measured: MSDF 2.89, SDF 8.23 (hairlines, notches, many corners); initials 3.32 / 3.82.
    EXPECT_LT(m.rmse.mean, 3.4);
    EXPECT_LT(m.rmse.mean * 2, s.rmse.mean);
    Settings hi;
    hi.msdf.res = hi.sdf.res = 128;
    QualityRun mi = test::measureQuality("msdf", hi, "EBGaramond-Initials.ttf", 96, "GX");
    QualityRun si = test::measureQuality("sdf", hi, "EBGaramond-Initials.ttf", 96, "GX");
    EXPECT_LT(mi.rmse.mean, si.rmse.mean);
    for (const auto& g : mi.glyphs) EXPECT_EQ(g.error.speckles, 0) << static_cast<char>(g.glyph.codepoint);
}

TEST(MsdfGpu, ShaderMatchesTheCpuReconstruction) {
    GS_REQUIRE_GPU();
    // The shader filters in float from textureGather, so llvmpipe draws what the CPU
    // reconstruction does; the only differences are float rounding at a pixel's 8-bit output.
    test::FieldView v = test::drawFieldView("msdf", Settings{});
    DistanceField f = generateMsdf(v.outline, MsdfSettings{});
    test::GreyDiff d = test::againstReconstruction(v, f, 2);
    // Measured: at most 1 grey level apart.
    EXPECT_LE(d.worst, 2);
    EXPECT_EQ(d.over, 0);
}

TEST(MsdfGpu, MtsdfUsesTrueDistanceWhenMinified) {
    GS_REQUIRE_GPU();
    // Magnified, MTSDF draws the median as MSDF does; minified (24 px is 2.7 texels a
    // pixel) the true distance in alpha takes over. Ascii set: MSDF 2.49 / 0.91 at 24 / 192
    // px, MTSDF 1.98 / 0.91, SDF 2.01 / 2.81. On this subset: 3.67 → 3.07 at 24 px.
    Settings mt;
    mt.msdf.mtsdf = true;
    const char* glyphs = "Ragk&";
    double small = test::measureQuality("msdf", Settings{}, "OpenSans-Regular.ttf", 24, glyphs).rmse.mean;
    double smallMt = test::measureQuality("msdf", mt, "OpenSans-Regular.ttf", 24, glyphs).rmse.mean;
    double large = test::measureQuality("msdf", Settings{}, "OpenSans-Regular.ttf", 192, glyphs).rmse.mean;
    double largeMt = test::measureQuality("msdf", mt, "OpenSans-Regular.ttf", 192, glyphs).rmse.mean;
    EXPECT_LT(smallMt, small - 0.3);
    EXPECT_NEAR(largeMt, large, 1e-9);
}
