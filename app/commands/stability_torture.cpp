#include "stability_torture.h"

#include <cmath>

namespace gs::cli {

namespace {

QuadCurve line(Vec2 a, Vec2 b) { return {a, 0.5 * (a + b), b}; }

/// A closed polygon of line curves, in the given order (counter-clockwise for an outer contour).
Contour polygon(const std::vector<Vec2>& v) {
    Contour c;
    for (std::size_t i = 0; i < v.size(); ++i) c.curves.push_back(line(v[i], v[(i + 1) % v.size()]));
    return c;
}

Contour rect(double x0, double y0, double x1, double y1) { return polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}); }

Outline hairStem() {
    // 0.005 em: 0.08 px at 16 px per em, 0.24 px at 48; off the pixel grid on purpose.
    Outline o;
    o.contours.push_back(rect(0.2137, 0.0, 0.2187, 0.7));
    return o;
}

Outline thinStem() {
    Outline o;
    o.contours.push_back(rect(0.2137, 0.0, 0.2337, 0.7));  // 0.02 em: 0.32 px / 0.96 px
    return o;
}

Outline spikes() {
    // Apex angle 1°: half-width at the base = length · tan(0.5°). One horizontal, one vertical,
    // so both ray directions of a winding-number method meet a spike along their axis.
    Outline o;
    double t = std::tan(0.5 * M_PI / 180.0);
    double hw = 0.8 * t;
    o.contours.push_back(polygon({{0.05, 0.55 - hw}, {0.85, 0.55}, {0.05, 0.55 + hw}}));
    double vw = 0.5 * t;
    o.contours.push_back(polygon({{0.45 - vw, -0.05}, {0.45 + vw, -0.05}, {0.45, 0.45}}));
    return o;
}

Outline overlapping() {
    // Two overlapping squares, a square nested inside one (winding 2) and an exact duplicate of
    // the second square (coincident contours): nonzero fills the union.
    Outline o;
    o.contours.push_back(rect(0.1, 0.1, 0.5, 0.5));
    o.contours.push_back(rect(0.3, 0.3, 0.7, 0.7));
    o.contours.push_back(rect(0.15, 0.15, 0.25, 0.25));
    o.contours.push_back(rect(0.3, 0.3, 0.7, 0.7));
    return o;
}

Outline coincident() {
    // A square whose sides carry zero-length curves, a quadratic with p1 = p0 and one with p1 = p2,
    // and a separate contour that goes out and back along one curve (p2 = p0, zero area).
    Outline o;
    Vec2 a(0.1, 0.1), b(0.6, 0.1), c(0.6, 0.6), d(0.1, 0.6);
    Contour k;
    k.curves.push_back({a, a, a});
    k.curves.push_back({a, a, b});
    k.curves.push_back({b, c, c});
    k.curves.push_back(line(c, d));
    k.curves.push_back({d, d, d});
    k.curves.push_back(line(d, a));
    o.contours.push_back(k);
    Contour sliver;
    sliver.curves.push_back({Vec2(0.7, 0.1), Vec2(0.8, 0.5), Vec2(0.7, 0.1)});
    o.contours.push_back(sliver);
    return o;
}

Outline collinear() {
    // A triangle: the base split into three collinear lines of uneven length, the right side a
    // quadratic with p1 on the chord at 10 % (not the midpoint), the left side a quadratic with p1
    // on the chord's extension past p2, so the curve overshoots the corner and comes back.
    Outline o;
    Vec2 a(0.1, 0.1), b(0.7, 0.1), apex(0.4, 0.7);
    Contour k;
    k.curves.push_back(line(a, Vec2(0.13, 0.1)));
    k.curves.push_back(line(Vec2(0.13, 0.1), Vec2(0.52, 0.1)));
    k.curves.push_back(line(Vec2(0.52, 0.1), b));
    k.curves.push_back({b, b + 0.1 * (apex - b), apex});
    k.curves.push_back({apex, a + 0.3 * (a - apex), a});
    o.contours.push_back(k);
    return o;
}

Outline tangentRows() {
    // Everything on odd multiples of 1/32 em (pixel centres at 16 and 48 px per em, integer pen):
    // a rectangle's edges, an arch whose top (horizontal tangent, t = 0.5) lies on a row, and a
    // circle of eight quadratics whose extrema are curve endpoints on rows and columns.
    auto u = [](int k) { return k / 32.0; };
    Outline o;
    o.contours.push_back(rect(u(3), u(1), u(13), u(21)));
    Contour arch;
    // Peak y = (p0.y + p1.y) / 2 for p0.y = p2.y: p1.y = 2·21/32 − 1/32.
    arch.curves.push_back(line(Vec2(u(15), u(1)), Vec2(u(29), u(1))));
    arch.curves.push_back({Vec2(u(29), u(1)), Vec2(u(22), u(41)), Vec2(u(15), u(1))});
    o.contours.push_back(arch);
    Contour circle;
    Vec2 centre(u(39), u(11));
    double r = u(8);
    const int n = 8;
    for (int i = 0; i < n; ++i) {
        double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n, am = 0.5 * (a0 + a1);
        double rc = r / std::cos(M_PI / n);
        circle.curves.push_back({centre + r * Vec2(std::cos(a0), std::sin(a0)),
                                 centre + rc * Vec2(std::cos(am), std::sin(am)),
                                 centre + r * Vec2(std::cos(a1), std::sin(a1))});
    }
    o.contours.push_back(circle);
    return o;
}

struct CaseDef {
    const char* name;
    const char* description;
    Outline (*make)();
};

const std::vector<CaseDef>& caseDefs() {
    static const std::vector<CaseDef> defs = {
        {"hair-stem", "a vertical stem 0.005 em wide (0.08 px at 16 px/em)", hairStem},
        {"thin-stem", "a vertical stem 0.02 em wide (0.32 px at 16 px/em)", thinStem},
        {"spike-1deg", "two 1-degree spikes, one along x and one along y", spikes},
        {"overlap", "overlapping, nested and duplicated contours (nonzero union)", overlapping},
        {"coincident", "zero-length curves, p1 = p0, p1 = p2, and a zero-area out-and-back contour", coincident},
        {"collinear", "collinear split edges, an off-centre collinear control point and an overshooting one", collinear},
        {"tangent-rows", "edges, an arch top and circle extrema exactly on pixel-centre rows and columns", tangentRows},
    };
    return defs;
}

}  // namespace

const std::vector<double>& tortureSizesPx() {
    static const std::vector<double> sizes = {16, 48};
    return sizes;
}

std::shared_ptr<Font> tortureFont() {
    std::vector<Glyph> glyphs;
    std::vector<uint32_t> codepoints;
    uint32_t cp = 0xE000;  // private use: no real character is implied
    for (const auto& d : caseDefs()) {
        Glyph g;
        g.name = d.name;
        g.outline = d.make();
        g.advanceEm = g.outline.bounds().hi.x + 0.1;
        glyphs.push_back(std::move(g));
        codepoints.push_back(cp++);
    }
    return Font::synthetic("torture", std::move(glyphs), std::move(codepoints));
}

const std::vector<TortureCase>& tortureCases() {
    static const std::vector<TortureCase> cases = [] {
        std::vector<TortureCase> v;
        uint32_t index = 1;  // glyph 0 of a synthetic font is .notdef
        for (const auto& d : caseDefs()) v.push_back({d.name, d.description, index++});
        return v;
    }();
    return cases;
}

}  // namespace gs::cli
