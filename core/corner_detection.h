// Corners of an outline (thesis 5.1, eq. 5.1): joints of consecutive curves whose tangents
// meet at an angle below a threshold. Pure geometry in em units; it builds no regions
// (hybrid_regions does) and knows nothing of SDFs or GL.
#pragma once
#include <vector>

#include "outline.h"

namespace gs {

struct Corner {
    Vec2 position;      // em, the shared point p2 = p0′
    Vec2 intoFromPrev;  // unit (p2 − p1)/|p2 − p1| of the incoming curve: points into the joint
    Vec2 intoFromNext;  // unit (p0′ − p1′)/|p0′ − p1′| of the outgoing curve: points into the joint
    double angleDeg;    // angle between the two arms, 0 (a spike) … 180 (smooth)
    bool convex;        // the contour turns left here (inside of a CCW outer contour)
    int contour;        // index of the contour
    int curve;          // index of the outgoing curve C′ in that contour
};

/// The arm directions leaving the corner along the two curves (unit): −intoFromPrev, −intoFromNext.
inline Vec2 armPrev(const Corner& c) { return -c.intoFromPrev; }
inline Vec2 armNext(const Corner& c) { return -c.intoFromNext; }

/// Every joint where dot(intoFromPrev, intoFromNext) > cos(thetaMaxDeg) (eq. 5.1, both unit
/// vectors pointing into the joint, so a smooth joint has 180°). A control point equal to the
/// joint takes the tangent from the next distinct point; zero-length curves are skipped.
/// thetaMaxDeg in [0, 180]; 180 reports every joint that is not smooth, a joint whose kink is
/// within the rounding of its two tangents (e.g. an implied on-curve point) counting as smooth.
std::vector<Corner> detectCorners(const Outline& outline, double thetaMaxDeg);

}  // namespace gs
