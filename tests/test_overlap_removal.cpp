// Overlap removal (core/overlap_removal): fonts without overlaps come back bit for bit; crossing,
// repeated, nested and edge-sharing contours become the filled region's boundary (winding 0 or 1,
// the same filled points); on a glyph with real overlaps the exact-area coverage of the result
// equals the reference of the input; contours are turned one by one; an outline it cannot
// resolve comes back as it was, turned by its own fill. FilledBoundary: the distance fields'
// boundary (filled side left, degenerate curves removed).
#include <gtest/gtest.h>

#include <algorithm>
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

double area(const std::vector<std::vector<QuadCurve>>& contours) {
    Outline o;
    for (const auto& c : contours) o.contours.push_back({c});
    return o.signedArea();
}

bool sameCurves(const std::vector<QuadCurve>& a, const std::vector<QuadCurve>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const QuadCurve& p, const QuadCurve& q) {
        return p.p0 == q.p0 && p.p1 == q.p1 && p.p2 == q.p2;
    });
}

// Two clockwise contours sharing a stretch of one parabola y = 2x(1 − x): the arc over x in
// [0, 1] closed by its chord, and the arc over [0.4, 1.4] closed by its chord. Partly coincident
// curved pieces: removeOverlaps cannot separate them.
Outline sharedParabola() {
    Outline o;
    o.contours.push_back({{{{0, 0}, {0.5, 1}, {1, 0}}, {{1, 0}, {0.5, 0}, {0, 0}}}});
    o.contours.push_back({{{{0.4, 0.48}, {0.9, 0.68}, {1.4, -1.12}}, {{1.4, -1.12}, {0.9, -0.32}, {0.4, 0.48}}}});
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
            OverlapRemoval r = removeOverlaps(o, {});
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
    OverlapRemoval r = removeOverlaps(o, {});
    ASSERT_TRUE(r.resolved);
    EXPECT_TRUE(r.changed);
    EXPECT_EQ(r.crossings, 2);
    ASSERT_EQ(r.outline.contours.size(), 1u);
    EXPECT_EQ(r.outline.contours[0].curves.size(), 8u);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 2 * 0.25 - 0.25 * 0.25, 1e-12);
    expectSameFill(o, r.outline, false);
    // Even-odd: the overlap becomes a hole.
    OverlapRemoval e = removeOverlaps(o, {.evenOdd = true});
    ASSERT_TRUE(e.resolved);
    EXPECT_NEAR(std::abs(e.outline.signedArea()), 2 * 0.25 - 2 * 0.25 * 0.25, 1e-12);
    expectSameFill(o, e.outline, true);
}

TEST(OverlapRemoval, RepeatedNestedAndSharedContours) {
    // A square repeated: one square. Repeated in reverse: nothing (the two cancel).
    Outline twice = test::square(0.2, 0.2, 0.5);
    twice.contours.push_back(test::square(0.2, 0.2, 0.5).contours[0]);
    OverlapRemoval r = removeOverlaps(twice, {});
    ASSERT_TRUE(r.resolved);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 0.25, 1e-12);
    expectSameFill(twice, r.outline, false);
    Outline cancel = test::square(0.2, 0.2, 0.5);
    cancel.contours.push_back(reversed(test::square(0.2, 0.2, 0.5)).contours[0]);
    r = removeOverlaps(cancel, {});
    ASSERT_TRUE(r.resolved);
    EXPECT_TRUE(r.outline.empty());
    // Nested, the same direction: nonzero keeps the outer square, even-odd makes a hole.
    Outline nested = test::square(0.1, 0.1, 0.8);
    nested.contours.push_back(test::square(0.3, 0.3, 0.2).contours[0]);
    r = removeOverlaps(nested, {});
    ASSERT_TRUE(r.resolved);
    EXPECT_EQ(r.outline.contours.size(), 1u);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 0.64, 1e-12);
    r = removeOverlaps(nested, {.evenOdd = true});
    ASSERT_TRUE(r.resolved);
    EXPECT_EQ(r.outline.contours.size(), 2u);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 0.64 - 0.04, 1e-12);
    expectSameFill(nested, r.outline, true);
    // Side by side, sharing part of an edge: the shared part goes, one outline remains.
    Outline sides = test::square(0.1, 0.1, 0.4);
    sides.contours.push_back(test::square(0.5, 0.2, 0.4).contours[0]);
    r = removeOverlaps(sides, {});
    ASSERT_TRUE(r.resolved);
    EXPECT_EQ(r.outline.contours.size(), 1u);
    EXPECT_NEAR(std::abs(r.outline.signedArea()), 2 * 0.16, 1e-12);
    expectSameFill(sides, r.outline, false);
    // Curves: a circle and an overlapping, repeated circle.
    Outline circles = test::circle({0.4, 0.5}, 0.3);
    circles.contours.push_back(test::circle({0.65, 0.5}, 0.25).contours[0]);
    circles.contours.push_back(test::circle({0.65, 0.5}, 0.25).contours[0]);
    r = removeOverlaps(circles, {});
    ASSERT_TRUE(r.resolved);
    EXPECT_EQ(r.outline.contours.size(), 1u);
    expectSameFill(circles, r.outline, false);
}

