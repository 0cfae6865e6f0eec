#include "curve_math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "test_helpers.h"

using namespace gs;

TEST(CurveMath, QuadraticRootsIncludingDoubleRoot) {
    std::array<double, 2> r{};
    ASSERT_EQ(solveQuadratic(1, -3, 2, r), 2);
    EXPECT_NEAR(r[0], 1, 1e-14);
    EXPECT_NEAR(r[1], 2, 1e-14);
    ASSERT_EQ(solveQuadratic(1, -2, 1, r), 2);  // (t − 1)²
    EXPECT_NEAR(r[0], 1, 1e-12);
    EXPECT_NEAR(r[1], 1, 1e-12);
    // Near-double root lost to rounding is kept.
    ASSERT_EQ(solveQuadratic(1, -2, 1 + 1e-17, r), 2);
    EXPECT_NEAR(r[0], 1, 1e-8);
    EXPECT_EQ(solveQuadratic(1, 0, 1, r), 0);
    ASSERT_EQ(solveQuadratic(0, 2, -1, r), 1);  // linear
    EXPECT_NEAR(r[0], 0.5, 1e-15);
    // Catastrophic cancellation case: roots 1e-8 and 1e8.
    ASSERT_EQ(solveQuadratic(1, -(1e8 + 1e-8), 1, r), 2);
    EXPECT_NEAR(r[0], 1e-8, 1e-20);
    EXPECT_NEAR(r[1], 1e8, 1e-6);
}

TEST(CurveMath, CubicRootsKnownAndDouble) {
    std::array<double, 3> r{};
    // (t − 1)(t − 2)(t − 3)
    ASSERT_EQ(solveCubic(1, -6, 11, -6, r), 3);
    EXPECT_NEAR(r[0], 1, 1e-12);
    EXPECT_NEAR(r[1], 2, 1e-12);
    EXPECT_NEAR(r[2], 3, 1e-12);
    // (t − 1)²(t + 2): a double root.
    int n = solveCubic(1, 0, -3, 2, r);
    ASSERT_GE(n, 2);
    bool foundDouble = false, foundSingle = false;
    for (int i = 0; i < n; ++i) {
        foundDouble = foundDouble || std::abs(r[i] - 1) < 1e-6;
        foundSingle = foundSingle || std::abs(r[i] + 2) < 1e-9;
    }
    EXPECT_TRUE(foundDouble);
    EXPECT_TRUE(foundSingle);
    // One real root: t³ + t + 1.
    ASSERT_EQ(solveCubic(1, 0, 1, 1, r), 1);
    EXPECT_NEAR(r[0] * r[0] * r[0] + r[0] + 1, 0, 1e-12);
    // Degenerate leading coefficient falls back to the quadratic.
    ASSERT_EQ(solveCubic(0, 1, -3, 2, r), 2);
    EXPECT_NEAR(r[1], 2, 1e-12);
}

TEST(CurveMath, DistanceMatchesBruteForce) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 300; ++k) {
        QuadCurve c{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
        Vec2 p{u(rng), u(rng)};
        double brute = 1e300;
        for (int i = 0; i <= 20000; ++i) brute = std::min(brute, glm::length(c.eval(i / 20000.0) - p));
        CurveDistance d = distanceToCurve(c, p);
        EXPECT_LE(d.distance, brute + 1e-12);
        EXPECT_NEAR(d.distance, brute, 1e-6) << "case " << k;
        EXPECT_NEAR(glm::length(c.eval(d.t) - p), d.distance, 1e-12);
    }
}

TEST(CurveMath, WindingNumbersOfNestedAndOverlappingContours) {
    Outline o = test::square(0, 0, 1);
    EXPECT_EQ(windingNumber(o, {0.5, 0.5}), 1);
    EXPECT_EQ(windingNumber(o, {1.5, 0.5}), 0);
    // A point exactly at the height of a vertex counts once (half-open rule).
    EXPECT_EQ(windingNumber(o, {0.5, 0.0}), 1);
    EXPECT_EQ(windingNumber(o, {-0.5, 1.0}), 0);
    o.contours.push_back(test::square(0.5, 0.5, 1).contours[0]);
    EXPECT_EQ(windingNumber(o, {0.75, 0.75}), 2);
    // A reversed inner contour makes a hole.
    Outline ring = test::square(0, 0, 3);
    Outline hole = test::square(1, 1, 1);
    hole.reverse();
    ring.contours.push_back(hole.contours[0]);
    EXPECT_EQ(windingNumber(ring, {1.5, 1.5}), 0);
    EXPECT_EQ(windingNumber(ring, {0.5, 1.5}), 1);
    // Curved contour: circle.
    Outline c = test::circle({0, 0}, 1);
    EXPECT_EQ(windingNumber(c, {0, 0}), 1);
    EXPECT_EQ(windingNumber(c, {0.99, 0}), 1);
    EXPECT_EQ(windingNumber(c, {1.01, 0}), 0);
}

