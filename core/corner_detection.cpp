#include "corner_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

namespace {

// Points closer than this (em) are the same point: far below a font unit (1/16384 em at most).
constexpr double kSamePointEm = 1e-9;
// Rounding, in units of the last place, that a tangent's two points may carry from the loader
// (font units / unitsPerEm, implied midpoints, cubic splits): a few operations of one ulp each.
constexpr double kTangentUlps = 16.0;

bool distinct(Vec2 a, Vec2 b) { return glm::length(a - b) > kSamePointEm; }

bool degenerate(const QuadCurve& c) { return !distinct(c.p0, c.p1) && !distinct(c.p1, c.p2); }

// The tangent at a joint as the two points it is taken from, pointing into the joint.
struct Tangent {
    Vec2 from, to;
    Vec2 unit() const { return glm::normalize(to - from); }
    // How far rounding of the two points can turn it, radians: their error over its length.
    double noiseRad() const {
        double magnitude = glm::length(from) + glm::length(to);
        return kTangentUlps * std::numeric_limits<double>::epsilon() * magnitude / glm::length(to - from);
    }
};

// Tangent of c arriving at p2, pointing into the joint; p1 = p2 falls back to p0.
Tangent arrivingTangent(const QuadCurve& c) { return {distinct(c.p2, c.p1) ? c.p1 : c.p0, c.p2}; }

// Tangent of c leaving p0, pointing back into the joint; p1 = p0 falls back to p2.
Tangent leavingTangentIntoJoint(const QuadCurve& c) { return {distinct(c.p0, c.p1) ? c.p1 : c.p2, c.p0}; }

}  // namespace

std::vector<Corner> detectCorners(const Outline& outline, double thetaMaxDeg) {
    std::vector<Corner> corners;
    const double thetaMax = thetaMaxDeg * M_PI / 180.0;
    for (std::size_t ci = 0; ci < outline.contours.size(); ++ci) {
        const auto& curves = outline.contours[ci].curves;
        std::vector<int> live;  // indices of curves with a length
        for (std::size_t i = 0; i < curves.size(); ++i)
            if (!degenerate(curves[i])) live.push_back(static_cast<int>(i));
        if (live.size() < 2) continue;
        for (std::size_t k = 0; k < live.size(); ++k) {
            const QuadCurve& prev = curves[live[k]];
            const QuadCurve& next = curves[live[(k + 1) % live.size()]];
            Tangent tin = arrivingTangent(prev), tout = leavingTangentIntoJoint(next);
            Vec2 a = tin.unit(), b = tout.unit();
            // Eq. 5.1, dot(a, b) > cos θmax, as the equivalent angle < θmax: the angle from atan2
            // is exact near 180°, where the dot cannot tell a kink of 1e-8 rad from none (its
            // rounding alone is 1e-16, acos(−1 + 1e-16) = 179.999999°).
            double dot = glm::dot(a, b);
            double angle = std::atan2(std::abs(a.x * b.y - a.y * b.x), dot);
            if (!(angle < thetaMax)) continue;
            // Eq. 5.1 is a property of the outline, not of its rounding: a joint whose kink (180° −
            // angle) is within what rounding can do to the two tangents is smooth — TrueType's
            // implied on-curve points and our cubic splits are smooth by construction. Only a
            // threshold within ~1e-12° of 180° reaches this test; thesis 5.1 leaves joints that
            // close to 180° to the SDF anyway.
            if (M_PI - angle <= tin.noiseRad() + tout.noiseRad()) continue;
            Corner c;
            c.position = next.p0;
            c.intoFromPrev = a;
            c.intoFromNext = b;
            c.angleDeg = angle * 180.0 / M_PI;
            // Direction of travel a in, −b out; a left turn is convex for a CCW (inside-left) contour.
            Vec2 out = -b;
            c.convex = a.x * out.y - a.y * out.x > 0.0;
            c.contour = static_cast<int>(ci);
            c.curve = live[(k + 1) % live.size()];
            corners.push_back(c);
        }
    }
    return corners;
}

}  // namespace gs
