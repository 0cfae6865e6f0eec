#include "outline.h"

#include <algorithm>
#include <cmath>

#include "curve_math.h"

namespace gs {

bool QuadCurve::isLine() const {
    Vec2 d = p2 - p0;
    Vec2 e = p1 - p0;
    double cross = d.x * e.y - d.y * e.x;
    double len2 = glm::dot(d, d);
    return std::abs(cross) <= 1e-12 * std::max(len2, 1e-300) + 1e-24;
}

void Box::add(Vec2 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
}

void Box::add(const Box& b) {
    if (b.empty()) return;
    add(b.lo);
    add(b.hi);
}

Vec2 CubicCurve::eval(double t) const {
    double s = 1.0 - t;
    return s * s * s * p0 + 3.0 * s * s * t * p1 + 3.0 * s * t * t * p2 + t * t * t * p3;
}

std::size_t Outline::curveCount() const {
    std::size_t n = 0;
    for (const auto& c : contours) n += c.curves.size();
    return n;
}

std::size_t Outline::cubicCount() const {
    std::size_t n = 0;
    for (const auto& c : cubicContours) n += c.curves.size();
    return n;
}

Box curveBounds(const QuadCurve& c) {
    Box b;
    b.add(c.p0);
    b.add(c.p2);
    for (int axis = 0; axis < 2; ++axis) {
        double a = c.p0[axis] - 2.0 * c.p1[axis] + c.p2[axis];
        if (std::abs(a) > 1e-300) {
            double t = (c.p0[axis] - c.p1[axis]) / a;
            if (t > 0.0 && t < 1.0) b.add(c.eval(t));
        }
    }
    return b;
}

Box Outline::bounds() const {
    Box b;
    for (const auto& contour : contours)
        for (const auto& c : contour.curves) b.add(curveBounds(c));
    return b;
}

namespace {

// Finiteness and extent of one control point of contour `ci`; "" when it is fine.
std::string pointProblem(const std::string& where, std::size_t ci, Vec2 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return where + ": contour " + std::to_string(ci) + " has a non-finite point.";
    if (std::abs(p.x) > kMaxOutlineEm || std::abs(p.y) > kMaxOutlineEm)
        return where + ": contour " + std::to_string(ci) + " reaches " +
               std::to_string(static_cast<long long>(std::max(std::abs(p.x), std::abs(p.y)))) +
               " em from the origin; glyphs must stay within ±" + std::to_string(static_cast<int>(kMaxOutlineEm)) +
               " em.";
    return {};
}

}  // namespace

Result<void> Outline::validate(const std::string& where) const {
    for (std::size_t ci = 0; ci < contours.size(); ++ci) {
        const auto& curves = contours[ci].curves;
        if (curves.empty()) return makeError(where + ": contour " + std::to_string(ci) + " is empty.");
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const QuadCurve& c = curves[i];
            for (Vec2 p : {c.p0, c.p1, c.p2})
                if (auto problem = pointProblem(where, ci, p); !problem.empty()) return makeError(problem);
            const QuadCurve& next = curves[(i + 1) % curves.size()];
            if (glm::length(c.p2 - next.p0) > 1e-9)
                return makeError(where + ": contour " + std::to_string(ci) + " is not closed.");
        }
    }
    for (std::size_t ci = 0; ci < cubicContours.size(); ++ci) {
        const auto& curves = cubicContours[ci].curves;
        if (curves.empty()) return makeError(where + ": cubic contour " + std::to_string(ci) + " is empty.");
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const CubicCurve& c = curves[i];
            for (Vec2 p : {c.p0, c.p1, c.p2, c.p3})
                if (auto problem = pointProblem(where, ci, p); !problem.empty()) return makeError(problem);
            if (glm::length(c.p3 - curves[(i + 1) % curves.size()].p0) > 1e-9)
                return makeError(where + ": cubic contour " + std::to_string(ci) + " is not closed.");
        }
    }
    return {};
}

double Outline::signedArea() const {
    // Green's theorem on each quadratic: ∮ x dy − y dx / 2, exact for quadratics.
    double area = 0.0;
    for (const auto& contour : contours)
        for (const auto& c : contour.curves) {
            const Vec2 &a = c.p0, &b = c.p1, &d = c.p2;
            auto cr = [](Vec2 u, Vec2 v) { return u.x * v.y - u.y * v.x; };
            area += (2.0 * cr(a, b) + 2.0 * cr(b, d) + cr(a, d)) / 3.0;
        }
    return 0.5 * area;
}

void Outline::reverse() {
    for (auto& contour : contours) {
        std::reverse(contour.curves.begin(), contour.curves.end());
        for (auto& c : contour.curves) std::swap(c.p0, c.p2);
    }
    for (auto& contour : cubicContours) {
        std::reverse(contour.curves.begin(), contour.curves.end());
        for (auto& c : contour.curves) {
            std::swap(c.p0, c.p3);
            std::swap(c.p1, c.p2);
        }
    }
}

int windingNumber(const Outline& outline, Vec2 p) {
    int w = 0;
    for (const auto& contour : outline.contours)
        for (const auto& c : contour.curves) w += crossingWinding(c, p);
    return w;
}

}  // namespace gs
