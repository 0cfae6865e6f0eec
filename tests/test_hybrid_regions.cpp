#include "hybrid_regions.h"

#include <gtest/gtest.h>

#include <random>

#include "hybrid_regions_error.h"
#include "hybrid_regions_field.h"
#include "reference_rasterizer.h"
#include "sdf_generator.h"
#include "test_helpers.h"

namespace gs {
namespace {

bool insideConvex(const Polygon& p, Vec2 q, double eps) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        Vec2 e = p[(i + 1) % p.size()] - p[i], d = q - p[i];
        if (e.x * d.y - e.y * d.x < -eps) return false;
    }
    return true;
}

TEST(HybridRegions, CornerTriangleHasTheCornersAngleAndOrientation) {
    auto corners = detectCorners(test::square(0, 0, 1), 170);
    ASSERT_EQ(corners.size(), 4u);
    for (const auto& c : corners) {
        Triangle t = cornerTriangle(c, 0.25, 0.0);
        EXPECT_NEAR(glm::length(t[0] - c.position), 0.0, 1e-12);  // apex on the corner
        Polygon p(t.begin(), t.end());
        EXPECT_NEAR(polygonArea(p), 0.5 * 0.25 * 0.25, 1e-12);    // right isosceles, legs 0.25
        // The triangle lies inside the convex square (the wedge between the arms).
        Vec2 centroid = (t[0] + t[1] + t[2]) / 3.0;
        EXPECT_GT(centroid.x, 0);
        EXPECT_LT(centroid.x, 1);
        EXPECT_GT(centroid.y, 0);
        EXPECT_LT(centroid.y, 1);
        // With a margin every edge moves out by it: the inradius grows by exactly the margin.
        Triangle m = cornerTriangle(c, 0.25, 0.01);
        auto inradius = [](const Triangle& tr) {
            Polygon q(tr.begin(), tr.end());
            double per = glm::length(tr[1] - tr[0]) + glm::length(tr[2] - tr[1]) + glm::length(tr[0] - tr[2]);
            return 2 * polygonArea(q) / per;
        };
        EXPECT_NEAR(inradius(m) - inradius(t), 0.01, 1e-12);
        for (Vec2 v : t) EXPECT_TRUE(insideConvex(Polygon(m.begin(), m.end()), v, 0));
    }
}

TEST(HybridRegions, ConvexHullByJarvisMarch) {
    std::vector<Vec2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {0.2, 0.7}};
    Polygon h = convexHull(pts);
    ASSERT_EQ(h.size(), 4u);  // interior and collinear points dropped
    EXPECT_NEAR(polygonArea(h), 1.0, 1e-12);
    for (Vec2 p : pts) EXPECT_TRUE(insideConvex(h, p, 1e-12));
}

// Merged polygons: every input inside one of them, none overlapping; their triangulation has
// each polygon's area and no two triangles overlap.
TEST(HybridRegions, MergeAndTriangulationPreserveAreaWithoutOverlap) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(0, 1), ang(0, 2 * M_PI), open(0.3, 2.8);
    std::vector<Polygon> input;
    for (int i = 0; i < 40; ++i) {
        Corner c{};
        c.position = {pos(rng), pos(rng)};
        double a = ang(rng), b = a + open(rng);
        c.intoFromPrev = -Vec2(std::cos(a), std::sin(a));
        c.intoFromNext = -Vec2(std::cos(b), std::sin(b));
        Triangle t = cornerTriangle(c, 0.08, 0.005);
        input.push_back({t[0], t[1], t[2]});
    }
    auto merged = mergeOverlapping(input);
    EXPECT_LT(merged.size(), input.size());  // 40 triangles in a unit square must touch
    for (const auto& tri : input) {
        bool contained = false;
        for (const auto& m : merged) {
            bool all = true;
            for (Vec2 v : tri) all = all && insideConvex(m, v, 1e-12);
            contained = contained || all;
        }
        EXPECT_TRUE(contained);
    }
    std::vector<Polygon> triangles;
    for (std::size_t i = 0; i < merged.size(); ++i) {
        EXPECT_GT(polygonArea(merged[i]), 0);
        for (std::size_t j = i + 1; j < merged.size(); ++j) EXPECT_FALSE(convexOverlap(merged[i], merged[j]));
        double sum = 0;
        for (const auto& t : triangulateConvex(merged[i])) {
            Polygon p(t.begin(), t.end());
            EXPECT_GE(polygonArea(p), 0);
            sum += polygonArea(p);
            triangles.push_back(p);
        }
        EXPECT_NEAR(sum, polygonArea(merged[i]), 1e-12);
    }
    for (std::size_t i = 0; i < triangles.size(); ++i)
        for (std::size_t j = i + 1; j < triangles.size(); ++j) {
            if (polygonArea(triangles[i]) > 1e-14 && polygonArea(triangles[j]) > 1e-14) {
                EXPECT_FALSE(convexOverlap(triangles[i], triangles[j]));
            }
        }
}

