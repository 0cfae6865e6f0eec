// Overlap removal: the boundary of the region an outline fills (nonzero or even-odd) as closed
// contours of quadratics, so that the winding number is 0 outside and 1 inside everywhere. For
// Slug's exact anti-aliasing, whose sum of areas counts a doubly covered region twice (overlapping
// contours, a contour repeated, one nested in another of the same direction). Curves are split
// where they cross, pieces with the same fill on both sides dropped, coincident pieces merged.
// Pure geometry in double; it does not quantise and draws nothing.
#pragma once
#include "outline.h"

namespace gs {

struct OverlapRemoval {
    Outline outline;       // the filled region's boundary (filled side on the left), or the input unchanged
    bool changed = false;  // curves were split, dropped or merged
    bool resolved = true;  // false: a pair of curves could not be separated (partly coincident
                           // curved pieces); `outline` is then the input
    int crossings = 0;     // points where curves were split
};

/// The boundary of the region `outline` fills under the nonzero (or even-odd) rule. An outline
/// without overlaps comes back unchanged (`changed` false), bit for bit.
OverlapRemoval removeOverlaps(const Outline& outline, bool evenOdd);

}  // namespace gs
