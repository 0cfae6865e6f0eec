// Where the SDF/Slug hybrids of thesis chapter 5 draw with Slug, as plain em-space geometry:
// stencil corner triangles merged into convex hulls (5.2), corner tiles merged by largest
// rectangles (5.3), and the distance-to-seeds selector field of combined shading (5.4).
// It measures no error (hybrid_regions_error does) and touches no GL.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "corner_detection.h"
#include "distance_field.h"
#include "settings.h"

namespace gs {

// [SECTION] Stencil (5.2)

using Polygon = std::vector<Vec2>;  // convex, counter-clockwise, no repeated points
using Triangle = std::array<Vec2, 3>;

/// The isosceles corner triangle: apex at the corner, legs of `sideEm` along the two arms,
/// then scaled about its incentre so that every edge moves out by `marginEm` (anti-aliasing).
/// Its angle is the corner's clamped to [20°, 170°] (about the bisector), so it stays bounded.
Triangle cornerTriangle(const Corner& corner, double sideEm, double marginEm);

/// Convex hull by Jarvis march (gift wrapping), counter-clockwise, collinear points dropped.
Polygon convexHull(const std::vector<Vec2>& points);

/// Whether the interiors of two convex polygons intersect (separating axes; touching is not).
bool convexOverlap(const Polygon& a, const Polygon& b);

/// Replaces any two overlapping polygons by their convex hull until none overlap.
std::vector<Polygon> mergeOverlapping(std::vector<Polygon> polygons);

/// Fan triangulation of a convex polygon (n − 2 triangles, counter-clockwise).
std::vector<Triangle> triangulateConvex(const Polygon& polygon);

/// Signed area (positive when counter-clockwise).
double polygonArea(const Polygon& polygon);

struct StencilRegions {
    std::vector<Polygon> polygons;    // merged, pairwise interior-disjoint
    std::vector<Triangle> triangles;  // their triangulation: the Slug primitives, em
};

/// Thesis 5.2 for one glyph: a triangle of side hybrid.side_texels SDF texels per corner, edges
/// pushed out by `marginTexels`, overlaps merged and triangulated.
StencilRegions buildStencilRegions(const std::vector<Corner>& corners, const HybridSettings& settings,
                                   double marginTexels);

// [SECTION] Tiles (5.3)

/// One merged tile: cells [col, col + cols) × [row, row + rows) of the grid.
struct TileRect {
    int col = 0, row = 0, cols = 0, rows = 0;
};

/// Thesis Listing 5.1: while the matrix has ones, take the largest all-ones rectangle, emit
/// it and clear it. `cells` is row-major, cols × rows, nonzero = marked.
std::vector<TileRect> mergeTiles(std::vector<uint8_t> cells, int cols, int rows);

struct TileRegions {
    Vec2 originEm{0.0};   // lower-left corner of cell (0, 0)
    Vec2 extentEm{0.0};   // the covered box's size; the last row and column are clipped to it
    double cellEm = 0;    // side of a grid cell
    int cols = 0, rows = 0;
    std::vector<uint8_t> slugCell;     // row-major, 1 = corner tile (Slug)
    std::vector<TileRect> slugTiles;   // merged corner tiles
    std::vector<TileRect> sdfTiles;    // merged remaining tiles
    /// The em box of a merged tile, clipped to the covered box.
    Box box(const TileRect& t) const;
};

/// Thesis 5.3 for the box [loEm, hiEm] (the glyph's SDF quad): cell = max(min_tile_px at
/// `sizePx`, one SDF texel); a cell is a corner tile when it meets the axis-aligned square of
/// side corner_square_texels centred on a corner.
TileRegions buildTileRegions(Vec2 loEm, Vec2 hiEm, const std::vector<Corner>& corners, const HybridSettings& settings,
                             double sizePx);

/// The tiles of a per-pixel selector (combined shading's, or hybrid-error's masks), in cells of
/// `cellTexels` × `cellTexels` texels of `grid` (the last row and column clipped to it): a cell
/// is a selector tile when any of its texels has, in its 3 × 3 neighbourhood — all that a
/// bilinear sample inside the texel can read — a byte of any of `selectors` above 127.
/// Elsewhere the filtered selector stays at or below 127/255 < 1/2, so the plain SDF shader
/// draws those cells with the same pixels as the selecting shader. Both kinds merged as
/// Listing 5.1. At the grid's edge a sample reads the atlas padding, which must be at least one
/// texel of zeros.
TileRegions selectorTiles(const FieldGrid& grid, const std::vector<std::vector<uint8_t>>& selectors,
                          int cellTexels = 1);

// [SECTION] Selector field (5.4)

/// Texels of the selector past which the encoding clamps, beyond the radius (8-bit range).
constexpr double kSelectorRangeTexels = 4.0;

/// One byte per texel of `grid`: 0.5 + (radius − d) / (2 · range), d the distance in texels
/// from the texel centre to the nearest seed (em points). The shader draws with Slug where the
/// bilinearly filtered value exceeds 0.5, i.e. within `radiusTexels` of a seed.
std::vector<uint8_t> seedSelector(const FieldGrid& grid, const std::vector<Vec2>& seedsEm, double radiusTexels);

/// Combined shading's selector: the corner positions as seeds, radius corner_radius_texels.
std::vector<uint8_t> cornerSelector(const FieldGrid& grid, const std::vector<Corner>& corners, double radiusTexels);

}  // namespace gs
