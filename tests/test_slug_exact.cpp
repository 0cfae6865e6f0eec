// Slug's exact-area coverage on the CPU (core/slug_exact): the footprint's slabs, one curve's
// area against geometry, and whole glyphs against the exact reference under upright, rotated and
// sheared affine maps (where the method is exact, so only round-off and the reference's own
// flattening may differ).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference_rasterizer.h"
#include "slug_exact.h"
#include "test_helpers.h"

using namespace gs;

namespace {

// ∫ (R − L) dy over every slab: the footprint's area.
double chordArea(const ExactFootprint& f) {
    double sum = 0;
    for (int i = 0; i < f.count; ++i) {
        const ExactSlab& s = f.slabs[i];
        auto W = [&](double y) { return 0.5 * (s.mR - s.mL) * y * y + (s.kR - s.kL) * y; };
        EXPECT_LE(s.mL * s.y0 + s.kL, s.mR * s.y0 + s.kR + 1e-12);
        EXPECT_LE(s.mL * s.y1 + s.kL, s.mR * s.y1 + s.kR + 1e-12);
        sum += W(s.y1) - W(s.y0);
    }
    return sum;
}

std::vector<QuadCurve> curvesOf(const Outline& o) {
    std::vector<QuadCurve> out;
    for (const auto& k : o.contours) out.insert(out.end(), k.curves.begin(), k.curves.end());
    return out;
}

// An affine em → image map: origin + M·p, M = size · rotation · shear · (y flipped).
struct Affine {
    Vec2 origin;
    double m00, m01, m10, m11;
    Vec2 apply(Vec2 p) const { return origin + Vec2(m00 * p.x + m01 * p.y, m10 * p.x + m11 * p.y); }
    Vec2 inverseLinear(Vec2 v) const {
        double det = m00 * m11 - m01 * m10;
        return Vec2((m11 * v.x - m01 * v.y) / det, (-m10 * v.x + m00 * v.y) / det);
    }
};

Affine makeAffine(Vec2 origin, double sizePx, double deg, double shear) {
    double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
    // (x, y) → (x + shear·y, −y), then rotated, then scaled.
    double a00 = 1, a01 = shear, a10 = 0, a11 = -1;
    Affine t;
    t.origin = origin;
    t.m00 = sizePx * (c * a00 - s * a10);
    t.m01 = sizePx * (c * a01 - s * a11);
    t.m10 = sizePx * (s * a00 + c * a10);
    t.m11 = sizePx * (s * a01 + c * a11);
    return t;
}

// Worst |exact − reference| over the image, and the number of pixels with any coverage.
double worstError(const Outline& o, const Affine& t, int w, int h, bool evenOdd, int* edgePixels = nullptr) {
    CoverageImage ref(w, h);
    // The largest magnification (Frobenius norm, an upper bound) sets the reference's flattening.
    const double scale = std::sqrt(t.m00 * t.m00 + t.m01 * t.m01 + t.m10 * t.m10 + t.m11 * t.m11);
    rasterizeReference(o, [&](Vec2 p) { return t.apply(p); }, scale, ref);
    const auto curves = curvesOf(o);
    const Vec2 dx = t.inverseLinear(Vec2(1, 0)), dy = t.inverseLinear(Vec2(0, 1));
    double worst = 0;
    int edges = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            Vec2 centre = t.inverseLinear(Vec2(i + 0.5, j + 0.5) - t.origin);
            double c = exactFill(exactMeanWinding(curves, centre, dx, dy), evenOdd);
            double r = ref.at(i, j);
            edges += r > 1e-9 && r < 1 - 1e-9;
            worst = std::max(worst, std::abs(c - r));
        }
    if (edgePixels) *edgePixels = edges;
    return worst;
}

}  // namespace