TEST(HybridRegions, OverlapTestSeparatesTouchingPolygons) {
    Polygon a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    Polygon b = {{1, 0}, {2, 0}, {2, 1}, {1, 1}};   // shares an edge
    Polygon c = {{0.9, 0.9}, {2, 0.9}, {2, 2}};      // overlaps a corner of a
    EXPECT_FALSE(convexOverlap(a, b));
    EXPECT_TRUE(convexOverlap(a, c));
    EXPECT_EQ(mergeOverlapping({a, b}).size(), 2u);
    EXPECT_EQ(mergeOverlapping({a, b, c}).size(), 1u);  // c joins a and b into one hull
}

// Listing 5.1's tiles: their union is exactly the marked cells, each covered once.
TEST(HybridRegions, LargestRectangleMergeCoversMarkedTilesExactly) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
        int cols = 5 + trial % 13, rows = 4 + trial % 9;
        std::vector<uint8_t> cells(static_cast<std::size_t>(cols) * rows);
        std::bernoulli_distribution on(0.2 + 0.03 * trial);
        for (auto& c : cells) c = on(rng) ? 1 : 0;
        auto tiles = mergeTiles(cells, cols, rows);
        std::vector<int> count(cells.size(), 0);
        for (const auto& t : tiles) {
            ASSERT_GE(t.col, 0);
            ASSERT_LE(t.col + t.cols, cols);
            ASSERT_GE(t.row, 0);
            ASSERT_LE(t.row + t.rows, rows);
            for (int r = t.row; r < t.row + t.rows; ++r)
                for (int c = t.col; c < t.col + t.cols; ++c) ++count[static_cast<std::size_t>(r) * cols + c];
        }
        for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(count[i], cells[i] ? 1 : 0) << "trial " << trial;
        // Largest first: the areas never increase.
        for (std::size_t i = 1; i < tiles.size(); ++i)
            EXPECT_LE(tiles[i].cols * tiles[i].rows, tiles[i - 1].cols * tiles[i - 1].rows);
    }
    // A full matrix is one tile; an L is two.
    EXPECT_EQ(mergeTiles(std::vector<uint8_t>(12, 1), 4, 3).size(), 1u);
    EXPECT_EQ(mergeTiles({1, 0, 0, 1, 0, 0, 1, 1, 1}, 3, 3).size(), 2u);
}

TEST(HybridRegions, TilesMarkCellsMeetingTheCornerSquare) {
    HybridSettings s;  // 64 texels/em, 4-texel square, 2 px tiles
    auto corners = detectCorners(test::square(0.25, 0.25, 0.5), 170);
    // At 192 px one SDF texel (3 px) is larger than 2 px: cells are one texel.
    TileRegions t = buildTileRegions({0, 0}, {1, 1}, corners, s, 192);
    EXPECT_DOUBLE_EQ(t.cellEm, 1.0 / 64);
    EXPECT_EQ(t.cols, 64);
    // Corners sit on cell boundaries (16/64 em): the 4-texel square meets 4 × 4 cells each.
    int marked = 0;
    for (auto m : t.slugCell) marked += m;
    EXPECT_EQ(marked, 4 * 16);
    int slugCells = 0, sdfCells = 0;
    for (const auto& r : t.slugTiles) slugCells += r.cols * r.rows;
    for (const auto& r : t.sdfTiles) sdfCells += r.cols * r.rows;
    EXPECT_EQ(slugCells, marked);
    EXPECT_EQ(sdfCells, 64 * 64 - marked);
    EXPECT_EQ(t.slugTiles.size(), 4u);
    // At 12 px a 2 px tile is 1/6 em: the last column is clipped to the box.
    TileRegions small = buildTileRegions({0, 0}, {1, 1}, corners, s, 12);
    EXPECT_EQ(small.cols, 6);
    EXPECT_NEAR(small.box({5, 0, 1, 1}).hi.x, 1.0, 1e-12);
}

