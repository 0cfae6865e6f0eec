// Single-channel signed distance fields (thesis 3.1, 3.3): true distance to the nearest
// quadratic (roots of the cubic plus end points) of the glyph's visible edge — the boundary of
// its filled region (overlap_removal), so a contour buried in another's ink is no edge — and the
// sign from the nonzero winding number. It does not pack atlases (glyph_atlas does).
#pragma once
#include "distance_field.h"
#include "settings.h"

namespace gs {


/// Exact signed distance in em from p to the outline's filled region (inside positive).
double signedDistance(const Outline& outline, Vec2 p);

/// Distance in em from each texel centre of `grid` to the nearest curve of `boundary`, clamped
/// at `clampEm` (each curve visits only the texels within that of its bounds); row v = 0 first.
std::vector<double> boundaryDistances(const std::vector<std::vector<QuadCurve>>& boundary, const FieldGrid& grid,
                                      double clampEm);

/// The 8-bit SDF of one glyph.
DistanceField generateSdf(const Outline& outline, const SdfSettings& settings);

/// Sign of every texel centre of `grid` from the nonzero winding number (+1 inside, −1 outside),
/// by one scanline per texel row; shared with the MSDF generator.
std::vector<int8_t> insideMask(const Outline& outline, const FieldGrid& grid);

}  // namespace gs
