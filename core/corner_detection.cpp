#include "corner_detection.h"

#include <algorithm>
#include <cmath>

namespace gs {

namespace {

// Points closer than this (em) are the same point: far below a font unit (1/16384 em at most).
constexpr double kSamePointEm = 1e-9;

bool distinct(Vec2 a, Vec2 b) { return glm::length(a - b) > kSamePointEm; }

bool degenerate(const QuadCurve& c) { return !distinct(c.p0, c.p1) && !distinct(c.p1, c.p2); }

// Unit tangent of c arriving at p2, pointing into the joint; p1 = p2 falls back to p0.
Vec2 arrivingTangent(const QuadCurve& c) {
    Vec2 from = distinct(c.p2, c.p1) ? c.p1 : c.p0;
    return glm::normalize(c.p2 - from);
}

// Unit tangent of c leaving p0, pointing back into the joint; p1 = p0 falls back to p2.
Vec2 leavingTangentIntoJoint(const QuadCurve& c) {
    Vec2 to = distinct(c.p0, c.p1) ? c.p1 : c.p2;
    return glm::normalize(c.p0 - to);
}

}  // namespace

std::vector<Corner> detectCorners(const Outline& outline, double thetaMaxDeg) {
    std::vector<Corner> corners;
    const double cosMax = std::cos(thetaMaxDeg * M_PI / 180.0);
    for (std::size_t ci = 0; ci < outline.contours.size(); ++ci) {
        const auto& curves = outline.contours[ci].curves;
        std::vector<int> live;  // indices of curves with a length
        for (std::size_t i = 0; i < curves.size(); ++i)
            if (!degenerate(curves[i])) live.push_back(static_cast<int>(i));
        if (live.size() < 2) continue;
        for (std::size_t k = 0; k < live.size(); ++k) {
            const QuadCurve& prev = curves[live[k]];
            const QuadCurve& next = curves[live[(k + 1) % live.size()]];
            Vec2 a = arrivingTangent(prev), b = leavingTangentIntoJoint(next);
            double dot = glm::dot(a, b);
            if (!(dot > cosMax)) continue;  // eq. 5.1
            Corner c;
            c.position = next.p0;
            c.intoFromPrev = a;
            c.intoFromNext = b;
            c.angleDeg = std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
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
