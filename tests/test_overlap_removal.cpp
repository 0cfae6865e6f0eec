// Overlap removal (core/overlap_removal): fonts without overlaps come back bit for bit; crossing,
// repeated, nested and edge-sharing contours become the filled region's boundary (winding 0 or 1,
// the same filled points); and on a glyph with real overlaps the exact-area coverage of the result
// equals the reference of the input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "overlap_removal.h"
#include "reference_rasterizer.h"
#include "slug_exact.h"
#include "test_helpers.h"

using namespace gs;

namespace {

bool filled(int w, bool evenOdd) { return evenOdd ? (w % 2) != 0 : w != 0; }

// At `samples` random points of the box: the result fills where the input does, with winding 0 or 1.
void expectSameFill(const Outline& in, const Outline& out, bool evenOdd, int samples = 4000) {
    Box b = in.bounds();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(b.lo.x - 0.05, b.hi.x + 0.05), uy(b.lo.y - 0.05, b.hi.y + 0.05);
    int bad = 0, doubled = 0;
    for (int k = 0; k < samples; ++k) {
        Vec2 p(ux(rng), uy(rng));
        int wi = windingNumber(in, p), wo = windingNumber(out, p);
        bad += filled(wi, evenOdd) != (wo != 0);
        doubled += wo != 0 && wo != 1;
    }
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(doubled, 0);
}

Outline reversed(Outline o) {
    o.reverse();
    return o;
}

}  // namespace

TEST(OverlapRemoval, FontsWithoutOverlapsComeBackUnchanged) {
    for (const char* name : {"OpenSans-Regular.ttf", "Blankenburg_UNZ1A.ttf", "LinLibertine_R.otf"}) {
        auto font = test::loadFont(name);
        ASSERT_TRUE(font) << name;
        int glyphs = 0;
        for (char32_t c = 33; c < 127; ++c) {
            auto g = font->glyph(font->glyphIndex(c));
            ASSERT_TRUE(g.ok());
            const Outline& o = g.value()->outline;
            if (o.empty()) continue;
            OverlapRemoval r = removeOverlaps(o, false);
            EXPECT_TRUE(r.resolved) << name << " " << char(c);
            EXPECT_FALSE(r.changed) << name << " " << char(c) << ": " << r.crossings << " crossings";
            ++glyphs;
        }
        EXPECT_GT(glyphs, 80) << name;
    }
}

TEST(OverlapRemoval, CrossingSquaresBecomeTheirUnion) {
    Outline o = test::square(0.1, 0.1, 0.5);
    o.contours.push_back(test::square(0.35, 0.35, 0.5).contours[0]);
    OverlapRemoval r = removeOverlaps(o, false);
    ASSERT_TRUE(r.resolved);
    EXPECT_TRUE(r.changed);
    EXPECT_EQ(r.crossings, 2);
    ASSERT_EQ(r.outline.contours.size(), 1u);
    EXPECT_EQ(r.outline.contours[0].curves.size(), 8u);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 2 * 0.25 - 0.25 * 0.25, 1e-12);
    expectSameFill(o, r.outline, false);
    // Even-odd: the overlap becomes a hole.
    OverlapRemoval e = removeOverlaps(o, true);
    ASSERT_TRUE(e.resolved);
    EXPECT_NEAR(std::abs(e.outline.signedArea()), 2 * 0.25 - 2 * 0.25 * 0.25, 1e-12);
    expectSameFill(o, e.outline, true);
}

