// The visible edge of a glyph for the MSDF generator: the boundary of the outline's filled
// region (nonzero rule) as closed contours, so overlapping and self-intersecting contours
// give the distance to the glyph's real edge, not to a curve buried inside the ink.
// It does not colour edges (edge_coloring) or compute distances (msdf_generator).
#pragma once
#include <vector>

#include "outline.h"

namespace gs {

/// Splits the curves of `outline` where they cross or overlap, drops every piece that has the
/// same fill on both sides (inside other ink, or cancelled), orients the rest with the filled
/// side on the left (y up) and links them into closed contours. Curves shorter than 1e-9 em
/// are removed first. An outline without crossings comes back as it was, reoriented if needed.
std::vector<std::vector<QuadCurve>> filledBoundary(const Outline& outline);

}  // namespace gs
