// Helpers shared by the Slug GPU tests (test_slug_gpu.cpp, test_slug_exact_gpu.cpp): a Slug
// renderer of given settings, one-glyph fonts, probe renders, the torture outlines and their
// grid of pen offsets, and the nested squares of the fill-rule tests.
#pragma once
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "curve_math.h"
#include "offscreen_render.h"
#include "reference_rasterizer.h"
#include "render_test_helpers.h"
#include "slug_renderer.h"
#include "test_helpers.h"

namespace gs::test::slug {

// [SECTION] renderers and renders

inline const char* aaName(SlugAa aa) {
    static const char* const names[] = {"avg", "ss", "wa", "exact"};
    return names[static_cast<int>(aa)];
}

inline std::unique_ptr<SlugRenderer> makeSlug(SlugAa aa, int precision = 16, bool evenOdd = false,
                                              bool plain = false, int bands = 16) {
    Settings s;
    s.slug.aa = aa;
    s.slug.precision = precision;
    s.slug.evenOdd = evenOdd;
    s.slug.hbands = s.slug.vbands = bands;
    auto r = SlugRenderer::create(s, plain);
    if (!r.ok()) {
        ADD_FAILURE() << r.error();
        return nullptr;
    }
    return std::unique_ptr<SlugRenderer>(static_cast<SlugRenderer*>(r.value().release()));
}

inline constexpr uint32_t kShape = 1;  // the glyph index of shapeFont's one glyph (0 is .notdef)

inline std::shared_ptr<Font> shapeFont(const std::string& name, Outline o) {
    Glyph g;
    g.name = name;
    g.outline = std::move(o);
    g.advanceEm = 1;
    return Font::synthetic(name, {g}, {'A'});
}

// The probe output of SlugRenderer (coverage, NaN flag, curves, 1) in an RGBA32F target, top row first.
struct Probe {
    int w = 0, h = 0;
    std::vector<float> rgba;
    float nan(int x, int y) const { return rgba[(static_cast<std::size_t>(y) * w + x) * 4 + 1]; }
    float cost(int x, int y) const { return rgba[(static_cast<std::size_t>(y) * w + x) * 4 + 2]; }
    /// The curves walked, summed over the pixels, and the most one pixel walked.
    double totalCost() const {
        double sum = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) sum += cost(x, y);
        return sum;
    }
    float maxCost() const {
        float m = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) m = std::max(m, cost(x, y));
        return m;
    }
    /// Pixels whose coverage was NaN.
    int nans() const {
        int n = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) n += nan(x, y) > 0.5f;
        return n;
    }
};

