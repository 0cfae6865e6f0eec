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
    for (std::size_t k = 0; k < std::max(contours.size(), cubicContours.size()); ++k) reverseContour(k);
}

void Outline::reverseContour(std::size_t k) {
    if (k < contours.size()) {
        auto& curves = contours[k].curves;
        std::reverse(curves.begin(), curves.end());
        for (auto& c : curves) std::swap(c.p0, c.p2);
    }
    if (k < cubicContours.size()) {
        auto& curves = cubicContours[k].curves;
        std::reverse(curves.begin(), curves.end());
        for (auto& c : curves) {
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

namespace {

constexpr double kMinCurveEm = 1e-9;  // far below a pixel at any size the tool draws

double polygonLength(const QuadCurve& c) { return glm::length(c.p1 - c.p0) + glm::length(c.p2 - c.p1); }

// Appends what `c` is: nothing (too short), one segment, two (straight out and back) or c itself.
void splitDegenerate(const QuadCurve& c, std::vector<QuadCurve>& out) {
    if (polygonLength(c) <= kMinCurveEm) return;
    Vec2 d = c.p2 - c.p0, e = c.p1 - c.p0;
    if (std::abs(d.x * e.y - d.y * e.x) > 1e-9 * glm::length(e) * glm::length(d)) {
        out.push_back(c);
        return;
    }
    // Straight: the parameter where it turns, if it does, from the control point's position
    // along the line (b) and the end's (cEnd): the derivative's root 2(1 − t)b + 2t(cEnd − b) = 0.
    double len = glm::length(d) > 0.0 ? glm::length(d) : glm::length(e);
    Vec2 u = glm::length(d) > 0.0 ? d / len : e / len;
    double b = glm::dot(e, u), cEnd = glm::dot(d, u), den = -2.0 * b + cEnd;
    double tTurn = std::abs(den) > 0.0 ? -b / den : 0.5;
    if (tTurn > 1e-9 && tTurn < 1.0 - 1e-9 && glm::dot(e, c.p2 - c.p1) < 0.0) {
        Vec2 turn = c.eval(tTurn);
        out.push_back({c.p0, 0.5 * (c.p0 + turn), turn});
        out.push_back({turn, 0.5 * (turn + c.p2), c.p2});
    } else {
        out.push_back({c.p0, 0.5 * (c.p0 + c.p2), c.p2});
    }
}

bool sameCurve(const QuadCurve& a, const QuadCurve& b) { return a.p0 == b.p0 && a.p1 == b.p1 && a.p2 == b.p2; }

}  // namespace

bool removeDegenerateCurves(Outline& outline) {
    bool changed = false;
    std::vector<Contour> kept;
    for (const auto& contour : outline.contours) {
        std::vector<QuadCurve> curves;
        for (const auto& c : contour.curves) splitDegenerate(c, curves);
        // A split's halves may themselves be too short.
        std::erase_if(curves, [](const QuadCurve& c) { return polygonLength(c) <= kMinCurveEm; });
        for (std::size_t i = 0; i < curves.size(); ++i) curves[i].p0 = curves[(i + curves.size() - 1) % curves.size()].p2;
        changed = changed || curves.size() != contour.curves.size() ||
                  !std::equal(curves.begin(), curves.end(), contour.curves.begin(), sameCurve);
        if (!curves.empty()) kept.push_back({std::move(curves)});
    }
    if (changed) outline.contours = std::move(kept);
    return changed;
}

}  // namespace gs