TEST(HybridRegions, SelectorIsAboveHalfWithinTheRadius) {
    FieldGrid g;
    g.width = g.height = 32;
    g.res = 64;
    g.originEm = {0, 0};
    Vec2 seed = g.texelCenterEm(10, 10);
    auto sel = seedSelector(g, {seed}, 2.0);
    auto at = [&](int u, int v) { return sel[static_cast<std::size_t>(v) * g.width + u] / 255.0; };
    EXPECT_GT(at(10, 10), 0.5);
    EXPECT_GT(at(11, 11), 0.5);   // 1.41 texels
    EXPECT_GT(at(12, 10), 0.5);   // 2 texels: on the boundary, rounded up
    EXPECT_LT(at(13, 10), 0.5);   // 3 texels
    EXPECT_LT(at(12, 12), 0.5);   // 2.83 texels
    EXPECT_EQ(at(30, 30), 0.0);   // far: clamped
    EXPECT_NEAR(at(10, 10), 0.5 + 2.0 / (2 * kSelectorRangeTexels), 1.0 / 255);
    auto none = seedSelector(g, {}, 2.0);
    for (auto v : none) EXPECT_EQ(v, 0);
}

// [SECTION] the hybrids' 16-bit field and the error-driven region

TEST(HybridRegions, SixteenBitFieldDecodesToTheTrueDistance) {
    Outline sq = test::square(0.25, 0.25, 0.5);
    HybridField f = generateHybridSdf(sq, 64, 4);
    ASSERT_EQ(f.grid.channels, 1);
    for (int v = 0; v < f.grid.height; ++v)
        for (int u = 0; u < f.grid.width; ++u) {
            Vec2 p = f.grid.texelCenterEm(u, v);
            double d = std::clamp(signedDistance(sq, p) * 64, -4.0, 4.0);
            double decoded = (f.value(u, v) - 0.5) * 8;
            ASSERT_NEAR(decoded, d, 8.0 / 65535) << u << ", " << v;
        }
    appendSelectors(f, {std::vector<uint8_t>(f.texels.size(), 255)});
    EXPECT_EQ(f.grid.channels, 2);
    EXPECT_EQ(f.value(3, 3, 1), 1.0);
}

// The CPU model of the SDF shader on an axis-aligned edge at 4× magnification: bilinear
// interpolation of a linear distance is exact, so the linear step gives the box coverage.
TEST(HybridRegions, SdfModelIsExactOnAnAxisAlignedEdge) {
    Outline sq = test::square(0.25, 0.25, 0.5);
    HybridField f = generateHybridSdf(sq, 64, 4);
    const double S = 256;
    for (double x : {0.25 - 0.4 / S, 0.25 - 0.1 / S, 0.25 + 0.2 / S, 0.25 + 0.45 / S}) {
        double expected = std::clamp(0.5 + (x - 0.25) * S, 0.0, 1.0);
        EXPECT_NEAR(sdfModelCoverage(f, {x, 0.5}, S, false), expected, 0.5 / 255) << x;
    }
}

// The CPU model of Slug: on a vertical edge the horizontal ray is exact and WA weights it fully;
// the average mixes in the vertical ray, which sees the glyph's full height (coverage 1).
TEST(HybridRegions, SlugModelFollowsTheRayRules) {
    SlugModel m(test::square(0, 0, 1));
    const double S = 100;
    Vec2 p(0.3 / S, 0.5);  // 0.3 px inside the left edge, far from the corners
    EXPECT_NEAR(m.coverage(p, S, SlugAa::Wa), 0.8, 1e-9);
    EXPECT_NEAR(m.coverage(p, S, SlugAa::Avg), 0.9, 1e-9);
    EXPECT_NEAR(m.coverage({0.5, 0.5}, S, SlugAa::Wa), 1.0, 1e-12);
    EXPECT_NEAR(m.coverage({1.5, 0.5}, S, SlugAa::Wa), 0.0, 1e-12);
    // A 45° edge: WA gives both rays half the weight; each ray reads √2 times the distance.
    Outline diamond;
    diamond.contours.push_back(test::polygon({{0.5, 0}, {1, 0.5}, {0.5, 1}, {0, 0.5}}));
    SlugModel d(diamond);
    Vec2 q = Vec2(0.75, 0.25) + Vec2(1, -1) * (0.1 / S / std::sqrt(2.0));  // 0.1 px outside the lower-right edge
    EXPECT_NEAR(d.coverage(q, S, SlugAa::Wa), 0.5 - 0.1 * std::sqrt(2.0), 1e-6);
}

