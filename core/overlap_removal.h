// Overlap removal: the boundary of the region an outline fills (nonzero or even-odd) as closed
// contours of quadratics, so that the winding number is 0 outside and 1 inside everywhere. The
// one implementation for every method that needs the filled region's edge: Slug's exact
// anti-aliasing, whose sum of areas counts a doubly covered region twice (overlapping contours, a
// contour repeated, one nested in another of the same direction), and the distance fields (SDF,
// MSDF, MTSDF, the hybrids' SDF), which must not measure to an edge buried in the ink. Curves are
// split where they cross, pieces with the same fill on both sides dropped, coincident pieces
// merged. Pure geometry in double; it does not quantise, colour edges or draw.
#pragma once
#include <vector>

#include "outline.h"

namespace gs {

struct OverlapOptions {
    bool evenOdd = false;   // the input's fill rule (nonzero otherwise)
    bool fillLeft = false;  // also where nothing overlaps, the filled side on the left (y up):
                            // a clockwise glyph comes back reversed (the distance fields' edges)
    bool clean = false;     // first drop curves under 1e-9 em and make straight curves segments
                            // (removeDegenerateCurves, outline.h): an edge needs a direction
};

struct OverlapRemoval {
    Outline outline;       // the filled region's boundary (filled side on the left), or the input
    bool changed = false;  // `outline` is not the input: curves split, dropped, merged, cleaned
                           // or contours reversed
    bool resolved = true;  // false: a pair of curves could not be separated (partly coincident
                           // curved pieces) or a budget ran out; `outline` is then the input
                           // (cleaned and, with fillLeft, each contour turned by its own fill)
    int crossings = 0;     // points where curves were split
};

/// The boundary of the region `outline` fills under `options`' rule. An outline without overlaps
/// comes back as it was (`changed` false), bit for bit, but for what fillLeft and clean ask; a
/// contour no other crosses keeps its curves and start, reversed where its fill is on the right.
OverlapRemoval removeOverlaps(const Outline& outline, const OverlapOptions& options);

/// The distance fields' edge: removeOverlaps under nonzero with fillLeft and clean, as contours.
std::vector<std::vector<QuadCurve>> filledBoundary(const Outline& outline);

}  // namespace gs
