#include "inspector_overlays.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <epoxy/gl.h>

#include "corner_detection.h"

namespace gs::inspector {

// [SECTION] Inverse mapping

Vec2 PlaneInverse::operator()(Vec2 p) const {
    double x = h[0] * p.x + h[1] * p.y + h[2], y = h[3] * p.x + h[4] * p.y + h[5], w = h[6] * p.x + h[7] * p.y + h[8];
    return Vec2(x / w, y / w);
}

PlaneInverse invertToLayout(const glm::mat4& transform, double width, double height) {
    // Layout (x, y, 0, 1) → clip (X, Y, W) is a homography M (columns 0, 1, 3; rows 0, 1, 3);
    // clip → image px is another (S). Invert S·M.
    glm::dmat4 m(transform);
    double M[9] = {m[0][0], m[1][0], m[3][0], m[0][1], m[1][1], m[3][1], m[0][3], m[1][3], m[3][3]};
    double S[9] = {width / 2, 0, width / 2, 0, -height / 2, height / 2, 0, 0, 1};
    double A[9];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            A[r * 3 + c] = 0;
            for (int k = 0; k < 3; ++k) A[r * 3 + c] += S[r * 3 + k] * M[k * 3 + c];
        }
    double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) + A[2] * (A[3] * A[7] - A[4] * A[6]);
    PlaneInverse inv;
    if (!(std::abs(det) > 1e-300)) return inv;
    inv.ok = true;
    inv.h[0] = (A[4] * A[8] - A[5] * A[7]) / det;
    inv.h[1] = (A[2] * A[7] - A[1] * A[8]) / det;
    inv.h[2] = (A[1] * A[5] - A[2] * A[4]) / det;
    inv.h[3] = (A[5] * A[6] - A[3] * A[8]) / det;
    inv.h[4] = (A[0] * A[8] - A[2] * A[6]) / det;
    inv.h[5] = (A[2] * A[3] - A[0] * A[5]) / det;
    inv.h[6] = (A[3] * A[7] - A[4] * A[6]) / det;
    inv.h[7] = (A[1] * A[6] - A[0] * A[7]) / det;
    inv.h[8] = (A[0] * A[4] - A[1] * A[3]) / det;
    return inv;
}

// [SECTION] Draw-call capture
//
// The renderers keep their vertex buffers private; every one draws with glDrawArrays from a
// QuadBatch whose first attribute is the layout-px position. libepoxy calls GL through
// writable global function pointers, so for the duration of one draw we swap glDrawArrays
// for a recorder that reads the bound buffer back, then calls the real function. A C
// function pointer has no closure: the capture list is the one file-level variable here.

namespace {

using DrawArraysFn = decltype(epoxy_glDrawArrays);
DrawArraysFn gRealDrawArrays = nullptr;
std::vector<std::vector<Vec2>>* gCapture = nullptr;

void recordDrawArrays(GLenum mode, GLint first, GLsizei count) {
    if (gCapture && mode == GL_TRIANGLES && count > 0) {
        GLint binding = 0, relOffset = 0, type = 0, size = 0, buffer = 0, stride = 0;
        GLint64 offset = 0;
        glGetVertexAttribiv(0, GL_VERTEX_ATTRIB_BINDING, &binding);
        glGetVertexAttribiv(0, GL_VERTEX_ATTRIB_RELATIVE_OFFSET, &relOffset);
        glGetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_TYPE, &type);
        glGetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_SIZE, &size);
        glGetIntegeri_v(GL_VERTEX_BINDING_BUFFER, binding, &buffer);
        glGetIntegeri_v(GL_VERTEX_BINDING_STRIDE, binding, &stride);
        glGetInteger64i_v(GL_VERTEX_BINDING_OFFSET, binding, &offset);
        if (buffer && type == GL_FLOAT && size >= 2 && stride > 0) {
            std::vector<uint8_t> bytes(static_cast<std::size_t>(count) * stride);
            glGetNamedBufferSubData(buffer, offset + static_cast<GLintptr>(first) * stride,
                                    static_cast<GLsizeiptr>(bytes.size()), bytes.data());
            std::vector<Vec2> tri(static_cast<std::size_t>(count));
            for (GLsizei i = 0; i < count; ++i) {
                float xy[2];
                std::copy_n(&bytes[static_cast<std::size_t>(i) * stride + relOffset], sizeof xy,
                            reinterpret_cast<uint8_t*>(xy));
                tri[static_cast<std::size_t>(i)] = Vec2(xy[0], xy[1]);
            }
            gCapture->push_back(std::move(tri));
        }
    }
    gRealDrawArrays(mode, first, count);
}

