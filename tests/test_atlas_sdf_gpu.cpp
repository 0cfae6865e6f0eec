// Atlas and SDF renders on llvmpipe against the exact reference (docs/protocols.md quality protocol).
#include <gtest/gtest.h>

#include "gpu_test_env.h"
#include "quality_test_helpers.h"
#include "offscreen_render.h"
#include "quality_runner.h"
#include "scene_reference.h"
#include "test_helpers.h"

using namespace gs;


TEST(AtlasGpu, AutoSizeAtIntegerOriginIsTheReference) {
    GS_REQUIRE_GPU();
    // atlas.px=auto at an integer pen copies the exact coverage texel for texel: only the
    // 8-bit rounding remains (≤ 0.5 grey, RMSE well under 0.3).
    for (double size : {12.0, 48.0}) {
        QualityRun q = test::measureQuality("atlas", Settings{}, "OpenSans-Regular.ttf", size, "Hamburgefonstiv");
        EXPECT_LT(q.rmse.mean, 0.3) << size;
        for (const auto& g : q.glyphs) EXPECT_LE(g.error.maxAbs, 1.0);
    }
}

TEST(AtlasGpu, FixedSizeMagnifiedIsBlurry) {
    GS_REQUIRE_GPU();
    // A 24 px atlas drawn at 96 px: bilinear magnification blurs edges (thesis 1.4.1).
    Settings s;
    s.atlas.px = 24;
    QualityRun q = test::measureQuality("atlas", s, "OpenSans-Regular.ttf", 96, "Hamburg");
    EXPECT_GT(q.rmse.mean, 4.0);
    EXPECT_LT(q.rmse.mean, 40.0);  // measured 28.9 (blur, not misplacement: the error is symmetric about the edges)
}

TEST(AtlasGpu, FreeTypeSourcesAreCloseButNotExact) {
    GS_REQUIRE_GPU();
    Settings s;
    s.atlas.source = AtlasSource::FreeType;
    QualityRun unhinted = test::measureQuality("atlas", s, "OpenSans-Regular.ttf", 24, "Hamburgefonstiv");
    s.atlas.source = AtlasSource::FreeTypeHinted;
    QualityRun hinted = test::measureQuality("atlas", s, "OpenSans-Regular.ttf", 24, "Hamburgefonstiv");
    // FreeType's 1× flattening costs a little; hinting moves stems to the grid, costing more.
    EXPECT_GT(unhinted.rmse.mean, 0.1);
    EXPECT_LT(unhinted.rmse.mean, 3.0);
    EXPECT_GT(hinted.rmse.mean, unhinted.rmse.mean);
}

TEST(SdfGpu, MatchesTheThesisBandOnOpenSans) {
    GS_REQUIRE_GPU();
    // Thesis Table 7.4, SDF (64 × 64): 2.29, 1.37, 1.95, 2.92 at 24–192 px; issue 2 asks ±25%.
    const std::pair<double, double> rows[] = {{24, 2.29}, {48, 1.37}, {96, 1.95}, {192, 2.92}};
    for (auto [size, thesis] : rows) {
        QualityRun q = test::measureQuality("sdf", Settings{}, "OpenSans-Regular.ttf", size, "ascii");
        EXPECT_NEAR(q.rmse.mean, thesis, 0.25 * thesis) << size << " px";
    }
}

TEST(SdfGpu, LowResolutionRoundsCornersAtLargeSizes) {
    GS_REQUIRE_GPU();
    Settings lo, hi;
    lo.sdf.res = 16;
    hi.sdf.res = 128;
    double eLo = test::measureQuality("sdf", lo, "Blankenburg_UNZ1A.ttf", 96, "AEHMW").rmse.mean;
    double eHi = test::measureQuality("sdf", hi, "Blankenburg_UNZ1A.ttf", 96, "AEHMW").rmse.mean;
    EXPECT_GT(eLo, 2.0 * eHi);
}

TEST(SceneGpu, RotatedSdfTextMatchesRotatedReference) {
    GS_REQUIRE_GPU();
    auto f = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(f);
    Scene scene{f, {}, 40};
    double x = 20;
    for (char32_t c : std::u32string(U"Kern")) {
        uint32_t g = f->glyphIndex(c);
        scene.glyphs.push_back({g, Vec2(x, 70)});
        x += f->glyph(g).value()->advanceEm * 40;
    }
    auto r = createRenderer("sdf", Settings{});
    ASSERT_TRUE(r.ok());
    ASSERT_TRUE(r.value()->setScene(scene).ok());
    RenderRequest req;
    req.width = 140;
    req.height = 110;
    req.transform = imageTransform(140, 110, 17.0);
    OffscreenTarget target;
    auto rgba = renderRgba(*r.value(), target, req);
    ASSERT_TRUE(rgba.ok()) << rgba.error();
    GreyImage grey = greyFromRgba(rgba.value(), 140, 110);
    CoverageImage ref(140, 110);
    std::vector<PlacedOutline> placed;
    for (const auto& g : scene.glyphs) placed.push_back({g.glyph, g.penPx});
    rasterizeScene(*f, placed, 40, layoutToImage(req.transform, 140, 110), 1.0, ref);
    ImageError e = compareToReference(grey, 0, 0, ref);
    EXPECT_LT(e.rmse, 4.0);
    EXPECT_EQ(e.speckles, 0);
    // And it drew something: the ink matches the reference's within 5%.
    double ink = 0, refInk = 0;
    for (int i = 0; i < 140 * 110; ++i) ink += (255 - grey.pixels[i]) / 255.0, refInk += ref.coverage[i];
    EXPECT_NEAR(ink, refInk, 0.05 * refInk);
}
