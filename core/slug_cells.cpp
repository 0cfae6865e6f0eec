#include "slug_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "curve_math.h"
#include "slug_bands.h"

namespace gs {

double SlugAxisBands::lo(int b) const {
    return b == 0 ? -std::numeric_limits<double>::infinity() : (b - double(offset)) / double(scale);
}
double SlugAxisBands::hi(int b) const {
    return b == count - 1 ? std::numeric_limits<double>::infinity() : (b + 1 - double(offset)) / double(scale);
}

namespace {

// Pieces of the curves small enough that their bounds hug the curve.
constexpr int kPiecesPerCurve = 4;
// Clearances past this are as good as infinite: skipping needs clearance · px/em > 0.57, which
// a capped cell still meets from 6 px per em on. It bounds the search.
constexpr double kClearanceCapEm = 0.1;

double boxDistance(const Box& a, const Box& b) {
    double dx = std::max({0.0, b.lo.x - a.hi.x, a.lo.x - b.hi.x});
    double dy = std::max({0.0, b.lo.y - a.hi.y, a.lo.y - b.hi.y});
    return std::sqrt(dx * dx + dy * dy);
}

// The cell as the shader sees it, grown so a sample whose band index rounds into it in fp32
// is still inside.
Box cellBox(const SlugAxisBands& x, const SlugAxisBands& y, int bx, int by) {
    Box b;
    b.lo = Vec2(x.lo(bx) - kSlugBandOverlapEm, y.lo(by) - kSlugBandOverlapEm);
    b.hi = Vec2(x.hi(bx) + kSlugBandOverlapEm, y.hi(by) + kSlugBandOverlapEm);
    return b;
}

int bandOf(const SlugAxisBands& a, double v) {
    double b = std::floor(v * double(a.scale) + double(a.offset));
    return static_cast<int>(std::clamp(b, 0.0, double(a.count - 1)));
}

}  // namespace

std::vector<SlugCell> buildSlugCells(const std::vector<QuadCurve>& curves, const Box& emBox, const SlugAxisBands& x,
                                     const SlugAxisBands& y, const std::vector<std::vector<int>>& hLists,
                                     const std::vector<std::vector<int>>& vLists) {
    const int nx = x.count, ny = y.count;
    auto at = [nx](int bx, int by) { return static_cast<std::size_t>(by) * nx + bx; };
    std::vector<SlugCell> cells(static_cast<std::size_t>(nx) * ny);
    // Bucket every piece into the cells its bounds meet (one cell of slack, then the exact test).
    std::vector<Box> pieces;
    std::vector<std::vector<int>> bucket(cells.size());
    for (const auto& c : curves)
        for (int k = 0; k < kPiecesPerCurve; ++k) {
            Box p = curveBounds(subCurve(c, double(k) / kPiecesPerCurve, double(k + 1) / kPiecesPerCurve));
            int id = static_cast<int>(pieces.size());
            pieces.push_back(p);
            int x0 = std::max(0, bandOf(x, p.lo.x) - 1), x1 = std::min(nx - 1, bandOf(x, p.hi.x) + 1);
            int y0 = std::max(0, bandOf(y, p.lo.y) - 1), y1 = std::min(ny - 1, bandOf(y, p.hi.y) + 1);
            for (int by = y0; by <= y1; ++by)
                for (int bx = x0; bx <= x1; ++bx)
                    if (boxDistance(cellBox(x, y, bx, by), p) == 0) bucket[at(bx, by)].push_back(id);
        }
    const double cellW = 1.0 / double(x.scale), cellH = 1.0 / double(y.scale);
    std::vector<Box> boxes(cells.size());
    for (int by = 0; by < ny; ++by)
        for (int bx = 0; bx < nx; ++bx) boxes[at(bx, by)] = cellBox(x, y, bx, by);
    for (int by = 0; by < ny; ++by)
        for (int bx = 0; bx < nx; ++bx) {
            SlugCell& cell = cells[at(bx, by)];
            const Box& box = boxes[at(bx, by)];
            cell.mixed = !bucket[at(bx, by)].empty();
            if (!cell.mixed) {
                // Nearest piece, ring by ring: cells of ring k are at least (k − 1) cells away.
                double best = kClearanceCapEm;
                auto visit = [&](int i, int j) {
                    if (i < 0 || j < 0 || i >= nx || j >= ny) return;
                    for (int id : bucket[at(i, j)])
                        best = std::min(best, boxDistance(box, pieces[static_cast<std::size_t>(id)]));
                };
                // The neighbours first, then every cell of the rectangle that could still hold
                // a nearer piece (its box nearer than the best so far).
                for (int j = by - 1; j <= by + 1; ++j)
                    for (int i = bx - 1; i <= bx + 1; ++i) visit(i, j);
                int kx = static_cast<int>(std::ceil(best / cellW)) + 1, ky = static_cast<int>(std::ceil(best / cellH)) + 1;
                for (int j = std::max(0, by - ky); j <= std::min(ny - 1, by + ky); ++j)
                    for (int i = std::max(0, bx - kx); i <= std::min(nx - 1, bx + kx); ++i) {
                        if ((std::abs(i - bx) <= 1 && std::abs(j - by) <= 1) || bucket[at(i, j)].empty()) continue;
                        if (boxDistance(box, boxes[at(i, j)]) >= best) continue;
                        visit(i, j);
                    }
                cell.clearanceEm = best;
                // The winding number at a point of the cell's finite part, from the horizontal
                // band's list: it holds every curve the ray there can cross.
                Vec2 p(std::clamp(0.5 * (std::max(box.lo.x, emBox.lo.x) + std::min(box.hi.x, emBox.hi.x)),
                                  box.lo.x, box.hi.x),
                       std::clamp(0.5 * (std::max(box.lo.y, emBox.lo.y) + std::min(box.hi.y, emBox.hi.y)),
                                  box.lo.y, box.hi.y));
                for (int i : hLists[static_cast<std::size_t>(by)])
                    cell.winding += crossingWinding(curves[static_cast<std::size_t>(i)], p);
            }
            // Ray direction: curves possibly ahead of a sample in the cell, each way.
            auto ahead = [&](const std::vector<int>& list, bool vertical, double lo, double hi, bool& reverse) {
                int plus = 0, minus = 0;
                for (int i : list) {
                    const QuadCurve& c = curves[static_cast<std::size_t>(i)];
                    auto a = [vertical](Vec2 q) { return vertical ? q.y : q.x; };
                    plus += std::max({a(c.p0), a(c.p1), a(c.p2)}) >= lo;
                    minus += std::min({a(c.p0), a(c.p1), a(c.p2)}) <= hi;
                }
                reverse = minus < plus;
            };
            ahead(hLists[static_cast<std::size_t>(by)], false, std::max(box.lo.x, emBox.lo.x),
                  std::min(box.hi.x, emBox.hi.x), cell.reverseH);
            ahead(vLists[static_cast<std::size_t>(bx)], true, std::max(box.lo.y, emBox.lo.y),
                  std::min(box.hi.y, emBox.hi.y), cell.reverseV);
        }
    return cells;
}

void encodeSlugCell(const SlugCell& c, uint16_t& r, uint16_t& g) {
    int code = c.mixed || std::abs(c.winding) >= 8191 ? kSlugCellMixed : c.winding + 8192;
    r = static_cast<uint16_t>((c.reverseH ? 1 : 0) | (c.reverseV ? 2 : 0) | (code << 2));
    // Rounded down, so the shader never believes a curve farther than it is.
    float clear = static_cast<float>(c.mixed ? 0.0 : c.clearanceEm);
    uint16_t h = halfFromFloat(clear);
    if (floatFromHalf(h) > clear && h > 0) --h;
    g = h;
}

}  // namespace gs
