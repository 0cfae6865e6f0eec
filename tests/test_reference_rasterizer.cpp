#include "reference_rasterizer.h"

#include <gtest/gtest.h>

#include "coverage_image.h"
#include "test_helpers.h"

using namespace gs;

TEST(ReferenceRasterizer, AxisAlignedSquareIsExact) {
    // A 2.5 px square with corners at fractional positions: areas are known in closed form.
    Outline sq = test::square(0, 0, 1);
    CoverageImage img(6, 6);
    rasterizeReference(sq, placeGlyph({1.25, 4.0}, 2.5), 2.5, img);
    // x from 1.25 to 3.75, y from 1.5 to 4.0 (y down).
    EXPECT_NEAR(img.at(1, 1), 0.75 * 0.5, 1e-9);
    EXPECT_NEAR(img.at(2, 2), 1.0, 1e-9);
    EXPECT_NEAR(img.at(3, 3), 0.75, 1e-9);
    EXPECT_NEAR(img.at(4, 2), 0.0, 1e-9);
    double total = 0;
    for (double c : img.coverage) total += c;
    EXPECT_NEAR(total, 2.5 * 2.5, 1e-9);
}

TEST(ReferenceRasterizer, OverlappingContoursUseNonzero) {
    // Two squares overlapping by half: the union's area, not the sum.
    Outline o = test::square(0, 0, 1);
    o.contours.push_back(test::square(0.5, 0, 1).contours[0]);
    CoverageImage img(8, 6);
    rasterizeReference(o, placeGlyph({1.3, 4.7}, 3.0), 3.0, img);
    double total = 0;
    for (double c : img.coverage) {
        EXPECT_LE(c, 1.0 + 1e-12);
        total += c;
    }
    EXPECT_NEAR(total, 1.5 * 3.0 * 3.0, 1e-9);
}

TEST(ReferenceRasterizer, CircleAreaMatchesOutlineArea) {
    Outline c = test::circle({0.5, 0.5}, 0.45);
    CoverageImage img(40, 40);
    rasterizeReference(c, placeGlyph({2.3, 37.6}, 35.0), 35.0, img);
    double total = 0;
    for (double v : img.coverage) total += v;
    // Flattening chords cut inside the arcs: at most the tolerance times the perimeter.
    double perimeterPx = 2 * M_PI * 0.45 * 35.0;
    EXPECT_NEAR(total, c.signedArea() * 35.0 * 35.0, kReferenceTolerancePx * perimeterPx);
}

TEST(ReferenceRasterizer, AgreesWithSupersamplerWithinItsError) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    for (char32_t ch : {U'a', U'g', U'S', U'@'}) {
        auto g = font->glyph(font->glyphIndex(ch));
        ASSERT_TRUE(g.ok());
        CoverageImage exact(30, 30), ss(30, 30);
        Vec2 pen{3.37, 22.61};
        rasterizeReference(g.value()->outline, placeGlyph(pen, 24.0), 24.0, exact);
        rasterizeSupersampled(g.value()->outline, pen, 24.0, 64, ss);
        double maxDiff = 0, sum2 = 0;
        for (std::size_t i = 0; i < exact.coverage.size(); ++i) {
            double d = exact.coverage[i] - ss.coverage[i];
            maxDiff = std::max(maxDiff, std::abs(d));
            sum2 += d * d;
        }
        // 64×64 point samples resolve coverage to ~1/64 along an edge crossing a pixel.
        EXPECT_LT(maxDiff * 255, 4.5) << "glyph " << static_cast<char>(ch);
        EXPECT_LT(std::sqrt(sum2 / exact.coverage.size()) * 255, 0.5) << "glyph " << static_cast<char>(ch);
    }
}

namespace {

// Largest difference in grey levels between two images of the same size.
double maxGreyDiff(const CoverageImage& a, const CoverageImage& b) {
    double worst = 0;
    for (std::size_t i = 0; i < a.coverage.size(); ++i) worst = std::max(worst, std::abs(a.coverage[i] - b.coverage[i]));
    return 255 * worst;
}

}  // namespace

TEST(ReferenceRasterizer, DrawsTheCffFontsCubicsNotTheQuadratics) {
    // At 0.01 em the quadratics stray by up to 2 px at 200 px per em; the reference must not move.
    auto coarse = Font::load(test::fontPath("LinLibertine_R.otf"), 0, 0.01);
    auto fine = Font::load(test::fontPath("LinLibertine_R.otf"), 0, 1e-6);
    ASSERT_TRUE(coarse.ok() && fine.ok());
    const double size = 200;
    for (char32_t ch : {U'Q', U'S'}) {
        const Outline& c = coarse.value()->glyph(coarse.value()->glyphIndex(ch)).value()->outline;
        const Outline& f = fine.value()->glyph(fine.value()->glyphIndex(ch)).value()->outline;
        ASSERT_FALSE(c.cubicContours.empty());
        const Vec2 pen{10.3, 190.6};
        CoverageImage fromCoarse(180, 260), fromFine(180, 260), quadsOnly(180, 260), ss(180, 260);
        rasterizeReference(c, placeGlyph(pen, size), size, fromCoarse);
        rasterizeReference(f, placeGlyph(pen, size), size, fromFine);
        // The 1e-6 em quadratics are 2e-4 px from the cubics: under 0.1 grey level anywhere.
        EXPECT_LT(maxGreyDiff(fromCoarse, fromFine), 0.1) << "glyph " << static_cast<char>(ch);
        Outline quads = c;
        quads.cubicContours.clear();
        rasterizeReference(quads, placeGlyph(pen, size), size, quadsOnly);
        EXPECT_GT(maxGreyDiff(quadsOnly, fromFine), 50.0) << "the check would see the quadratics";
        // The supersampler draws the cubics too: 8 × 8 samples resolve coverage to ~1/8 on an edge.
        rasterizeSupersampled(c, pen, size, 8, ss);
        EXPECT_LT(maxGreyDiff(ss, fromFine), 255.0 / 8 + 4) << "glyph " << static_cast<char>(ch);
    }
}