TEST(CurveMath, CubicsSplitWithinToleranceOnRealCffGlyphs) {
    // Reload Linux Libertine's cubics at several tolerances; every quadratic piece must stay
    // within the tolerance of the cubic it replaces (sampled densely).
    for (double tol : {1e-3, 1e-4}) {
        std::vector<QuadCurve> quads;
        CubicCurve cubic{{0, 0}, {0.1, 0.6}, {0.9, -0.4}, {1, 0.2}};
        double measured = cubicToQuadratics(cubic, tol, quads);
        double worst = 0;
        for (int i = 0; i <= 4000; ++i) {
            Vec2 p = cubic.eval(i / 4000.0);
            double best = 1e300;
            for (const auto& q : quads) best = std::min(best, distanceToCurve(q, p).distance);
            worst = std::max(worst, best);
        }
        EXPECT_LE(worst, tol) << "tolerance " << tol;
        EXPECT_GT(quads.size(), 1u);
        // The distance it reports is the one a dense sampling finds, within 1%.
        EXPECT_LE(measured, tol);
        EXPECT_NEAR(measured, worst, 0.01 * worst) << "tolerance " << tol;
    }
    auto font = Font::load(test::fontPath("LinLibertine_R.otf"), 0, 1e-3);
    ASSERT_TRUE(font.ok()) << font.error();
    EXPECT_TRUE(font.value()->isCff());
    auto fine = Font::load(test::fontPath("LinLibertine_R.otf"), 0, 1e-6);
    ASSERT_TRUE(fine.ok());
    for (char32_t ch : {U'S', U'g', U'@', U'&'}) {
        const Outline& coarse = font.value()->glyph(font.value()->glyphIndex(ch)).value()->outline;
        const Outline& ref = fine.value()->glyph(fine.value()->glyphIndex(ch)).value()->outline;
        // Every point of the finely split outline lies within tolerance of the coarse one.
        double worst = 0;
        for (const auto& k : ref.contours)
            for (const auto& q : k.curves)
                for (double t : {0.0, 0.25, 0.5, 0.75}) {
                    Vec2 p = q.eval(t);
                    double best = 1e300;
                    for (const auto& kk : coarse.contours)
                        for (const auto& qq : kk.curves) best = std::min(best, distanceToCurve(qq, p).distance);
                    worst = std::max(worst, best);
                }
        EXPECT_LE(worst, 1e-3 + 2e-6) << "glyph " << static_cast<char>(ch);
        EXPECT_GT(coarse.signedArea(), 0) << "orientation normalised";
        EXPECT_GT(coarse.cubicErrorEm, 0.2e-3) << "glyph " << static_cast<char>(ch);
        EXPECT_LE(coarse.cubicErrorEm, 1e-3);
        EXPECT_LT(ref.cubicErrorEm, 1e-6);
    }
}

namespace {

// Distance from p to the polyline `pts`.
double distanceToPolyline(const std::vector<Vec2>& pts, Vec2 p) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        Vec2 d = pts[i + 1] - pts[i];
        double t = glm::dot(d, d) > 0 ? std::clamp(glm::dot(p - pts[i], d) / glm::dot(d, d), 0.0, 1.0) : 0.0;
        best = std::min(best, glm::length(p - (pts[i] + t * d)));
    }
    return best;
}

}  // namespace

