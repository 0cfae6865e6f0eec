#include "sdf_generator.h"

#include <gtest/gtest.h>

#include "test_helpers.h"

using namespace gs;

TEST(SdfGenerator, SquareDistancesAreExact) {
    Outline sq = test::square(0, 0, 1);
    EXPECT_NEAR(signedDistance(sq, {0.5, 0.5}), 0.5, 1e-12);
    EXPECT_NEAR(signedDistance(sq, {0.1, 0.5}), 0.1, 1e-12);
    EXPECT_NEAR(signedDistance(sq, {1.3, 0.5}), -0.3, 1e-12);
    EXPECT_NEAR(signedDistance(sq, {1.3, 1.4}), -0.5, 1e-12);  // to the corner: (0.3, 0.4)
    SdfSettings s;
    s.res = 16;
    s.spreadTexels = 4;
    DistanceField f = generateSdf(sq, s);
    for (int v = 0; v < f.grid.height; ++v)
        for (int u = 0; u < f.grid.width; ++u) {
            double d = signedDistance(sq, f.grid.texelCenterEm(u, v)) * s.res;
            EXPECT_EQ(f.at(u, v), encodeDistance(d, 4)) << u << "," << v;
        }
}

TEST(SdfGenerator, CircleOfQuadraticsMatchesRadius) {
    Outline c = test::circle({0.5, 0.5}, 0.4);
    // The 8-arc circle deviates from the true one by < 1e-3 em; distances follow.
    for (double r : {0.0, 0.1, 0.3, 0.45})
        EXPECT_NEAR(signedDistance(c, {0.5 + r, 0.5}), 0.4 - r, 2e-3) << r;
    EXPECT_NEAR(signedDistance(c, {0.5, 0.5 + 0.6}), -0.2, 2e-3);
}

TEST(SdfGenerator, OverlappingSquaresMeasureToTheirUnion) {
    // Inside the overlap the nearest curve is the other square's edge, buried in ink: the
    // distance is to the union's boundary (its edge would read as an outline, a light streak),
    // and the sign comes from the winding number (a nearest-edge sign would say "outside").
    Outline o = test::square(0, 0, 1);
    o.contours.push_back(test::square(0.5, 0, 1).contours[0]);
    EXPECT_GT(signedDistance(o, {0.75, 0.5}), 0);
    EXPECT_NEAR(signedDistance(o, {0.75, 0.5}), 0.5, 1e-12);  // to the union's top and bottom
    EXPECT_NEAR(signedDistance(o, {0.95, 0.9}), 0.1, 1e-12);  // not 0.05, to the buried x = 1
    EXPECT_NEAR(signedDistance(o, {1.6, 0.5}), -0.1, 1e-12);
    Outline u;
    u.contours.push_back(test::polygon({{0, 0}, {1.5, 0}, {1.5, 1}, {0, 1}}));
    SdfSettings s;
    s.res = 32;
    DistanceField f = generateSdf(o, s), fu = generateSdf(u, s);
    ASSERT_EQ(f.grid.width, fu.grid.width);
    ASSERT_EQ(f.grid.height, fu.grid.height);
    std::vector<int8_t> mask = insideMask(o, f.grid);
    for (int v = 0; v < f.grid.height; ++v)
        for (int u = 0; u < f.grid.width; ++u) {
            Vec2 p = f.grid.texelCenterEm(u, v);
            bool inside = windingNumber(o, p) != 0;
            EXPECT_EQ(mask[static_cast<std::size_t>(v) * f.grid.width + u] > 0, inside);
            EXPECT_EQ(f.at(u, v) > 127, inside) << p.x << "," << p.y;
            // The field of the two squares is the field of their union.
            EXPECT_EQ(f.at(u, v), fu.at(u, v)) << p.x << "," << p.y;
        }
}

TEST(SdfGenerator, EncodingFollowsThesis33) {
    EXPECT_EQ(encodeDistance(-4, 4), 0);
    EXPECT_EQ(encodeDistance(4, 4), 255);
    EXPECT_EQ(encodeDistance(100, 4), 255);
    EXPECT_EQ(encodeDistance(0, 4), 128);  // 127.5 rounds up
    EXPECT_EQ(encodeDistance(-2, 4), 64);  // 63.75
}
