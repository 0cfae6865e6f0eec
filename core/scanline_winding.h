// Winding numbers along a horizontal line (a scanline), for code that samples whole rows: the
// y-monotone pieces of an outline, and per row their crossings sorted by x with prefix sums, so
// the winding number of the ray towards +x from any point of the row is one lookup. Used by the
// SDF inside mask, the MSDF sign and the thesis's supersampler; windingNumber (one point,
// core/outline.h) and the exact area rasterizer do not need it.
#pragma once
#include <utility>
#include <vector>

#include "outline.h"

namespace gs {

/// Appends the y-monotone pieces of `c` (splitYMonotone), leaving out horizontal ones: a
/// horizontal piece crosses no row.
void appendMonotonePieces(const QuadCurve& c, std::vector<QuadCurve>& out);
/// The same for every curve of the outline.
std::vector<QuadCurve> monotonePieces(const Outline& outline);

/// The crossings of the line at height y with y-monotone pieces. A piece counts on
/// [ymin, ymax), so an end point two pieces share counts once; rising pieces +1, falling −1.
class RowCrossings {
public:
    /// Replaces the row by the crossings of `pieces` at height `y` (reusing the storage).
    void build(const std::vector<QuadCurve>& pieces, double y);
    bool empty() const { return x_.empty(); }
    /// Winding number of the ray from (x, y) towards +x: the sum over crossings right of x.
    int windingRightOf(double x) const;

private:
    std::vector<std::pair<double, int>> sorted_;  // (x, direction), scratch of build()
    std::vector<double> x_;                       // crossing x, ascending
    std::vector<int> prefix_{0};                  // prefix_[i]: the directions of the first i crossings
    int total_ = 0;
};

}  // namespace gs