TEST(OverlapRemoval, AVertexOnAnotherContoursEdgeIsWhereItsFillChanges) {
    // A circle of eight quadratics whose vertices at 90° and 270° lie on the square's right edge:
    // the circle's curves split nowhere, yet the half inside the square must go.
    Outline o = test::square(0, 0, 1);
    o.contours.push_back(test::circle({1.0, 0.5}, 0.3).contours[0]);
    OverlapRemoval r = removeOverlaps(o, {});
    ASSERT_TRUE(r.resolved);
    EXPECT_TRUE(r.changed);
    EXPECT_EQ(r.outline.contours.size(), 1u);
    expectSameFill(o, r.outline, false);
}

TEST(OverlapRemoval, AHookCrossingItsOwnRayIsClassifiedRight) {
    // The curve (0, 0) → (1, 1) with control (0, 2) rises through y = 1.25 at x = 0.25 and falls
    // through it again at x = 0.69: a ray along +x from its middle meets it twice. Its contour is
    // crossed by a square (so each piece is classified alone); both ways round.
    for (bool clockwise : {true, false}) {
        Outline o;
        o.contours.push_back({{{{0, 0}, {0, 2}, {1, 1}}, {{1, 1}, {1, 0.5}, {1, 0}}, {{1, 0}, {0.5, 0}, {0, 0}}}});
        if (!clockwise) o.reverse();
        o.contours.push_back(test::square(0.8, -0.1, 0.3).contours[0]);
        OverlapRemoval r = removeOverlaps(o, {});
        ASSERT_TRUE(r.resolved) << clockwise;
        EXPECT_TRUE(r.changed);
        expectSameFill(o, r.outline, false);
    }
}