TEST(CurveMath, CubicsFlattenWithinToleranceInStepsThatFollowTheCurvature) {
    // Nearly straight at the start, tight at the end.
    CubicCurve c{{0, 0}, {0.4, 0}, {1, 0.1}, {1, 1}};
    for (double tol : {1e-3, 1e-5}) {
        std::vector<Vec2> pts{c.p0};
        flattenCurve(c, tol, pts);
        EXPECT_EQ(pts.back(), c.p3);
        double worst = 0;
        for (int i = 0; i <= 20000; ++i) worst = std::max(worst, distanceToPolyline(pts, c.eval(i / 20000.0)));
        EXPECT_LE(worst, tol) << "tolerance " << tol;
        EXPECT_GT(worst, 0.3 * tol) << "no finer than it needs";
        // About as many points as the same curve as quadratics (within tol/100), flattened piece by
        // piece; fewer than one uniform step sized by the largest |C''| would take.
        std::vector<QuadCurve> quads;
        cubicToQuadratics(c, tol / 100, quads);
        std::vector<Vec2> viaQuads{c.p0};
        for (const auto& q : quads) flattenCurve(q, tol, viaQuads);
        EXPECT_LT(static_cast<double>(pts.size()), 1.2 * static_cast<double>(viaQuads.size())) << "tolerance " << tol;
        Vec2 d1 = c.p0 - 2.0 * c.p1 + c.p2, d2 = c.p1 - 2.0 * c.p2 + c.p3;
        double uniform = std::ceil(std::sqrt(6 * std::max(glm::length(d1), glm::length(d2)) / (8 * tol)));
        EXPECT_LT(static_cast<double>(pts.size()), 0.9 * uniform) << "tolerance " << tol;
    }
    // A line given as a cubic is one segment.
    std::vector<Vec2> line{Vec2(0, 0)};
    flattenCurve(CubicCurve{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, 1e-9, line);
    EXPECT_EQ(line.size(), 2u);
}

TEST(Outline, CffGlyphsKeepTheirCubicsTrueTypeGlyphsNone) {
    auto tt = test::loadFont("OpenSans-Regular.ttf");
    auto cff = test::loadFont("LinLibertine_R.otf");
    ASSERT_TRUE(tt && cff);
    for (char32_t ch : {U'S', U'o', U'H', U'@'}) {
        const Outline& t = tt->glyph(tt->glyphIndex(ch)).value()->outline;
        EXPECT_TRUE(t.cubicContours.empty());
        EXPECT_EQ(t.cubicErrorEm, 0.0);
        const Outline& o = cff->glyph(cff->glyphIndex(ch)).value()->outline;
        ASSERT_EQ(o.cubicContours.size(), o.contours.size()) << "glyph " << static_cast<char>(ch);
        EXPECT_LE(o.cubicCount(), o.curveCount());
        for (std::size_t k = 0; k < o.contours.size(); ++k) {
            // Same start, same orientation (the loader reverses both together), closed.
            const auto& cubics = o.cubicContours[k].curves;
            EXPECT_EQ(cubics.front().p0, o.contours[k].curves.front().p0);
            EXPECT_EQ(cubics.back().p3, cubics.front().p0);
            Outline quads;
            quads.contours.push_back(o.contours[k]);
            std::vector<Vec2> pts{cubics.front().p0};
            for (const auto& c : cubics) flattenCurve(c, 1e-6, pts);
            double area = 0;
            for (std::size_t i = 0; i + 1 < pts.size(); ++i) area += pts[i].x * pts[i + 1].y - pts[i + 1].x * pts[i].y;
            EXPECT_GT(0.5 * area * quads.signedArea(), 0.0) << "glyph " << static_cast<char>(ch) << " contour " << k;
            EXPECT_NEAR(0.5 * area, quads.signedArea(), 1e-3 * std::abs(quads.signedArea()));
        }
    }
}

TEST(Outline, TrueTypeAndCffShareOrientation) {
    auto tt = test::loadFont("OpenSans-Regular.ttf");
    auto cff = test::loadFont("LinLibertine_R.otf");
    ASSERT_TRUE(tt && cff);
    for (auto* f : {tt.get(), cff.get()}) {
        const Outline& o = f->glyph(f->glyphIndex(U'o')).value()->outline;
        ASSERT_EQ(o.contours.size(), 2u);
        // Inside the ring: winding ±1 → nonzero; the counter: 0.
        Box b = o.bounds();
        Vec2 c = 0.5 * (b.lo + b.hi);
        EXPECT_EQ(windingNumber(o, c), 0);
        EXPECT_EQ(windingNumber(o, Vec2(b.lo.x + 0.02, c.y)), 1);
    }
}
