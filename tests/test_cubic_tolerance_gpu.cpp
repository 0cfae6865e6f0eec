// font.cubic_tolerance_em=auto (core/settings.h): every method draws a CFF font's cubics split
// within 5·10⁻⁴ em, Slug's exact coverage a finer split of the same face (10⁻⁴ em with 16-bit
// curves, 5·10⁻⁵ with 32-bit), through Font::withCubicTolerance, and so does every part of a hybrid
// whose Slug region draws it; a number applies to every method.
// The GPU half on Mesa llvmpipe through EGL against the exact reference (the font's own cubics).
#include <gtest/gtest.h>

#include "gpu_test_env.h"
#include "quality_test_helpers.h"
#include "settings.h"

using namespace gs;

namespace {

const char* kCff = "LinLibertine_R.otf";

int quadratics(const Font& font, char32_t ch) {
    auto g = font.glyph(font.glyphIndex(ch));
    EXPECT_TRUE(g.ok()) << g.error();
    int n = 0;
    if (g.ok())
        for (const auto& c : g.value()->outline.contours) n += static_cast<int>(c.curves.size());
    return n;
}

}  // namespace

TEST(CubicTolerance, AutoIsTheMeasuredDefaultAndANumberAppliesToEveryMethod) {
    const ParamSpec* spec = findParam("font.cubic_tolerance_em");
    ASSERT_NE(spec, nullptr);
    Settings s;
    EXPECT_EQ(spec->get(s), "auto");
    EXPECT_DOUBLE_EQ(outlineToleranceEm(s.font), 5e-4);
    EXPECT_DOUBLE_EQ(exactCurveToleranceEm(s.font, 16), 1e-4);
    EXPECT_DOUBLE_EQ(exactCurveToleranceEm(s.font, 32), 5e-5);
    ASSERT_TRUE(spec->set(s, "0.002").ok());
    EXPECT_DOUBLE_EQ(outlineToleranceEm(s.font), 0.002);
    EXPECT_DOUBLE_EQ(exactCurveToleranceEm(s.font, 16), 0.002);
    EXPECT_DOUBLE_EQ(exactCurveToleranceEm(s.font, 32), 0.002);
    EXPECT_FALSE(spec->set(s, "0").ok()) << "0 is not a tolerance; auto is spelled auto";
}

TEST(CubicTolerance, ACffFontsSiblingSplitsFinerAndIsLoadedOnce) {
    auto font = test::loadFont(kCff);
    ASSERT_TRUE(font);
    EXPECT_DOUBLE_EQ(font->cubicToleranceEm(), 5e-4);
    auto finer = font->withCubicTolerance(5e-5);
    ASSERT_TRUE(finer.ok()) << finer.error();
    EXPECT_DOUBLE_EQ(finer.value()->cubicToleranceEm(), 5e-5);
    EXPECT_GT(quadratics(*finer.value(), U'Q'), quadratics(*font, U'Q'));
    EXPECT_EQ(finer.value()->glyphIndex(U'Q'), font->glyphIndex(U'Q'));
    auto again = font->withCubicTolerance(5e-5);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again.value().get(), finer.value().get());
    auto same = font->withCubicTolerance(5e-4);
    ASSERT_TRUE(same.ok());
    EXPECT_EQ(same.value().get(), font.get());
    auto trueType = test::loadFont("OpenSans-Regular.ttf");  // no cubics: nothing to split finer
    ASSERT_TRUE(trueType);
    auto itself = trueType->withCubicTolerance(5e-5);
    ASSERT_TRUE(itself.ok());
    EXPECT_EQ(itself.value().get(), trueType.get());
}

TEST(CubicToleranceGpu, ExactCoverageDrawsTheFinerSplitAndReadsNoApproximation) {
    GS_REQUIRE_GPU();
    Settings exact32;
    exact32.slug.aa = SlugAa::Exact;
    exact32.slug.precision = 32;
    Settings at5e4 = exact32, at5e5 = exact32;
    at5e4.font.cubicToleranceEm = 5e-4;
    at5e5.font.cubicToleranceEm = 5e-5;
    const double size = 192;
    QualityRun autoRun = test::measureQuality("slug", exact32, kCff, size, "QSg");
    QualityRun coarse = test::measureQuality("slug", at5e4, kCff, size, "QSg");
    QualityRun fine = test::measureQuality("slug", at5e5, kCff, size, "QSg");
    ASSERT_EQ(autoRun.glyphs.size(), 3u);
    EXPECT_DOUBLE_EQ(autoRun.stats.curveToleranceEm, 5e-5);
    EXPECT_DOUBLE_EQ(coarse.stats.curveToleranceEm, 0) << "the font's own split: no sibling";
    // auto at 32 bits is 5·10⁻⁵ em: the same curves, the same pixels.
    EXPECT_DOUBLE_EQ(autoRun.rmse.mean, fine.rmse.mean);
    // Against the true cubics the 5·10⁻⁴ split is most of exact's error at 192 px; the finer
    // split leaves round-off (RESULTS.md, "Cubic tolerance": 0.417 and 0.056 over ASCII).
    EXPECT_LE(autoRun.rmse.mean, 0.15);
    EXPECT_GE(coarse.rmse.mean, autoRun.rmse.mean + 0.15);
    // Slug + WA draws the font's split whatever the rule says for exact.
    Settings wa;
    wa.slug.aa = SlugAa::Wa;
    QualityRun waRun = test::measureQuality("slug", wa, kCff, 48, "Q");
    EXPECT_DOUBLE_EQ(waRun.stats.curveToleranceEm, 0);
}

TEST(CubicToleranceGpu, AHybridWithExactSlugDrawsEveryPartFromTheFinerSplit) {
    // hybrid.slug_aa=exact: the field, the regions and hybrid-error's mask are of the same finer
    // split as the Slug region (core/gl/hybrid_renderer.cpp, prepare), so auto at 16 bits draws
    // what 10⁻⁴ em for every part draws, pixel for pixel; with wa the hybrid keeps the font's split.
    GS_REQUIRE_GPU();
    Settings exact;
    exact.hybrid.slugAa = SlugAa::Exact;
    Settings fine = exact, coarse = exact;
    fine.font.cubicToleranceEm = 1e-4;
    coarse.font.cubicToleranceEm = 5e-4;
    const double size = 96;
    QualityRun autoRun = test::measureQuality("hybrid-error", exact, kCff, size, "QSg");
    QualityRun fineRun = test::measureQuality("hybrid-error", fine, kCff, size, "QSg");
    QualityRun coarseRun = test::measureQuality("hybrid-error", coarse, kCff, size, "QSg");
    ASSERT_EQ(autoRun.glyphs.size(), 3u);
    std::printf("hybrid-error exact at %.0f px on QSg: auto %.3f, 1e-4 everywhere %.3f, 5e-4 everywhere %.3f\n", size,
                autoRun.rmse.mean, fineRun.rmse.mean, coarseRun.rmse.mean);
    EXPECT_DOUBLE_EQ(autoRun.stats.curveToleranceEm, exactCurveToleranceEm(exact.font, 16));
    EXPECT_DOUBLE_EQ(autoRun.rmse.mean, fineRun.rmse.mean);
    EXPECT_LT(autoRun.rmse.mean, coarseRun.rmse.mean);
    Settings wa;
    QualityRun waRun = test::measureQuality("hybrid-error", wa, kCff, size, "Q");
    EXPECT_DOUBLE_EQ(waRun.stats.curveToleranceEm, 0);
}