// A square's error region at 4×: only around its four corners (the SDF rounds them), nothing
// along the straight edges, where the 16-bit SDF is exact.
TEST(HybridRegions, ErrorMaskMarksCornersNotStraightEdges) {
    Outline sq = test::square(0.25, 0.25, 0.5);
    HybridField f = generateHybridSdf(sq, 64, 4);
    auto corners = detectCorners(sq, 170);
    ErrorMaskOptions o;
    o.scales = {4};
    ErrorMask m = measureSdfError(sq, f, o);
    EXPECT_GT(m.samples, 0);
    ASSERT_GT(m.markedTexels, 0);
    std::vector<int> perCorner(4, 0);
    for (int v = 0; v < m.grid.height; ++v)
        for (int u = 0; u < m.grid.width; ++u) {
            if (!m.marked[static_cast<std::size_t>(v) * m.grid.width + u]) continue;
            Vec2 c = m.grid.texelCenterEm(u, v);
            double best = 1e9;
            int which = 0;
            for (int k = 0; k < 4; ++k) {
                double d = glm::length(c - corners[k].position) * 64;
                if (d < best) best = d, which = k;
            }
            EXPECT_LT(best, 3.0) << "marked texel " << u << ", " << v << " is " << best << " texels from a corner";
            ++perCorner[which];
        }
    for (int n : perCorner) EXPECT_GT(n, 0);
    // The selector sends exactly the marked cells to Slug (value above 1/2 at their centres only).
    auto sel = errorSelector(m);
    for (std::size_t i = 0; i < sel.size(); ++i) EXPECT_EQ(sel[i] > 127, m.marked[i] == 1) << i;
    // Same square without corners to fix, a circle: far fewer marks for a larger outline.
    Outline disc = test::circle({0.5, 0.5}, 0.3);
    ErrorMask dm = measureSdfError(disc, generateHybridSdf(disc, 64, 4), o);
    EXPECT_LT(dm.markedTexels, m.markedTexels);
}

// A stem half a texel wide: the SDF cannot hold it (thesis 8.2.1), so the rule marks its length.
TEST(HybridRegions, ErrorMaskMarksAThinStem) {
    Outline stem = test::square(0, 0, 1);
    stem.contours[0] = test::polygon({{0.5, 0.2}, {0.5 + 0.5 / 64, 0.2}, {0.5 + 0.5 / 64, 0.8}, {0.5, 0.8}});
    HybridField f = generateHybridSdf(stem, 64, 4);
    ErrorMaskOptions o;
    o.scales = {2};
    ErrorMask m = measureSdfError(stem, f, o);
    // The stem is 0.6 em = 38 texels long: most of its rows must be marked.
    EXPECT_GT(m.markedTexels, 30);
    EXPECT_EQ(detectCorners(stem, 170).size(), 4u);  // the corner rule would only take its ends
}

