// Where two quadratics meet (core/curve_crossings): crossings at the right parameters, each point
// once, partly coincident arcs refused, and the neighbours' shortcut (onlyTheJoint) never hiding
// a point that the subdivision finds.
#include "curve_crossings.h"

#include <gtest/gtest.h>

#include <random>

using namespace gs;

namespace {

QuadCurve segment(Vec2 a, Vec2 b) { return {a, 0.5 * (a + b), b}; }

}  // namespace

TEST(CurveCrossings, SegmentsAndArcsMeetWhereTheyCross) {
    std::vector<CurveHit> hits;
    ASSERT_TRUE(findCurveHits(segment({0, 0}, {1, 1}), segment({0, 1}, {1, 0}), hits));
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].t, 0.5, 1e-12);
    EXPECT_NEAR(hits[0].s, 0.5, 1e-12);
    // The arc y = 2x(1 − x) (peak 0.5) and the line y = 0.32: x = 0.2 and 0.8.
    const QuadCurve arc{{0, 0}, {0.5, 1}, {1, 0}};
    ASSERT_TRUE(findCurveHits(arc, segment({-1, 0.32}, {2, 0.32}), hits));
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].t, 0.2, 1e-12);
    EXPECT_NEAR(hits[1].t, 0.8, 1e-12);
    // A segment ending on the arc (a T-junction) meets it once, at its end.
    ASSERT_TRUE(findCurveHits(arc, segment({0.5, 0.5}, {0.5, -1}), hits));
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].s, 0.0, 1e-9);
    // Collinear segments overlapping: each splits where the other ends inside it.
    ASSERT_TRUE(findCurveHits(segment({0, 0}, {1, 0}), segment({0.25, 0}, {2, 0}), hits));
    EXPECT_EQ(hits.size(), 2u);
    // Apart: nothing.
    ASSERT_TRUE(findCurveHits(arc, segment({0, 1}, {1, 1}), hits));
    EXPECT_TRUE(hits.empty());
}

TEST(CurveCrossings, PartlyCoincidentArcsAreRefused) {
    // The same parabola over x in [0, 1] and [0.4, 1.4]: they share a stretch.
    std::vector<CurveHit> hits;
    EXPECT_FALSE(findCurveHits({{0, 0}, {0.5, 1}, {1, 0}}, {{0.4, 0.48}, {0.9, 0.68}, {1.4, -1.12}}, hits));
}

TEST(CurveCrossings, OnlyTheJointAgreesWithTheSubdivision) {
    // Smooth joints (an S and a convex arc) meet at the joint alone; a cusp that runs back along
    // the first curve, and a hairpin whose second curve crosses the first, do not.
    EXPECT_TRUE(onlyTheJoint({1, 0}, {Vec2(0, 0), Vec2(0.5, 1)}, {Vec2(1.5, -1), Vec2(2, 0)}));
    EXPECT_TRUE(onlyTheJoint({1, 0}, {Vec2(0, 0), Vec2(0.5, 0.5)}, {Vec2(1.5, -0.5), Vec2(2, -2)}));
    EXPECT_FALSE(onlyTheJoint({1, 0}, {Vec2(0, 0), Vec2(0.5, 0)}, {Vec2(0.5, 0), Vec2(0.2, 0.1)}));
    EXPECT_FALSE(onlyTheJoint({1, 0}, {Vec2(0, 0), Vec2(0.5, 1)}, {Vec2(0.5, 1), Vec2(0.5, -1)}));
    // Random neighbours: wherever the shortcut says the joint alone, the subdivision finds no
    // other point. It says so for many (else it spares nothing), and many it refuses do meet
    // elsewhere (so a shortcut that always said yes would fail here).
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    int spared = 0, metElsewhere = 0;
    const Vec2 j(0.1, 0.2);
    for (int k = 0; k < 2000; ++k) {
        QuadCurve a{{u(rng), u(rng)}, {u(rng), u(rng)}, j}, b{j, {u(rng), u(rng)}, {u(rng), u(rng)}};
        std::vector<CurveHit> hits;
        ASSERT_TRUE(findCurveHits(a, b, hits));
        bool elsewhere = false;
        for (const CurveHit& h : hits) elsewhere = elsewhere || glm::length(a.eval(h.t) - j) > 1e-9;
        if (onlyTheJoint(j, {a.p0, a.p1}, {b.p1, b.p2})) {
            ++spared;
            EXPECT_FALSE(elsewhere) << k;
        } else {
            metElsewhere += elsewhere;
        }
    }
    EXPECT_GT(spared, 500);
    EXPECT_GT(metElsewhere, 100);
}
