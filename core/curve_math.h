// Curve maths on the outline model: polynomial roots, point–curve distance, ray crossings,
// cubic-to-quadratic splitting and flattening. Pure functions, double precision, no state.
#pragma once
#include <array>
#include <vector>

#include "outline.h"

namespace gs {

/// Real roots of a·t² + b·t + c = 0 (degenerate a handled as linear); returns the count.
int solveQuadratic(double a, double b, double c, std::array<double, 2>& roots);
/// Real roots of a·t³ + b·t² + c·t + d = 0 (falls back to quadratic when a is tiny); the count.
int solveCubic(double a, double b, double c, double d, std::array<double, 3>& roots);

struct CurveDistance {
    double distance;  // Euclidean, in the curve's units
    double t;         // parameter of the nearest point, in [0, 1]
};
/// Nearest point of a quadratic to p: roots of d/dt |C(t) − p|² (thesis 3.1) plus end points.
CurveDistance distanceToCurve(const QuadCurve& c, Vec2 p);

/// Signed crossings of the ray from p towards +x with the curve: +1 when the curve crosses
/// upwards, −1 downwards, half-open in y so a shared end point counts once.
int crossingWinding(const QuadCurve& c, Vec2 p);

/// Where the y-monotone curve c (c.p0.y ≠ c.p2.y) meets the line at height y, for y in its
/// y range: x at the root of C_y(t) = y nearest to [0, 1], clamped to it; at the chord's
/// parameter when rounding leaves the quadratic without a root.
double monotoneCrossingX(const QuadCurve& c, double y);

/// Whether the y-monotone curve c crosses the line at height y, counted on [ymin, ymax) so an end
/// point two curves share counts once: +1 rising, −1 falling, 0 not (or c horizontal).
int monotoneCrossingDir(const QuadCurve& c, double y);

/// Splits curve c into y-monotone pieces (1 or 2), by parameter.
int splitYMonotone(const QuadCurve& c, std::array<QuadCurve, 2>& pieces);

/// Part of c between parameters t0 and t1, itself a quadratic.
QuadCurve subCurve(const QuadCurve& c, double t0, double t1);

/// Appends quadratics approximating the cubic within `tolerance` (same units), splitting
/// adaptively; returns the largest distance from the cubic to them, measured (the nearest point
/// of its quadratic for 31 points along each piece), which is at most `tolerance`.
double cubicToQuadratics(const CubicCurve& c, double tolerance, std::vector<QuadCurve>& out);

/// Appends the points of a polyline within `tolerance` of c (excluding c.p0).
void flattenCurve(const QuadCurve& c, double tolerance, std::vector<Vec2>& out);
/// The same for a cubic, with steps that follow its curvature.
void flattenCurve(const CubicCurve& c, double tolerance, std::vector<Vec2>& out);

}  // namespace gs
