// Slug's `exact` anti-aliasing on the CPU, in double: the area of a pixel's footprint inside the
// outline, integrated in closed form from the quadratics. The same maths as the shader
// (shaders/slug_exact.glsl, where each step is derived, and which adds exact shortcuts for
// straight and y-monotone curves); here for the error-driven hybrid's model of Slug and for
// tests. It walks no bands and draws nothing.
#pragma once
#include <vector>

#include "outline.h"

namespace gs {

/// One slab of a pixel's footprint in the exact mode's frame (rays along +x, the footprint centred
/// at the origin): between heights y0 < y1 its chord runs from x = mL·y + kL to x = mR·y + kR.
struct ExactSlab {
    double y0 = 0, y1 = 0;
    double mL = 0, kL = 0, mR = 0, kR = 0;
};

/// A pixel's footprint, the parallelogram ±a ± b, cut at its vertices' heights into up to three
/// slabs (one where an edge is horizontal, as in an upright view).
struct ExactFootprint {
    ExactSlab slabs[3];
    int count = 0;
    double area = 0;  // frame units²; 0 for a degenerate footprint (no slabs)
    double left = 0;  // its smallest x: a curve wholly left of it adds nothing (the early exit)
};

/// The footprint with half edges `a` and `b` (half the pixel's steps along the screen's x and y,
/// in frame units), centred at the origin.
ExactFootprint exactFootprint(Vec2 a, Vec2 b);

/// ∫ clamp(x − L(y), 0, R(y) − L(y)) dy along `c` (frame units) over its part inside the slab's
/// heights, signed by the curve's direction: its share of ∫∫ winding over the slab.
double exactSlabArea(const QuadCurve& c, const ExactSlab& s);

/// ∫∫ winding (ray towards +x) over the footprint of the pixel centred at em point `centreEm`
/// whose screen steps are `dx`, `dy` em, divided by the footprint's area: the mean winding
/// number. `curves` in em, closed contours; 0 for a degenerate footprint.
double exactMeanWinding(const std::vector<QuadCurve>& curves, Vec2 centreEm, Vec2 dx, Vec2 dy);

/// Coverage from a mean winding number: nonzero min(|w|, 1); even-odd the distance of |w| to the
/// nearest even number (exact where the pixel holds two neighbouring winding numbers only).
double exactFill(double meanWinding, bool evenOdd);

}  // namespace gs
