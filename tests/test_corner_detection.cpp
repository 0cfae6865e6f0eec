#include "corner_detection.h"

#include <gtest/gtest.h>

#include "test_helpers.h"

namespace gs {
namespace {

TEST(CornerDetection, SquareHasFourRightAngledConvexCorners) {
    auto corners = detectCorners(test::square(0, 0, 1), 170);
    ASSERT_EQ(corners.size(), 4u);
    for (const auto& c : corners) {
        EXPECT_NEAR(c.angleDeg, 90.0, 1e-9);
        EXPECT_TRUE(c.convex);
        // Both unit vectors point into the joint: the arms leave it along the two edges.
        EXPECT_NEAR(glm::length(c.intoFromPrev), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(c.intoFromPrev, c.intoFromNext), 0.0, 1e-12);
    }
    // The corner at (1, 0): arriving from (0, 0) moving +x, leaving towards (1, 1).
    bool found = false;
    for (const auto& c : corners)
        if (glm::length(c.position - Vec2(1, 0)) < 1e-12) {
            found = true;
            EXPECT_NEAR(c.intoFromPrev.x, 1.0, 1e-12);
            EXPECT_NEAR(c.intoFromNext.y, -1.0, 1e-12);
            EXPECT_NEAR(armNext(c).y, 1.0, 1e-12);
        }
    EXPECT_TRUE(found);
}

TEST(CornerDetection, CircleOfQuadraticsHasNone) {
    EXPECT_TRUE(detectCorners(test::circle({0, 0}, 1), 170).empty());
    // Even at the strictest threshold short of 180°, the tangents are continuous.
    EXPECT_TRUE(detectCorners(test::circle({0, 0}, 1), 179.9).empty());
}

TEST(CornerDetection, ThresholdSelectsByAngle) {
    // Three right angles, two of 135° and one straight joint at (1.5, 1.5).
    Outline o;
    o.contours.push_back(test::polygon({{0, 0}, {2, 0}, {2, 1}, {1.5, 1.5}, {1, 2}, {0, 2}}));
    // Angles: (0,0) 90, (2,0) 90, (2,1) 135, (1.5,1.5) 180, (1,2) 135, (0,2) 90.
    auto strict = detectCorners(o, 90.0001);
    EXPECT_EQ(strict.size(), 3u);  // only the right angles are below 90.0001°
    auto loose = detectCorners(o, 170);
    EXPECT_EQ(loose.size(), 5u);  // everything except the straight joint
    auto at90 = detectCorners(o, 90);
    EXPECT_EQ(at90.size(), 0u);  // dot > cos 90° = 0 is strict: a right angle is not below 90°
    for (const auto& c : loose) EXPECT_LT(c.angleDeg, 170.0);
}

TEST(CornerDetection, DegenerateControlPointTakesNextDistinctPoint) {
    // A square whose bottom edge is a quadratic with p1 = p2 and whose right edge has p0 = p1:
    // the tangents must come from p0 and p2 respectively, still a 90° corner at (1, 0).
    Outline o;
    Contour k;
    k.curves.push_back({{0, 0}, {1, 0}, {1, 0}});
    k.curves.push_back({{1, 0}, {1, 0}, {1, 1}});
    k.curves.push_back(test::line({1, 1}, {0, 1}));
    k.curves.push_back(test::line({0, 1}, {0, 0}));
    o.contours.push_back(k);
    auto corners = detectCorners(o, 170);
    ASSERT_EQ(corners.size(), 4u);
    for (const auto& c : corners) EXPECT_NEAR(c.angleDeg, 90.0, 1e-9);

    // A zero-length curve inside a smooth run must not create a corner.
    Outline withPoint = test::circle({0, 0}, 1);
    auto& curves = withPoint.contours[0].curves;
    Vec2 p = curves[2].p0;
    curves.insert(curves.begin() + 2, QuadCurve{p, p, p});
    EXPECT_TRUE(detectCorners(withPoint, 170).empty());
}

TEST(CornerDetection, ConcaveCornerIsNotConvex) {
    Outline o;  // an L shape, counter-clockwise: one reflex corner at (1, 1)
    o.contours.push_back(test::polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));
    auto corners = detectCorners(o, 170);
    ASSERT_EQ(corners.size(), 6u);
    int concave = 0;
    for (const auto& c : corners)
        if (!c.convex) {
            ++concave;
            EXPECT_NEAR(c.position.x, 1.0, 1e-12);
            EXPECT_NEAR(c.position.y, 1.0, 1e-12);
        }
    EXPECT_EQ(concave, 1);
}

TEST(CornerDetection, SpikeHasSmallAngle) {
    Outline o;  // a thin triangle with a 2·atan(0.01) ≈ 1.15° tip at (10, 0)
    o.contours.push_back(test::polygon({{0, -0.1}, {10, 0}, {0, 0.1}}));
    auto corners = detectCorners(o, 170);
    ASSERT_EQ(corners.size(), 3u);
    double minAngle = 180;
    for (const auto& c : corners) minAngle = std::min(minAngle, c.angleDeg);
    EXPECT_NEAR(minAngle, 2 * std::atan(0.01) * 180 / M_PI, 1e-6);
}

TEST(CornerDetection, OpenSansLettersMatchTheirShapes) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    auto count = [&](char32_t cp) {
        auto g = font->glyph(font->glyphIndex(cp));
        EXPECT_TRUE(g.ok());
        return detectCorners(g.value()->outline, 170).size();
    };
    EXPECT_EQ(count(U'O'), 0u);   // two smooth contours
    EXPECT_EQ(count(U'H'), 12u);  // twelve right angles
    EXPECT_EQ(count(U'I'), 4u);
    EXPECT_GT(count(U'A'), 0u);
}

}  // namespace
}  // namespace gs
