// Where two quadratics meet, for overlap removal: their common points as parameter pairs, by
// subdivision down to segments (collinear segments by their ends) polished by Newton's method,
// each point once. It splits no curve and classifies no fill (overlap_removal does).
#pragma once
#include <array>
#include <vector>

#include "outline.h"

namespace gs {

// Points this close are one point: far below any pixel (2·10⁻⁶ px at 2,000 px per em) and far
// above double round-off at the ±64 em outlines allow.
constexpr double kSnapEm = 1e-9;

struct CurveHit {
    double t, s;  // on the first and the second curve of the pair
};

/// The triangle of a curve's control points, as a box: the curve lies inside.
Box controlHull(const QuadCurve& c);
/// Boxes within `eps` em of each other.
bool hullsMeet(const Box& a, const Box& b, double eps);
/// A straight curve traversed one way: its control point on the chord, between the ends.
bool isStraightOneWay(const QuadCurve& c);

/// The points where `a` and `b` meet (crossing, touching, at an end), hits within kSnapEm on both
/// curves counted once; false where they run together over a length (partly coincident curved
/// pieces), which subdivision cannot separate. Curves equal as a whole are the caller's case.
bool findCurveHits(const QuadCurve& a, const QuadCurve& b, std::vector<CurveHit>& hits);

/// Two curves of a contour that meet at their joint j, with their other control points a and b:
/// true where a line through j has a's control triangle on one side and b's on the other,
/// touching it only in opposite directions, so that the curves share j alone. Most pairs whose
/// hulls meet are such neighbours; this spares them the subdivision.
bool onlyTheJoint(Vec2 j, std::array<Vec2, 2> a, std::array<Vec2, 2> b);

}  // namespace gs
