// The outline model shared by every generator: closed contours of quadratic Béziers
// in em units, y up (font design space divided by units per em), and beside them a CFF font's
// own cubics, which only the exact reference draws. No I/O, no GL.
#pragma once
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <limits>
#include <string>
#include <vector>

#include "result.h"

namespace gs {

using Vec2 = glm::dvec2;

/// A quadratic Bézier p0 → p2 with control point p1 (a line has p1 at the midpoint).
struct QuadCurve {
    Vec2 p0, p1, p2;
    Vec2 eval(double t) const {
        double s = 1.0 - t;
        return s * s * p0 + 2.0 * s * t * p1 + t * t * p2;
    }
    /// Derivative C'(t) = (2t − 2)p0 + 2(1 − 2t)p1 + 2t·p2 (thesis eq. 4.3, corrected).
    Vec2 derivative(double t) const { return (2.0 * t - 2.0) * p0 + 2.0 * (1.0 - 2.0 * t) * p1 + 2.0 * t * p2; }
    bool isLine() const;
};

/// A cubic Bézier p0 → p3 with control points p1, p2:
/// C(t) = p0(1−t)³ + 3p1·t(1−t)² + 3p2·t²(1−t) + p3·t³ (thesis eq. 2.1, middle terms corrected).
struct CubicCurve {
    Vec2 p0, p1, p2, p3;
    Vec2 eval(double t) const;
};

struct Box {
    Vec2 lo{std::numeric_limits<double>::infinity()};
    Vec2 hi{-std::numeric_limits<double>::infinity()};
    bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y); }
    void add(Vec2 p);
    void add(const Box& b);
    Vec2 size() const { return hi - lo; }
};

/// One closed contour: curve i ends where curve i+1 begins, the last ends at the first's start.
struct Contour {
    std::vector<QuadCurve> curves;
};

/// One closed contour of a font's own curves: cubics, lines as cubics with controls at a third
/// and two thirds of the chord (so they flatten to one segment).
struct CubicContour {
    std::vector<CubicCurve> curves;
};

/// Outlines must stay within ±kMaxOutlineEm of the glyph origin (Outline::validate). Real fonts
/// stay within a few em; a glyph this large still fits a 16384-texel texture at 64 texels per em.
constexpr double kMaxOutlineEm = 64.0;

struct Outline {
    std::vector<Contour> contours;  // what every method draws
    /// The font's own curves where they are cubics (CFF/OpenType): the same contours, in the same
    /// order and orientation, of which `contours` is the approximation within
    /// font.cubic_tolerance_em. Empty where `contours` are the font's own curves (TrueType,
    /// synthetic shapes). The exact reference draws these, so it measures the approximation too.
    std::vector<CubicContour> cubicContours;
    /// Largest distance from a point of a cubic to its quadratics, em (0 without cubics).
    double cubicErrorEm = 0;

    bool empty() const { return contours.empty(); }
    std::size_t curveCount() const;   // quadratics
    std::size_t cubicCount() const;   // the font's cubics, lines included (0 without cubics)
    /// Exact bounds of the curves (extrema of each quadratic, not its control polygon).
    Box bounds() const;
    /// Checks closure, finiteness, the ±kMaxOutlineEm extent and non-emptiness of each contour
    /// (the cubic ones too); the message starts with `where` (font and glyph).
    Result<void> validate(const std::string& where) const;
    /// Signed area of the quadratics (positive = counter-clockwise in y-up space).
    double signedArea() const;
    /// Reverses every contour, the cubic ones too.
    void reverse();
    /// Reverses contour k, and cubic contour k where there is one.
    void reverseContour(std::size_t k);
};

/// Exact bounding box of one quadratic.
Box curveBounds(const QuadCurve& c);

/// Winding number of the outline around point p (ray towards +x, nonzero rule: inside when ≠ 0).
int windingNumber(const Outline& outline, Vec2 p);

/// Curves shorter than 1e-9 em (control polygon) carry no direction: removes them and closes the
/// gap; a straight curve becomes a segment with its control point at the chord's midpoint, two
/// where its control point lies beyond an end (it runs out and back: a cusp). Contours left
/// without curves go; the cubic contours are left as they are. True when anything changed.
bool removeDegenerateCurves(Outline& outline);

}  // namespace gs
