// Helpers shared by the Slug GPU tests (test_slug_gpu.cpp, test_slug_exact_gpu.cpp): a Slug
// renderer of given settings, one-glyph fonts, grey and probe renders, and the torture outlines.
#pragma once
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "curve_math.h"
#include "offscreen_render.h"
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

inline GreyImage renderGrey(MethodRenderer& r, int w, int h, const glm::mat4& transform) {
    static OffscreenTarget target;
    RenderRequest req;
    req.width = w;
    req.height = h;
    req.transform = transform;
    auto rgba = renderRgba(r, target, req);
    EXPECT_TRUE(rgba.ok()) << (rgba.ok() ? "" : rgba.error());
    return rgba.ok() ? greyFromRgba(rgba.value(), w, h) : GreyImage(w, h);
}

// The probe output of SlugRenderer (coverage, NaN flag, curves, 1) in an RGBA32F target, top row first.
struct Probe {
    int w = 0, h = 0;
    std::vector<float> rgba;
    float nan(int x, int y) const { return rgba[(static_cast<std::size_t>(y) * w + x) * 4 + 1]; }
    float cost(int x, int y) const { return rgba[(static_cast<std::size_t>(y) * w + x) * 4 + 2]; }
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

}  // namespace gs::test::slug