TEST(SlugExact, FootprintSlabsTileTheParallelogram) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 200; ++k) {
        Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
        if (k % 4 == 0) a.y = 0;  // a horizontal edge (upright and sheared views): one slab
        ExactFootprint f = exactFootprint(a, b);
        double area = 4 * std::abs(a.x * b.y - a.y * b.x);
        ASSERT_GT(area, 0);
        EXPECT_NEAR(f.area, area, 1e-12);
        EXPECT_NEAR(chordArea(f), area, 1e-9 * std::max(1.0, area)) << k;
        EXPECT_EQ(f.count, k % 4 == 0 ? 1 : 3) << k;
        EXPECT_NEAR(f.left, -(std::abs(a.x) + std::abs(b.x)), 1e-15);
    }
    // Upright: the unit square [−½, ½]².
    ExactFootprint f = exactFootprint(Vec2(0.5, 0), Vec2(0, 0.5));
    ASSERT_EQ(f.count, 1);
    EXPECT_DOUBLE_EQ(f.slabs[0].y0, -0.5);
    EXPECT_DOUBLE_EQ(f.slabs[0].y1, 0.5);
    EXPECT_DOUBLE_EQ(f.slabs[0].kL, -0.5);
    EXPECT_DOUBLE_EQ(f.slabs[0].kR, 0.5);
    EXPECT_EQ(exactFootprint(Vec2(1, 0), Vec2(2, 0)).count, 0);  // no height: degenerate
}

TEST(SlugExact, OneCurveAddsTheAreaLeftOfIt) {
    const ExactSlab unit{-0.5, 0.5, 0, -0.5, 0, 0.5};
    // A vertical line x = 0.25 rising through the square: 0.75 of it lies left.
    EXPECT_NEAR(exactSlabArea(test::line({0.25, -3}, {0.25, 2}), unit), 0.75, 1e-15);
    // Falling: the same area, negative. Wholly right: the square's height; wholly left: nothing.
    EXPECT_NEAR(exactSlabArea(test::line({0.25, 2}, {0.25, -3}), unit), -0.75, 1e-15);
    EXPECT_NEAR(exactSlabArea(test::line({3, -3}, {2, 0.25}), unit), 0.75, 1e-15);
    EXPECT_EQ(exactSlabArea(test::line({-0.6, -3}, {-0.5, 2}), unit), 0.0);
    // A diagonal through the centre: half the square.
    EXPECT_NEAR(exactSlabArea(test::line({-1, -1}, {1, 1}), unit), 0.5, 1e-15);
    // The parabola x = y² (control points (1, −1), (−1, 0), (1, 1)): left of it inside the square,
    // ∫ (y² + ½) dy over [−½, ½] = 1/12 + 1/2.
    EXPECT_NEAR(exactSlabArea({{1, -1}, {-1, 0}, {1, 1}}, unit), 1.0 / 12 + 0.5, 1e-14);
    // x = y² − ½ reaches the left side at y = 0: ∫ y² over [−½, ½] = 1/12.
    EXPECT_NEAR(exactSlabArea({{0.5, -1}, {-1.5, 0}, {0.5, 1}}, unit), 1.0 / 12, 1e-14);
    // A curve that leaves the slab and comes back (y = 1 − 4t(1−t)·…, a U in y): its two passes
    // through the square cancel where it is a closed loop's half, here two vertical-ish lines.
    QuadCurve u{{0.0, 2}, {0.0, -2}, {0.0, 2}};  // down to y = 0 and back up, on x = 0
    EXPECT_NEAR(exactSlabArea(u, unit), 0.0, 1e-15);
    // A horizontal curve adds nothing.
    EXPECT_EQ(exactSlabArea(test::line({-1, 0.1}, {1, 0.1}), unit), 0.0);
}