TEST(OverlapRemoval, RepeatedNestedAndSharedContours) {
    // A square repeated: one square. Repeated in reverse: nothing (the two cancel).
    Outline twice = test::square(0.2, 0.2, 0.5);
    twice.contours.push_back(test::square(0.2, 0.2, 0.5).contours[0]);
    OverlapRemoval r = removeOverlaps(twice, false);
    ASSERT_TRUE(r.resolved);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 0.25, 1e-12);
    expectSameFill(twice, r.outline, false);
    Outline cancel = test::square(0.2, 0.2, 0.5);
    cancel.contours.push_back(reversed(test::square(0.2, 0.2, 0.5)).contours[0]);
    r = removeOverlaps(cancel, false);
    ASSERT_TRUE(r.resolved);
    EXPECT_TRUE(r.outline.empty());
    // Nested, the same direction: nonzero keeps the outer square, even-odd makes a hole.
    Outline nested = test::square(0.1, 0.1, 0.8);
    nested.contours.push_back(test::square(0.3, 0.3, 0.2).contours[0]);
    r = removeOverlaps(nested, false);
    ASSERT_TRUE(r.resolved);
    EXPECT_EQ(r.outline.contours.size(), 1u);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 0.64, 1e-12);
    r = removeOverlaps(nested, true);
    ASSERT_TRUE(r.resolved);
    EXPECT_EQ(r.outline.contours.size(), 2u);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 0.64 - 0.04, 1e-12);
    expectSameFill(nested, r.outline, true);
    // Side by side, sharing part of an edge: the shared part goes, one outline remains.
    Outline sides = test::square(0.1, 0.1, 0.4);
    sides.contours.push_back(test::square(0.5, 0.2, 0.4).contours[0]);
    r = removeOverlaps(sides, false);
    ASSERT_TRUE(r.resolved);
    EXPECT_EQ(r.outline.contours.size(), 1u);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 2 * 0.16, 1e-12);
    expectSameFill(sides, r.outline, false);
    // Curves: a circle and an overlapping, repeated circle.
    Outline circles = test::circle({0.4, 0.5}, 0.3);
    circles.contours.push_back(test::circle({0.65, 0.5}, 0.25).contours[0]);
    circles.contours.push_back(test::circle({0.65, 0.5}, 0.25).contours[0]);
    r = removeOverlaps(circles, false);
    ASSERT_TRUE(r.resolved);
    EXPECT_EQ(r.outline.contours.size(), 1u);
    expectSameFill(circles, r.outline, false);
}

TEST(OverlapRemoval, ExactAreaOfAnOverlappingGlyphMatchesTheReference) {
    // EB Garamond Initials 'V': vines drawn over the letter (winding 2 where they cross it). The
    // summed area of the font's contours is off by up to half a pixel there; the boundary's is exact.
    auto font = test::loadFont("EBGaramond-Initials.ttf");
    ASSERT_TRUE(font);
    const Outline& o = font->glyph(font->glyphIndex('V')).value()->outline;
    OverlapRemoval r = removeOverlaps(o, false);
    ASSERT_TRUE(r.resolved);
    EXPECT_TRUE(r.changed);
    EXPECT_GT(r.crossings, 4);
    expectSameFill(o, r.outline, false, 20000);
    auto curvesOf = [](const Outline& x) {
        std::vector<QuadCurve> c;
        for (const auto& k : x.contours) c.insert(c.end(), k.curves.begin(), k.curves.end());
        return c;
    };
    const auto before = curvesOf(o), after = curvesOf(r.outline);
    for (double size : {12.0, 24.0}) {
        Box b = o.bounds();
        int W = static_cast<int>(std::ceil(b.size().x * size)) + 4, H = static_cast<int>(std::ceil(b.size().y * size)) + 4;
        Vec2 pen(2.3 - b.lo.x * size, 2.6 + b.hi.y * size);
        CoverageImage ref(W, H);
        rasterizeReference(o, placeGlyph(pen, size), size, ref);
        double worstBefore = 0, worstAfter = 0;
        for (int j = 0; j < H; ++j)
            for (int i = 0; i < W; ++i) {
                Vec2 c((i + 0.5 - pen.x) / size, (pen.y - j - 0.5) / size), dx(1 / size, 0), dy(0, -1 / size);
                worstBefore = std::max(worstBefore, std::abs(exactFill(exactMeanWinding(before, c, dx, dy), false) - ref.at(i, j)));
                worstAfter = std::max(worstAfter, std::abs(exactFill(exactMeanWinding(after, c, dx, dy), false) - ref.at(i, j)));
            }
        EXPECT_GT(worstBefore, 0.1) << size << " px: the overlaps do show without removal";
        EXPECT_LT(worstAfter, 5e-4) << size << " px";
    }
}
