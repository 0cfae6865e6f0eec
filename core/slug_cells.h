// Slug's per-cell shortcuts (ours, beyond thesis 4.2): for each cell of a glyph's band grid
// (vertical band × horizontal band), whether any curve meets it, the winding number inside when
// none does, how far the nearest curve is, and which ray direction crosses fewer curves.
// A pixel whose ray footprint stays within a curve-free cell has exactly the cell's coverage,
// so the shader skips the curve loops there. No GL; slug_bands places these texels.
#pragma once
#include <cstdint>
#include <vector>

#include "outline.h"

namespace gs {

struct SlugCell {
    bool mixed = true;         // a curve (conservatively: a piece's bounds) meets the cell
    int winding = 0;           // not mixed: the winding number everywhere in the cell
    double clearanceEm = 0;    // not mixed: lower bound of the distance to the nearest curve, em
    bool reverseH = false;     // rays towards −x cross fewer of the horizontal band's curves
    bool reverseV = false;     // rays towards −y cross fewer of the vertical band's curves
};

/// Band geometry of one axis: band b is floor(em · scale + offset) = b, the end bands unbounded.
struct SlugAxisBands {
    int count = 1;
    float scale = 1, offset = 0;
    double lo(int b) const;  // −infinity for b = 0
    double hi(int b) const;  // +infinity for the last band
};

/// Cells of quantised closed `curves` over `emBox`: row-major, horizontal band index major
/// (cell (bx, by) at by · x.count + bx). `hLists[by]` / `vLists[bx]` are the bands' curve
/// indices (slug_bands), for the winding number and the direction choice.
std::vector<SlugCell> buildSlugCells(const std::vector<QuadCurve>& curves, const Box& emBox, const SlugAxisBands& x,
                                     const SlugAxisBands& y, const std::vector<std::vector<int>>& hLists,
                                     const std::vector<std::vector<int>>& vLists);

/// The cell as an RG16UI texel: R = reverseH | reverseV << 1 | code << 2 with code = winding +
/// 8192 (|winding| < 8192) or kSlugCellMixed; G = the clearance as a half float, rounded down.
constexpr uint16_t kSlugCellMixed = 0x3FFF;
void encodeSlugCell(const SlugCell& c, uint16_t& r, uint16_t& g);

}  // namespace gs
