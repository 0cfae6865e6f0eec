// Shared helpers for the tests: fonts under fonts/, synthetic outlines, image metrics.
#pragma once
#include <cmath>
#include <memory>
#include <string>

#include "font_loader.h"
#include "outline.h"

namespace gs::test {

inline std::string fontPath(const std::string& name) { return std::string(GS_SOURCE_DIR) + "/fonts/" + name; }

inline std::shared_ptr<Font> loadFont(const std::string& name) {
    auto f = Font::load(fontPath(name));
    if (!f.ok()) return nullptr;
    return f.value();
}

inline QuadCurve line(Vec2 a, Vec2 b) { return {a, 0.5 * (a + b), b}; }

/// A counter-clockwise polygon (y up) as an outline of line curves.
inline Contour polygon(std::initializer_list<Vec2> pts) {
    Contour c;
    std::vector<Vec2> v(pts);
    for (std::size_t i = 0; i < v.size(); ++i) c.curves.push_back(line(v[i], v[(i + 1) % v.size()]));
    return c;
}

inline Outline square(double x0, double y0, double side) {
    Outline o;
    o.contours.push_back(polygon({{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}}));
    return o;
}

/// A circle of 8 quadratic arcs (each within ~1e-3 of the true circle for r = 1).
inline Outline circle(Vec2 c, double r) {
    Outline o;
    Contour k;
    const int n = 8;
    for (int i = 0; i < n; ++i) {
        double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n, am = 0.5 * (a0 + a1);
        double rc = r / std::cos(M_PI / n);
        k.curves.push_back({c + r * Vec2(std::cos(a0), std::sin(a0)), c + rc * Vec2(std::cos(am), std::sin(am)),
                            c + r * Vec2(std::cos(a1), std::sin(a1))});
    }
    o.contours.push_back(k);
    return o;
}

}  // namespace gs::test