inline Probe renderProbe(SlugRenderer& r, int w, int h, const glm::mat4& transform) {
    Probe p;
    p.w = w;
    p.h = h;
    Texture color = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(color.get(), 1, GL_RGBA32F, w, h);
    GLuint fbo = 0;
    glCreateFramebuffers(1, &fbo);
    Framebuffer owner(fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, color.get(), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    glDisable(GL_BLEND);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    DrawParams params;
    params.transform = transform;
    params.viewportPx = glm::vec2(w, h);
    r.setProbe(true);
    r.draw(params);
    r.setProbe(false);
    std::vector<float> raw(static_cast<std::size_t>(w) * h * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, raw.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    p.rgba.resize(raw.size());
    for (int y = 0; y < h; ++y)
        std::copy_n(&raw[static_cast<std::size_t>(h - 1 - y) * w * 4], w * 4, &p.rgba[static_cast<std::size_t>(y) * w * 4]);
    return p;
}

/// Open Sans '@' at 64 px (pen (4, 60)) set on `r`, and its 80 × 80 probe: the cost views' scene.
inline Probe probeAtSign(SlugRenderer& r) {
    auto font = loadFont("OpenSans-Regular.ttf");
    EXPECT_TRUE(font);
    if (!font) return {};
    auto set = r.setScene({font, {{font->glyphIndex('@'), {4, 60}}}, 64});
    EXPECT_TRUE(set.ok()) << (set.ok() ? "" : set.error());
    return renderProbe(r, 80, 80, imageTransform(80, 80));
}

/// Pixels where `a` and `b` draw their scenes more than one grey level apart under `transform`
/// (a shortcut against the plain walk).
inline int pixelsApart(MethodRenderer& a, MethodRenderer& b, int w, int h, const glm::mat4& transform) {
    return compareGrey(drawGrey(a, w, h, transform), drawGrey(b, w, h, transform), 1).over;
}

// The outline's curves in image px for a glyph at `pen`, `sizePx` per em (an affine map keeps quadratics).
inline std::vector<QuadCurve> curvesPx(const Outline& o, Vec2 pen, double sizePx) {
    std::vector<QuadCurve> out;
    auto m = [&](Vec2 p) { return Vec2(pen.x + sizePx * p.x, pen.y - sizePx * p.y); };
    for (const auto& k : o.contours)
        for (const auto& c : k.curves) out.push_back({m(c.p0), m(c.p1), m(c.p2)});
    return out;
}

inline double distancePx(const std::vector<QuadCurve>& curves, Vec2 p) {
    double d = INFINITY;
    for (const auto& c : curves) d = std::min(d, distanceToCurve(c, p).distance);
    return d;
}

inline Contour contour(std::initializer_list<QuadCurve> curves) { return Contour{std::vector<QuadCurve>(curves)}; }

// [SECTION] torture outlines (em units, within [0, 1]²; features on multiples of 1/32 em, so at
// 32 px per em and quarter-pixel pen offsets they fall exactly on pixel rows, columns and centres)

inline Outline tangentsOnRows() {
    Outline o;
    // A lens: its top arc has a horizontal tangent mid-curve (a double root) at y = 0.5.
    o.contours.push_back(contour({{{0.0625, 0.3125}, {0.5, 0.6875}, {0.9375, 0.3125}},
                                  {{0.9375, 0.3125}, {0.5, -0.0625}, {0.0625, 0.3125}}}));
    // A circle of 8 arcs: horizontal and vertical tangents at the arcs' shared end points.
    o.contours.push_back(circle({0.5, 0.75}, 0.1875).contours[0]);
    return o;
}

inline Outline endPointsOnRows() {
    Outline o;
    o.contours.push_back(polygon({{0.5, 0.03125}, {0.875, 0.25}, {0.5, 0.46875}, {0.125, 0.25}}));
    // A crown: local minima and maxima of y at shared end points.
    o.contours.push_back(polygon({{0.125, 0.53125}, {0.875, 0.53125}, {0.875, 0.96875}, {0.6875, 0.75},
                                        {0.5, 0.96875}, {0.3125, 0.75}, {0.125, 0.96875}}));
    return o;
}

inline Outline coincidentPoints() {
    Outline o;
    // Control points on an end point (lines with uneven speed) and repeated corners.
    Contour k;
    Vec2 a{0.125, 0.125}, b{0.875, 0.125}, c{0.875, 0.5}, d{0.125, 0.5};
    k.curves = {{a, a, b}, {b, b, b}, {b, c, c}, {c, c, c}, {c, c, d}, {d, d, a}};
    o.contours.push_back(k);
    // A curve whose control point coincides with both ends' neighbour: a cusp-like tip.
    Vec2 e{0.25, 0.625}, f{0.75, 0.625}, g{0.5, 0.9375};
    o.contours.push_back(contour({{e, f, f}, {f, g, g}, {g, g, e}}));
    return o;
}

inline Outline collinearPoints() {
    Outline o;
    // A triangle whose slanted side is a quadratic with its control point on the line beyond the
    // end (the curve overshoots and doubles back), and a side with the control point off-centre.
    Vec2 a{0.125, 0.125}, b{0.75, 0.75}, c{0.125, 0.75};
    o.contours.push_back(contour({{a, {0.875, 0.875}, b}, {b, {0.25, 0.75}, c}, {c, {0.125, 0.5}, a}}));
    // A horizontal quadratic with collinear points (y equal everywhere) closing a box.
    Vec2 d{0.5, 0.125}, e{0.875, 0.125}, f{0.875, 0.4375}, g{0.5, 0.4375};
    o.contours.push_back(contour({{d, {1.0, 0.125}, e}, {e, {0.875, 0.25}, f}, {f, {0.6, 0.4375}, g}, {g, g, d}}));
    return o;
}

inline Outline zeroLengthCurves() {
    Outline o;
    Vec2 a{0.1875, 0.1875}, b{0.8125, 0.1875}, c{0.8125, 0.8125}, d{0.1875, 0.8125};
    o.contours.push_back(contour({{a, a, a}, line(a, b), {b, b, b}, {b, b, b}, line(b, c),
                                  line(c, d), {d, d, d}, line(d, a)}));
    return o;
}

inline Outline overlappingContours() {
    Outline o = square(0.125, 0.125, 0.5);
    o.contours.push_back(square(0.375, 0.375, 0.5).contours[0]);  // overlaps the first
    o.contours.push_back(square(0.125, 0.125, 0.5).contours[0]);  // repeats it exactly
    return o;
}

inline Outline hairlines() {
    Outline o;
    o.contours.push_back(polygon({{0.25, 0.0625}, {0.254, 0.0625}, {0.254, 0.9375}, {0.25, 0.9375}}));
    o.contours.push_back(polygon({{0.375, 0.5}, {0.9375, 0.5}, {0.9375, 0.5037}, {0.375, 0.5037}}));
    o.contours.push_back(polygon({{0.375, 0.0625}, {0.9375, 0.4}, {0.9375, 0.405}, {0.375, 0.0675}}));
    return o;
}

inline Outline spike() {
    // A 1° spike pointing right, its tip on a row; and one pointing up, tip on a column.
    double h = 0.75 * std::tan(0.5 * M_PI / 180);
    Outline o;
    o.contours.push_back(polygon({{0.0625, 0.25 - h}, {0.8125, 0.25}, {0.0625, 0.25 + h}}));
    o.contours.push_back(polygon({{0.5 - h, 0.3125}, {0.5 + h, 0.3125}, {0.5, 1.0}}));
    return o;
}

struct Torture {
    const char* name;
    Outline outline;
};

inline std::vector<Torture> tortureShapes() {
    return {{"tangent-on-row", tangentsOnRows()}, {"end-point-on-row", endPointsOnRows()},
            {"coincident-points", coincidentPoints()}, {"collinear-points", collinearPoints()},
            {"zero-length", zeroLengthCurves()}, {"overlapping", overlappingContours()},
            {"hairline", hairlines()}, {"spike-1deg", spike()}};
}

/// `font`'s shape glyph at `size` px at 4 × 4 quarter-pixel pen offsets, one cell of `cell` =
/// ceil(size) + 10 px each: the torture tests' scene (4 · cell px square).
inline Scene tortureGrid(const std::shared_ptr<const Font>& font, double size, int& cell) {
    cell = static_cast<int>(std::ceil(size)) + 10;
    Scene scene{font, {}, size};
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            scene.glyphs.push_back({kShape, Vec2(i * cell + 5 + 0.25 * i, j * cell + 5 + size + 0.25 * j)});
    return scene;
}

/// The exact reference of each glyph of `scene` alone (all of them `outline`), w × h px.
inline std::vector<CoverageImage> glyphReferences(const Outline& outline, const Scene& scene, int w, int h) {
    std::vector<CoverageImage> refs;
    for (const auto& g : scene.glyphs) {
        CoverageImage ref(w, h);
        rasterizeReference(outline, placeGlyph(g.penPx, scene.sizePx), scene.sizePx, ref);
        refs.push_back(std::move(ref));
    }
    return refs;
}

// [SECTION] the fill-rule tests' nested squares: two squares wound the same way, the small one
// inside the big (winding 2 there), at 40 px in a 48 × 48 image

inline Outline outerSquare() { return square(0.125, 0.125, 0.75); }
inline Outline innerSquare() { return square(0.375, 0.375, 0.25); }

inline GreyImage drawNestedSquares(MethodRenderer& r, Vec2 pen) {
    Outline o = outerSquare();
    o.contours.push_back(innerSquare().contours[0]);
    auto set = r.setScene({shapeFont("nested", o), {{kShape, pen}}, 40});
    EXPECT_TRUE(set.ok()) << (set.ok() ? "" : set.error());
    return drawGrey(r, 48, 48, imageTransform(48, 48));
}

/// The centre (inside both squares) empty under even-odd and filled under non-zero; a pixel inside
/// the outer square only filled; a corner outside both empty.
inline void expectNestedSquaresFill(const GreyImage& img, bool evenOdd) {
    EXPECT_EQ(img.at(24, 24), evenOdd ? 255 : 0) << (evenOdd ? "evenodd" : "nonzero");
    EXPECT_EQ(img.at(12, 24), 0) << (evenOdd ? "evenodd" : "nonzero");
    EXPECT_EQ(img.at(1, 1), 255) << (evenOdd ? "evenodd" : "nonzero");
}

}  // namespace gs::test::slug