TEST(OverlapRemoval, ExactAreaOfAnOverlappingGlyphMatchesTheReference) {
    // EB Garamond Initials 'V': vines drawn over the letter (winding 2 where they cross it). The
    // summed area of the font's contours is off by up to half a pixel there; the boundary's is exact.
    auto font = test::loadFont("EBGaramond-Initials.ttf");
    ASSERT_TRUE(font);
    const Outline& o = font->glyph(font->glyphIndex('V')).value()->outline;
    OverlapRemoval r = removeOverlaps(o, {});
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

TEST(OverlapRemoval, ContoursAreTurnedOneByOne) {
    // Two squares apart, one counter-clockwise, one clockwise: the second is reversed curve for
    // curve, the first kept. All clockwise: as it was, unless the filled side is asked on the left.
    Outline o = test::square(0.1, 0.1, 0.3);
    o.contours.push_back(reversed(test::square(0.6, 0.1, 0.3)).contours[0]);
    OverlapRemoval r = removeOverlaps(o, {});
    ASSERT_TRUE(r.resolved);
    EXPECT_TRUE(r.changed);
    EXPECT_EQ(r.crossings, 0);
    ASSERT_EQ(r.outline.contours.size(), 2u);
    EXPECT_TRUE(sameCurves(r.outline.contours[0].curves, o.contours[0].curves));
    EXPECT_TRUE(sameCurves(r.outline.contours[1].curves, test::square(0.6, 0.1, 0.3).contours[0].curves));
    Outline cw = reversed(test::square(0.1, 0.1, 0.3));
    cw.contours.push_back(reversed(test::square(0.6, 0.1, 0.3)).contours[0]);
    r = removeOverlaps(cw, {});
    EXPECT_FALSE(r.changed);
    EXPECT_LT(r.outline.signedArea(), 0);
    r = removeOverlaps(cw, {.fillLeft = true});
    EXPECT_TRUE(r.changed);
    EXPECT_TRUE(sameCurves(r.outline.contours[1].curves, test::square(0.6, 0.1, 0.3).contours[0].curves));
    EXPECT_NEAR(r.outline.signedArea(), 2 * 0.09, 1e-12);
}

TEST(OverlapRemoval, AnUnresolvedOutlineComesBackTurnedByItsOwnFill) {
    const Outline o = sharedParabola();
    OverlapRemoval r = removeOverlaps(o, {});
    EXPECT_FALSE(r.resolved);
    EXPECT_FALSE(r.changed);
    ASSERT_EQ(r.outline.contours.size(), 2u);
    EXPECT_TRUE(sameCurves(r.outline.contours[1].curves, o.contours[1].curves));
    r = removeOverlaps(o, {.fillLeft = true});
    EXPECT_FALSE(r.resolved);
    EXPECT_TRUE(r.changed);
    ASSERT_EQ(r.outline.contours.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_TRUE(sameCurves(r.outline.contours[k].curves, reversed(o).contours[k].curves)) << k;
        EXPECT_GT(area({r.outline.contours[k].curves}), 0) << k;
    }
}

TEST(FilledBoundary, OverlapsNestingAndOrientation) {
    Outline two = test::square(0, 0, 1);
    two.contours.push_back(test::square(0.5, 0.25, 1).contours[0]);
    // Union of two unit squares overlapping by 0.5 × 0.75: area 2 − 0.375.
    EXPECT_NEAR(area(filledBoundary(two)), 2.0 - 0.375, 1e-9);

    Outline nested = test::square(0, 0, 1);
    nested.contours.push_back(test::square(0.25, 0.25, 0.5).contours[0]);  // same direction: ink in ink
    auto b = filledBoundary(nested);
    EXPECT_EQ(b.size(), 1u);
    EXPECT_NEAR(area(b), 1.0, 1e-12);

    Outline cw;
    cw.contours.push_back(reversed(test::square(0, 0, 1)).contours[0]);
    EXPECT_NEAR(area(filledBoundary(cw)), 1.0, 1e-12) << "clockwise ink is turned to fill on the left";

    Outline dup = test::square(0, 0, 1);
    dup.contours.push_back(dup.contours[0]);
    EXPECT_EQ(filledBoundary(dup).size(), 1u);
    EXPECT_NEAR(area(filledBoundary(dup)), 1.0, 1e-12);

    // A bow tie: one contour crossing itself; two triangles of area 0.25 each.
    Outline bow;
    bow.contours.push_back(test::polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));
    double a = 0;
    for (const auto& c : filledBoundary(bow)) a += std::abs(area({c}));
    EXPECT_NEAR(a, 0.5, 1e-9);

    // Curves: a circle overlapping a square.
    Outline mixed = test::square(0, 0, 1);
    mixed.contours.push_back(test::circle({1.0, 0.5}, 0.3).contours[0]);
    CoverageImage img(200, 200);
    rasterizeReference(mixed, placeGlyph({20, 180}, 120), 120, img);
    double inked = 0;
    for (double v : img.coverage) inked += v;
    EXPECT_NEAR(area(filledBoundary(mixed)) * 120 * 120, inked, 0.5);
}

TEST(FilledBoundary, ZeroLengthAndCollinearCurves) {
    Contour c = test::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    c.curves.insert(c.curves.begin() + 1, {{1, 0}, {1, 0}, {1, 0}});           // zero length
    c.curves[3] = {{1, 1}, {-0.2, 1}, {0, 1}};                                  // runs past its end and back
    Outline o;
    o.contours.push_back(c);
    auto b = filledBoundary(o);
    EXPECT_NEAR(area(b), 1.0, 1e-9);
    for (const auto& k : b)
        for (const auto& e : k) EXPECT_GT(glm::length(e.p2 - e.p0) + glm::length(e.p1 - e.p0), 1e-9);
}

TEST(FilledBoundary, FontsWithoutOverlapsComeBackCurveForCurveFilledOnTheLeft) {
    // The distance fields' edges on fonts without overlaps are the font's contours: each the
    // font's (degenerate curves removed) or reversed, in the font's order, the fill on the left.
    for (const char* name : {"OpenSans-Regular.ttf", "Blankenburg_UNZ1A.ttf"}) {
        auto font = test::loadFont(name);
        ASSERT_TRUE(font) << name;
        for (char32_t c = 33; c < 127; ++c) {
            Outline o = font->glyph(font->glyphIndex(c)).value()->outline;
            if (o.empty()) continue;
            removeDegenerateCurves(o);
            const Outline back = reversed(o);
            auto b = filledBoundary(o);
            ASSERT_EQ(b.size(), o.contours.size()) << name << " " << char(c);
            for (std::size_t k = 0; k < b.size(); ++k)
                EXPECT_TRUE(sameCurves(b[k], o.contours[k].curves) || sameCurves(b[k], back.contours[k].curves))
                    << name << " " << char(c) << " contour " << k;
            EXPECT_NEAR(area(b), std::abs(o.signedArea()), 1e-12) << name << " " << char(c);
        }
    }
}