void line(std::vector<uint8_t>& rgb, int W, int H, Vec2 a, Vec2 b, const uint8_t c[3]) {
    double len = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    if (!std::isfinite(len) || len > 1e5) return;
    int steps = std::max(1, static_cast<int>(std::ceil(len)));
    for (int i = 0; i <= steps; ++i) {
        Vec2 p = a + (b - a) * (static_cast<double>(i) / steps);
        int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
        if (x < 0 || y < 0 || x >= W || y >= H) continue;
        std::copy_n(c, 3, &rgb[(static_cast<std::size_t>(y) * W + x) * 3]);
    }
}

}  // namespace

std::vector<std::vector<Vec2>> captureDrawnTriangles(const std::function<void()>& draw) {
    std::vector<std::vector<Vec2>> draws;
    // Resolve epoxy's lazy stub first (a zero-count draw is a no-op), so our pointer is the real one.
    glDrawArrays(GL_TRIANGLES, 0, 0);
    while (glGetError() != GL_NO_ERROR) {
    }
    gRealDrawArrays = epoxy_glDrawArrays;
    gCapture = &draws;
    epoxy_glDrawArrays = recordDrawArrays;
    draw();
    epoxy_glDrawArrays = gRealDrawArrays;
    gCapture = nullptr;
    return draws;
}

void drawWireframe(std::vector<uint8_t>& rgb, int W, int H, const std::vector<std::vector<Vec2>>& draws,
                   const std::function<Vec2(Vec2)>& toImage) {
    const uint8_t colours[2][3] = {{0, 190, 230}, {255, 130, 0}};
    for (std::size_t d = 0; d < draws.size(); ++d) {
        const uint8_t* c = colours[std::min<std::size_t>(d, 1)];
        const auto& v = draws[d];
        for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
            Vec2 a = toImage(v[i]), b = toImage(v[i + 1]), e = toImage(v[i + 2]);
            line(rgb, W, H, a, b, c);
            line(rgb, W, H, b, e, c);
            line(rgb, W, H, e, a, c);
        }
    }
}

// [SECTION] Corners

void drawCorners(std::vector<uint8_t>& rgb, int W, int H, const Scene& scene, double thetaMaxDeg,
                 const std::function<Vec2(Vec2)>& toImage) {
    const uint8_t orange[3] = {255, 140, 0};
    double s = scene.sizePx;
    for (const auto& g : scene.glyphs) {
        auto glyph = scene.font->glyph(g.glyph);
        if (!glyph.ok()) continue;
        for (const Corner& c : detectCorners(glyph.value()->outline, thetaMaxDeg)) {
            Vec2 p = toImage(Vec2(g.penPx.x + c.position.x * s, g.penPx.y - c.position.y * s));
            const int n = 16;
            for (int i = 0; i < n; ++i) {
                double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
                line(rgb, W, H, p + 5.0 * Vec2(std::cos(a0), std::sin(a0)), p + 5.0 * Vec2(std::cos(a1), std::sin(a1)),
                     orange);
            }
        }
    }
}

// [SECTION] Distance-field texels

namespace {

// One glyph's field as the overlay shows it: its grid and the colour of texel (u, v).
struct FieldView {
    const FieldGrid* grid = nullptr;
    std::function<void(int u, int v, uint8_t* rgb)> colour;
};

uint8_t unorm8(double x) { return static_cast<uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); }

// The fields of a renderer whose method row has field views, null for one without: a field of
// one channel as grey, of three or four (MSDF, MTSDF) its first three as RGB; with a selector
// (the row's FieldAndSelector: the SDF in channel 0) channel 0 as grey, or (`channel` 1) the
// selector: one channel as grey (combined shading), three as red, green and blue (hybrid-error).
std::function<FieldView(uint32_t)> fieldViews(const MethodRenderer& renderer, int channel) {
    const MethodInfo* m = findMethod(renderer.id());
    if (!m || m->fieldViews == FieldViews::None) return nullptr;
    const bool selector = m->fieldViews == FieldViews::FieldAndSelector;
    return [&renderer, selector, channel](uint32_t glyph) {
        FieldView fv;
        FieldTexels t = renderer.fieldTexels(glyph);
        if (!t.grid) return fv;
        fv.grid = t.grid;
        const int channels = t.grid->channels;
        // The channels shown as grey (one) or RGB (three).
        int first = 0, count = channels == 1 ? 1 : 3;
        if (selector) first = channel == 1 && channels >= 2 ? 1 : 0, count = first == 1 && channels >= 4 ? 3 : 1;
        auto value = t.value;
        fv.colour = [value, first, count](int u, int v, uint8_t* d) {
            for (int k = 0; k < 3; ++k) d[k] = unorm8(value(u, v, first + (count == 3 ? k : 0)));
        };
        return fv;
    };
}

}  // namespace

