#include "scanline_winding.h"

#include <algorithm>
#include <array>

#include "curve_math.h"

namespace gs {

void appendMonotonePieces(const QuadCurve& c, std::vector<QuadCurve>& out) {
    std::array<QuadCurve, 2> parts;
    int n = splitYMonotone(c, parts);
    for (int i = 0; i < n; ++i)
        if (parts[i].p0.y != parts[i].p2.y) out.push_back(parts[i]);
}

std::vector<QuadCurve> monotonePieces(const Outline& outline) {
    std::vector<QuadCurve> pieces;
    for (const auto& contour : outline.contours)
        for (const auto& c : contour.curves) appendMonotonePieces(c, pieces);
    return pieces;
}

void RowCrossings::build(const std::vector<QuadCurve>& pieces, double y) {
    sorted_.clear();
    for (const auto& c : pieces)
        if (int dir = monotoneCrossingDir(c, y)) sorted_.emplace_back(monotoneCrossingX(c, y), dir);
    std::sort(sorted_.begin(), sorted_.end());
    x_.clear();
    prefix_.assign(1, 0);
    total_ = 0;
    for (const auto& [x, dir] : sorted_) {
        x_.push_back(x);
        total_ += dir;
        prefix_.push_back(total_);
    }
}

int RowCrossings::windingRightOf(double x) const {
    auto at = std::upper_bound(x_.begin(), x_.end(), x);
    return total_ - prefix_[static_cast<std::size_t>(at - x_.begin())];
}

}  // namespace gs