// The error mask's reference at n × n phases comes from one rasterization at n × the size and
// box sums; each phase must equal rasterizing that phase directly: exactly for a polygon, within
// the reference's own flattening bound (0.05 grey levels) for curves, which flatten finer at n ×.
// Past the cell limit (here forced to 0) each phase is rasterized directly: exact.
TEST(HybridRegions, PhasedReferenceEqualsRasterizingEachPhase) {
    Outline triangle;
    triangle.contours.push_back(test::polygon({{0.1, 0.1}, {0.9, 0.2}, {0.3, 0.85}}));
    Outline disc = test::circle({0.45, 0.55}, 0.3);
    const double S = 37;
    const int W = 40, H = 41, n = 3;
    const Vec2 pen0(1.3, 38.6);
    struct Case {
        const Outline* shape;
        std::size_t maxCells;
        double bound;
    };
    for (Case c : {Case{&triangle, PhasedReference::kMaxSummedCells, 1e-9}, Case{&disc, PhasedReference::kMaxSummedCells, 0.05 / 255},
                   Case{&disc, 0, 1e-12}}) {
        PhasedReference phased(*c.shape, pen0, S, W, H, n, c.maxCells);
        double worst = 0;
        int edge = 0;
        for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b) {
                CoverageImage direct(W, H);
                rasterizeReference(*c.shape, placeGlyph(pen0 + Vec2(a, b) / double(n), S), S, direct);
                const CoverageImage& p = phased.phase(a, b);
                for (int j = 0; j < H; ++j)
                    for (int i = 0; i < W; ++i) {
                        worst = std::max(worst, std::abs(p.at(i, j) - direct.at(i, j)));
                        edge += direct.at(i, j) > 0.01 && direct.at(i, j) < 0.99;
                    }
            }
        EXPECT_LT(worst, c.bound);
        EXPECT_GT(edge, 9 * 60);  // the phases cross real edges, not only empty or full pixels
    }
}

}  // namespace

TEST(HybridRegions, SelectorTilesCoverEveryCellABilinearSampleCouldPickSlugIn) {
    // A 6 × 5 grid; selector bytes above 127 at a corner texel and one inside. Each marks its
    // 3 × 3 neighbourhood (clipped to the grid); a byte of exactly 127 marks nothing.
    FieldGrid grid;
    grid.width = 6;
    grid.height = 5;
    grid.res = 10;
    grid.originEm = Vec2(-0.1, -0.2);
    std::vector<uint8_t> a(30, 0), b(30, 0);
    a[0] = 200;          // texel (0, 0)
    b[2 * 6 + 4] = 128;  // texel (4, 2)
    b[4 * 6 + 0] = 127;  // texel (0, 4): not above 127
    TileRegions t = selectorTiles(grid, {a, b});
    ASSERT_EQ(t.slugCell.size(), 30u);
    for (int v = 0; v < 5; ++v)
        for (int u = 0; u < 6; ++u) {
            bool expect = (u <= 1 && v <= 1) || (std::abs(u - 4) <= 1 && std::abs(v - 2) <= 1);
            EXPECT_EQ(t.slugCell[static_cast<std::size_t>(v * 6 + u)] != 0, expect) << u << ", " << v;
        }
    // The merged tiles of both kinds cover the grid exactly once, and only their own cells.
    std::vector<int> covered(30, 0);
    for (const auto* list : {&t.slugTiles, &t.sdfTiles})
        for (const TileRect& r : *list)
            for (int v = r.row; v < r.row + r.rows; ++v)
                for (int u = r.col; u < r.col + r.cols; ++u) {
                    ++covered[static_cast<std::size_t>(v * 6 + u)];
                    EXPECT_EQ(t.slugCell[static_cast<std::size_t>(v * 6 + u)] != 0, list == &t.slugTiles);
                }
    for (int c : covered) EXPECT_EQ(c, 1);
    // Tile boxes are texel cells in em.
    Box whole = t.box(TileRect{0, 0, 6, 5});
    EXPECT_NEAR(whole.lo.x, -0.1, 1e-12);
    EXPECT_NEAR(whole.hi.y, -0.2 + 0.5, 1e-12);

    // Cells of 4 × 4 texels: 2 × 2 cells, the last row and column clipped to the grid. The
    // marked texels (rows 0–3) all lie in the bottom row of cells; the top row (texel row 4)
    // is SDF-only.
    TileRegions coarse = selectorTiles(grid, {a, b}, 4);
    ASSERT_EQ(coarse.cols, 2);
    ASSERT_EQ(coarse.rows, 2);
    EXPECT_EQ(coarse.slugCell, (std::vector<uint8_t>{1, 1, 0, 0}));
    Box corner = coarse.box(TileRect{1, 1, 1, 1});
    EXPECT_NEAR(corner.lo.x, -0.1 + 0.4, 1e-12);
    EXPECT_NEAR(corner.hi.x, -0.1 + 0.6, 1e-12);
    EXPECT_NEAR(corner.hi.y, -0.2 + 0.5, 1e-12);
}

}  // namespace gs