bool hasFieldView(const MethodRenderer& renderer) { return fieldViews(renderer, 0) != nullptr; }

bool hasSelectorView(const MethodRenderer& renderer) {
    const MethodInfo* m = findMethod(renderer.id());
    return m && m->fieldViews == FieldViews::FieldAndSelector;
}

bool drawFieldTexels(std::vector<uint8_t>& rgb, int W, int H, const MethodRenderer& renderer, const Scene& scene,
                     const glm::mat4& transform, int channel) {
    auto views = fieldViews(renderer, channel);
    if (!views) return false;
    PlaneInverse inv = invertToLayout(transform, W, H);
    if (!inv.ok) return true;
    auto toImage = layoutToImage(transform, W, H);
    double s = scene.sizePx;
    for (const auto& g : scene.glyphs) {
        FieldView fv = views(g.glyph);
        if (!fv.grid) continue;
        const FieldGrid& grid = *fv.grid;
        Vec2 lo = grid.originEm, hi = grid.originEm + Vec2(grid.width, grid.height) / grid.res;
        // The field's box in image px bounds the pixels to visit.
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (Vec2 em : {lo, hi, Vec2(lo.x, hi.y), Vec2(hi.x, lo.y)}) {
            Vec2 q = toImage(Vec2(g.penPx.x + em.x * s, g.penPx.y - em.y * s));
            x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
        }
        int ix0 = std::max(0, static_cast<int>(std::floor(x0))), iy0 = std::max(0, static_cast<int>(std::floor(y0)));
        int ix1 = std::min(W - 1, static_cast<int>(std::ceil(x1))), iy1 = std::min(H - 1, static_cast<int>(std::ceil(y1)));
        for (int y = iy0; y <= iy1; ++y)
            for (int x = ix0; x <= ix1; ++x) {
                Vec2 l = inv(Vec2(x + 0.5, y + 0.5));
                Vec2 em((l.x - g.penPx.x) / s, (g.penPx.y - l.y) / s);
                int u = static_cast<int>(std::floor((em.x - grid.originEm.x) * grid.res));
                int v = static_cast<int>(std::floor((em.y - grid.originEm.y) * grid.res));
                if (u < 0 || v < 0 || u >= grid.width || v >= grid.height) continue;
                fv.colour(u, v, &rgb[(static_cast<std::size_t>(y) * W + x) * 3]);
            }
    }
    return true;
}

std::string methodValueAt(const MethodRenderer& renderer, const Scene& scene, const glm::mat4& transform, int W, int H,
                          Vec2 p) {
    PlaneInverse inv = invertToLayout(transform, W, H);
    if (!inv.ok || !scene.font) return "";
    Vec2 l = inv(p);
    double s = scene.sizePx;
    std::string out;
    int winding = 0;
    for (const auto& g : scene.glyphs) {
        auto glyph = scene.font->glyph(g.glyph);
        if (!glyph.ok()) continue;
        Vec2 em((l.x - g.penPx.x) / s, (g.penPx.y - l.y) / s);
        winding += windingNumber(glyph.value()->outline, em);
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "winding number %d (outline, exact)", winding);
    out = buf;
    // The distance the renderer's shader reconstructs there (its CPU model), over the first glyph
    // whose field holds the point.
    for (const auto& g : scene.glyphs) {
        FieldTexels t = renderer.fieldTexels(g.glyph);
        if (!t.grid || !t.distanceTexels) continue;
        const FieldGrid& grid = *t.grid;
        Vec2 em((l.x - g.penPx.x) / s, (g.penPx.y - l.y) / s);
        Vec2 c = (em - grid.originEm) * grid.res - 0.5;
        if (c.x < 0 || c.y < 0 || c.x > grid.width - 1 || c.y > grid.height - 1) continue;
        auto glyph = scene.font->glyph(g.glyph);
        std::snprintf(buf, sizeof buf, "\nfield distance %+.3f texels (glyph %s, filtered as the shader does)",
                      t.distanceTexels(em), glyph.ok() ? glyph.value()->name.c_str() : "?");
        out += buf;
        break;
    }
    return out;
}

}  // namespace gs::inspector