TEST(SlugExact, GlyphsMatchTheReferenceUnderAffineMaps) {
    // The method is exact for an affine map: upright, rotated, sheared, at sizes where a pixel
    // spans much of a glyph and where curves are long. Bound: the reference's flattening keeps
    // pixels within 0.05/255 of the area, plus round-off.
    struct Case {
        const char* font;
        char32_t ch;
    } cases[] = {{"OpenSans-Regular.ttf", U'@'}, {"Blankenburg_UNZ1A.ttf", U'g'}, {"EBGaramond-Initials.ttf", U'Q'}};
    struct View {
        double size, deg, shear;
    } views[] = {{5, 0, 0}, {13.3, 0, 0}, {17, 30, 0}, {17, 45, 0}, {23, 90, 0}, {20, 0, 0.4}, {19, 63, -0.7}};
    int edges = 0;
    for (const auto& c : cases) {
        auto font = test::loadFont(c.font);
        ASSERT_TRUE(font) << c.font;
        auto glyph = font->glyph(font->glyphIndex(c.ch));
        ASSERT_TRUE(glyph.ok());
        const Outline& o = glyph.value()->outline;
        for (const auto& v : views) {
            int n = static_cast<int>(std::ceil(2.2 * v.size)) + 6;
            Affine t = makeAffine(Vec2(0.5 * n + 0.37, 0.5 * n + 0.21), v.size, v.deg, v.shear);
            // Centre the glyph's box.
            Box b = o.bounds();
            Vec2 mid = t.apply(0.5 * (b.lo + b.hi)) - t.origin;
            t.origin = Vec2(0.5 * n + 0.37, 0.5 * n + 0.21) - mid;
            int e = 0;
            double worst = worstError(o, t, n, n, false, &e);
            edges += e;
            EXPECT_LT(worst, 5e-4) << c.font << " size " << v.size << " " << v.deg << "° shear " << v.shear;
        }
    }
    EXPECT_GT(edges, 1000);
}

TEST(SlugExact, OverlapsAreClampedAndEvenOddFolds) {
    // Two overlapping squares (winding 2 where they meet): the clamp is exact except in pixels
    // that hold winding 0, 1 and 2 together (where the edges cross); there a pixel with areas α
    // at 0 and β at 2 reads min(1, 1 − α + β) for 1 − α, off by min(α, β) ≤ ½.
    Outline o = test::square(0.1, 0.1, 0.5);
    o.contours.push_back(test::square(0.35, 0.35, 0.5).contours[0]);
    EXPECT_LE(worstError(o, makeAffine(Vec2(3.3, 36.4), 32, 0, 0), 40, 40, false), 0.5 + 1e-3);
    EXPECT_LE(worstError(o, makeAffine(Vec2(3.3, 36.4), 32, 0, 0), 40, 40, false), 0.25 + 1e-3);
    // Nested squares of the same direction: winding 2 inside the inner one. Each pixel holds
    // windings 1 and 2, or 0 and 1, only: the clamp is exact.
    Outline nested = test::square(0.125, 0.125, 0.75);
    nested.contours.push_back(test::square(0.375, 0.375, 0.25).contours[0]);
    const Affine t = makeAffine(Vec2(4.2, 44.3), 40, 0, 0);
    EXPECT_LT(worstError(nested, t, 48, 48, false), 1e-3);
    // Even-odd empties the inner square; at its centre the mean winding is 2.
    const auto curves = curvesOf(nested);
    Vec2 centre = t.inverseLinear(Vec2(24.5, 24.5) - t.origin);
    Vec2 dx = t.inverseLinear(Vec2(1, 0)), dy = t.inverseLinear(Vec2(0, 1));
    double w = exactMeanWinding(curves, centre, dx, dy);
    EXPECT_NEAR(std::abs(w), 2.0, 1e-9);
    EXPECT_NEAR(exactFill(w, true), 0.0, 1e-9);
    EXPECT_NEAR(exactFill(w, false), 1.0, 1e-12);
    EXPECT_NEAR(exactFill(1.5, true), 0.5, 1e-12);
    EXPECT_NEAR(exactFill(-0.25, true), 0.25, 1e-12);
}
