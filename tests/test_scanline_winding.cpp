// The scanline winding (core/scanline_winding.h) against the point query windingNumber: the same
// half-open rule, so every sample of every row must agree exactly, shared end points included.
#include <gtest/gtest.h>

#include "scanline_winding.h"
#include "test_helpers.h"

using namespace gs;

namespace {

// Compares every sample of a grid over the outline's box (and a margin), rows through end
// points included; returns the number of samples inside.
int expectRowsMatchPoints(const Outline& outline, int samples, const std::string& what) {
    Box b = outline.bounds();
    Vec2 lo = b.lo - 0.1, hi = b.hi + 0.1;
    std::vector<double> ys;
    for (int j = 0; j <= samples; ++j) ys.push_back(lo.y + (hi.y - lo.y) * j / samples);
    for (const auto& contour : outline.contours)
        for (const auto& c : contour.curves) ys.push_back(c.p0.y);  // rows through shared end points
    std::vector<QuadCurve> pieces = monotonePieces(outline);
    RowCrossings row;
    int inside = 0, mismatches = 0;
    for (double y : ys) {
        row.build(pieces, y);
        for (int i = 0; i <= samples; ++i) {
            Vec2 p(lo.x + (hi.x - lo.x) * i / samples, y);
            int w = row.windingRightOf(p.x);
            mismatches += w != windingNumber(outline, p);
            inside += w != 0;
        }
    }
    EXPECT_EQ(mismatches, 0) << what;
    return inside;
}

}  // namespace

TEST(ScanlineWinding, MonotonePiecesLeaveOutHorizontalOnes) {
    std::vector<QuadCurve> pieces;
    appendMonotonePieces(test::line({0, 1}, {2, 1}), pieces);  // horizontal: crosses no row
    EXPECT_TRUE(pieces.empty());
    appendMonotonePieces({{0, 0}, {1, 2}, {2, 0}}, pieces);  // an arch: two monotone halves
    EXPECT_EQ(pieces.size(), 2u);
    RowCrossings row;
    EXPECT_TRUE(row.empty());  // a row never built has no crossings
    EXPECT_EQ(row.windingRightOf(0), 0);
    row.build(pieces, 0.5);
    EXPECT_EQ(row.windingRightOf(-1), 0);  // rising then falling: in and out again
    EXPECT_NE(row.windingRightOf(1), 0);
    EXPECT_EQ(row.windingRightOf(3), 0);
    row.build(pieces, 5);
    EXPECT_TRUE(row.empty());
}

TEST(ScanlineWinding, RowsMatchThePointQueryOnShapesAndGlyphs) {
    Outline two = test::square(0, 0, 1);  // overlapping squares: winding 2 where both cover
    two.contours.push_back(test::square(0.5, 0.5, 1).contours[0]);
    EXPECT_GT(expectRowsMatchPoints(two, 64, "two squares"), 0);
    EXPECT_GT(expectRowsMatchPoints(test::circle({0, 0}, 1), 64, "circle"), 0);
    for (const char* name : {"OpenSans-Regular.ttf", "Blankenburg_UNZ1A.ttf", "LinLibertine_R.otf"}) {
        auto font = test::loadFont(name);
        ASSERT_TRUE(font) << name;
        for (char32_t c : {U'g', U'&', U'@', U'B'}) {
            auto g = font->glyph(font->glyphIndex(c));
            ASSERT_TRUE(g.ok()) << name;
            EXPECT_GT(expectRowsMatchPoints(g.value()->outline, 96, std::string(name) + " " + static_cast<char>(c)), 0);
        }
    }
}
