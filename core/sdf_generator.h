// Single-channel signed distance fields (thesis 3.1, 3.3): true distance to the nearest
// quadratic (roots of the cubic plus end points), sign from the winding number of the whole
// outline so overlapping contours are right. It does not pack atlases (glyph_atlas does).
#pragma once
#include "distance_field.h"
#include "settings.h"

namespace gs {


/// Exact signed distance in em from p to the outline (inside positive).
double signedDistance(const Outline& outline, Vec2 p);

/// The 8-bit SDF of one glyph.
DistanceField generateSdf(const Outline& outline, const SdfSettings& settings);

/// Sign of every texel centre of `grid` from the nonzero winding number (+1 inside, −1 outside),
/// by one scanline per texel row; shared with the MSDF generator.
std::vector<int8_t> insideMask(const Outline& outline, const FieldGrid& grid);

}  // namespace gs
