#include "hybrid_regions.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace gs {

namespace {

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// Em areas of glyph geometry are ~1e-6 and larger; below this a cross product is collinear.
constexpr double kCollinearEm2 = 1e-15;
// Projections closer than this (em) touch rather than overlap.
constexpr double kTouchEm = 1e-12;
// Corner triangles open at least this much, so a hair-thin spike still gets a triangle with an
// interior (and a finite offset apex) that covers it.
constexpr double kMinTriangleAngleDeg = 20.0;
// ... and at most this much. An isosceles triangle flattens as its angle nears 180°: its inradius
// goes to 0, so pushing its edges out by the margin (scaling about the incentre by (r + m) / r)
// throws the base vertices to infinity (a 179.999999° corner: 1e13 em). Thesis 5.1 finds joints
// above θmax = 170° need no handling, so a flatter corner (θmax up to 180 asks for them) gets the
// triangle of a 170° corner about its bisector: the largest that the default θmax ever builds.
constexpr double kMaxTriangleAngleDeg = 170.0;

Vec2 rotate(Vec2 v, double rad) {
    double c = std::cos(rad), s = std::sin(rad);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace

// [SECTION] Stencil (5.2)

Triangle cornerTriangle(const Corner& corner, double sideEm, double marginEm) {
    Vec2 a = armPrev(corner), b = armNext(corner);
    double angle = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
    const double minAngle = kMinTriangleAngleDeg * M_PI / 180.0;
    const double maxAngle = kMaxTriangleAngleDeg * M_PI / 180.0;
    if (angle < minAngle) {
        // Open both arms symmetrically about their bisector.
        Vec2 bis = a + b;
        bis = glm::length(bis) > 0 ? glm::normalize(bis) : a;
        a = rotate(bis, -0.5 * minAngle);
        b = rotate(bis, 0.5 * minAngle);
    } else if (angle > maxAngle) {
        // Close both arms symmetrically about their bisector. a + b vanishes as the arms become
        // opposite, so the bisector comes from the signed angle from a to b; opposite arms (no
        // turn at all) take the side of the glyph's inside, right of a for a CCW contour.
        double turn = std::atan2(cross(a, b), glm::dot(a, b));
        if (cross(a, b) == 0) turn = -M_PI;
        Vec2 bis = rotate(a, 0.5 * turn);
        a = rotate(bis, -0.5 * maxAngle);
        b = rotate(bis, 0.5 * maxAngle);
    }
    Vec2 A = corner.position, B = A + sideEm * a, C = A + sideEm * b;
    if (cross(B - A, C - A) < 0) std::swap(B, C);
    if (marginEm > 0) {
        // Scaling about the incentre by (r + m) / r moves each edge out by exactly m.
        double la = glm::length(C - B), lb = glm::length(C - A), lc = glm::length(B - A);
        double perimeter = la + lb + lc;
        double area = 0.5 * cross(B - A, C - A);
        double r = 2.0 * area / perimeter;
        Vec2 I = (la * A + lb * B + lc * C) / perimeter;
        double k = (r + marginEm) / r;
        A = I + k * (A - I), B = I + k * (B - I), C = I + k * (C - I);
    }
    return {A, B, C};
}

Polygon convexHull(const std::vector<Vec2>& input) {
    std::vector<Vec2> pts;
    for (Vec2 p : input) {
        bool seen = false;
        for (Vec2 q : pts) seen = seen || glm::length(p - q) <= kTouchEm;
        if (!seen) pts.push_back(p);
    }
    if (pts.size() < 3) return pts;
    std::size_t start = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
        if (pts[i].y < pts[start].y || (pts[i].y == pts[start].y && pts[i].x < pts[start].x)) start = i;
    Polygon hull;
    std::size_t p = start;
    // Gift wrapping: from each hull point, the next is the one with every other point on its left.
    for (std::size_t guard = 0; guard <= pts.size(); ++guard) {
        hull.push_back(pts[p]);
        std::size_t q = p == 0 ? 1 : 0;
        for (std::size_t r = 0; r < pts.size(); ++r) {
            if (r == p) continue;
            double c = cross(pts[q] - pts[p], pts[r] - pts[p]);
            bool farther = glm::length(pts[r] - pts[p]) > glm::length(pts[q] - pts[p]);
            if (c < -kCollinearEm2 || (std::abs(c) <= kCollinearEm2 && farther)) q = r;
        }
        p = q;
        if (p == start) break;
    }
    return hull;
}

bool convexOverlap(const Polygon& a, const Polygon& b) {
    if (a.size() < 3 || b.size() < 3) return false;
    auto separated = [](const Polygon& edges, const Polygon& p, const Polygon& q) {
        for (std::size_t i = 0; i < edges.size(); ++i) {
            Vec2 e = edges[(i + 1) % edges.size()] - edges[i];
            Vec2 n(-e.y, e.x);
            double len = glm::length(n);
            if (len == 0) continue;
            n /= len;
            double pmin = 1e300, pmax = -1e300, qmin = 1e300, qmax = -1e300;
            for (Vec2 v : p) pmin = std::min(pmin, glm::dot(n, v)), pmax = std::max(pmax, glm::dot(n, v));
            for (Vec2 v : q) qmin = std::min(qmin, glm::dot(n, v)), qmax = std::max(qmax, glm::dot(n, v));
            if (pmax <= qmin + kTouchEm || qmax <= pmin + kTouchEm) return true;
        }
        return false;
    };
    return !separated(a, a, b) && !separated(b, a, b);
}

std::vector<Polygon> mergeOverlapping(std::vector<Polygon> polygons) {
    bool merged = true;
    while (merged) {
        merged = false;
        for (std::size_t i = 0; i < polygons.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < polygons.size(); ++j) {
                if (!convexOverlap(polygons[i], polygons[j])) continue;
                std::vector<Vec2> pts = polygons[i];
                pts.insert(pts.end(), polygons[j].begin(), polygons[j].end());
                polygons[i] = convexHull(pts);
                polygons.erase(polygons.begin() + static_cast<std::ptrdiff_t>(j));
                merged = true;  // the hull may now overlap polygons already passed: start again
                break;
            }
    }
    return polygons;
}

std::vector<Triangle> triangulateConvex(const Polygon& polygon) {
    std::vector<Triangle> out;
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i) out.push_back({polygon[0], polygon[i], polygon[i + 1]});
    return out;
}

double polygonArea(const Polygon& polygon) {
    double a = 0;
    for (std::size_t i = 0; i < polygon.size(); ++i) a += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
    return 0.5 * a;
}

StencilRegions buildStencilRegions(const std::vector<Corner>& corners, const HybridSettings& settings,
                                   double marginTexels) {
    StencilRegions out;
    std::vector<Polygon> tris;
    const double sideEm = settings.sideTexels / settings.sdfRes, marginEm = marginTexels / settings.sdfRes;
    for (const Corner& c : corners) {
        Triangle t = cornerTriangle(c, sideEm, marginEm);
        tris.push_back({t[0], t[1], t[2]});
    }
    out.polygons = mergeOverlapping(std::move(tris));
    for (const Polygon& p : out.polygons) {
        auto t = triangulateConvex(p);
        out.triangles.insert(out.triangles.end(), t.begin(), t.end());
    }
    return out;
}

// [SECTION] Tiles (5.3)

std::vector<TileRect> mergeTiles(std::vector<uint8_t> cells, int cols, int rows) {
    std::vector<TileRect> out;
    std::vector<int> height(static_cast<std::size_t>(cols));
    std::vector<int> stack;
    for (;;) {
        // Largest all-ones rectangle: per row, the histogram of ones ending there, then the
        // largest rectangle under the histogram with a stack of increasing heights.
        TileRect best;
        long bestArea = 0;
        std::fill(height.begin(), height.end(), 0);
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < cols; ++c) height[c] = cells[static_cast<std::size_t>(r) * cols + c] ? height[c] + 1 : 0;
            stack.clear();
            for (int c = 0; c <= cols; ++c) {
                int h = c < cols ? height[c] : 0;
                while (!stack.empty() && height[stack.back()] >= h) {
                    int top = stack.back();
                    stack.pop_back();
                    int left = stack.empty() ? 0 : stack.back() + 1;
                    long area = static_cast<long>(height[top]) * (c - left);
                    if (area > bestArea) {
                        bestArea = area;
                        best = {left, r - height[top] + 1, c - left, height[top]};
                    }
                }
                stack.push_back(c);
            }
        }
        if (bestArea == 0) break;
        out.push_back(best);
        for (int r = best.row; r < best.row + best.rows; ++r)
            for (int c = best.col; c < best.col + best.cols; ++c) cells[static_cast<std::size_t>(r) * cols + c] = 0;
    }
    return out;
}

Box TileRegions::box(const TileRect& t) const {
    Box b;
    b.lo = originEm + Vec2(t.col, t.row) * cellEm;
    b.hi = glm::min(originEm + Vec2(t.col + t.cols, t.row + t.rows) * cellEm, originEm + extentEm);
    return b;
}

TileRegions selectorTiles(const FieldGrid& grid, const std::vector<std::vector<uint8_t>>& selectors, int cellTexels) {
    assert(cellTexels >= 1 && "a selector tile is at least one texel");
    const std::size_t n = static_cast<std::size_t>(grid.width) * grid.height;
    std::vector<uint8_t> hot(n, 0);
    for (const auto& sel : selectors) {
        assert(sel.size() == n && "a selector has one byte per texel of the grid");
        for (std::size_t i = 0; i < n; ++i) hot[i] |= sel[i] > 127;
    }
    TileRegions t;
    t.originEm = grid.originEm;
    t.extentEm = Vec2(grid.width, grid.height) / grid.res;
    t.cellEm = static_cast<double>(cellTexels) / grid.res;
    t.cols = (grid.width + cellTexels - 1) / cellTexels;
    t.rows = (grid.height + cellTexels - 1) / cellTexels;
    t.slugCell.assign(static_cast<std::size_t>(t.cols) * t.rows, 0);
    // A hot texel makes every texel of its 3 × 3 neighbourhood a selector texel, and the cell
    // that holds a selector texel a selector tile.
    for (int v = 0; v < grid.height; ++v)
        for (int u = 0; u < grid.width; ++u) {
            if (!hot[static_cast<std::size_t>(v) * grid.width + u]) continue;
            for (int y = std::max(0, v - 1); y <= std::min(grid.height - 1, v + 1); ++y)
                for (int x = std::max(0, u - 1); x <= std::min(grid.width - 1, u + 1); ++x)
                    t.slugCell[static_cast<std::size_t>(y / cellTexels) * t.cols + x / cellTexels] = 1;
        }
    std::vector<uint8_t> cold(t.slugCell.size());
    for (std::size_t i = 0; i < cold.size(); ++i) cold[i] = !t.slugCell[i];
    t.slugTiles = mergeTiles(t.slugCell, t.cols, t.rows);
    t.sdfTiles = mergeTiles(cold, t.cols, t.rows);
    return t;
}

TileRegions buildTileRegions(Vec2 loEm, Vec2 hiEm, const std::vector<Corner>& corners, const HybridSettings& settings,
                             double sizePx) {
    TileRegions t;
    t.originEm = loEm;
    t.extentEm = hiEm - loEm;
    t.cellEm = std::max(settings.minTilePx / sizePx, 1.0 / settings.sdfRes);
    // A hair under one cell of slack so a box of exactly n cells does not get an empty n+1-th.
    t.cols = std::max(1, static_cast<int>(std::ceil(t.extentEm.x / t.cellEm - 1e-9)));
    t.rows = std::max(1, static_cast<int>(std::ceil(t.extentEm.y / t.cellEm - 1e-9)));
    t.slugCell.assign(static_cast<std::size_t>(t.cols) * t.rows, 0);
    const double half = 0.5 * settings.cornerSquareTexels / settings.sdfRes;
    for (const Corner& c : corners) {
        // Cells whose open box meets the open square: touching along a line does not count.
        Vec2 lo = (c.position - half - loEm) / t.cellEm, hi = (c.position + half - loEm) / t.cellEm;
        int c0 = std::max(0, static_cast<int>(std::floor(lo.x))), c1 = std::min(t.cols - 1, static_cast<int>(std::ceil(hi.x)) - 1);
        int r0 = std::max(0, static_cast<int>(std::floor(lo.y))), r1 = std::min(t.rows - 1, static_cast<int>(std::ceil(hi.y)) - 1);
        for (int r = r0; r <= r1; ++r)
            for (int col = c0; col <= c1; ++col) t.slugCell[static_cast<std::size_t>(r) * t.cols + col] = 1;
    }
    t.slugTiles = mergeTiles(t.slugCell, t.cols, t.rows);
    std::vector<uint8_t> rest(t.slugCell.size());
    for (std::size_t i = 0; i < rest.size(); ++i) rest[i] = t.slugCell[i] ? 0 : 1;
    t.sdfTiles = mergeTiles(std::move(rest), t.cols, t.rows);
    return t;
}

// [SECTION] Selector field (5.4)

std::vector<uint8_t> seedSelector(const FieldGrid& grid, const std::vector<Vec2>& seedsEm, double radiusTexels) {
    const std::size_t n = static_cast<std::size_t>(grid.width) * grid.height;
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    const double reach = radiusTexels + kSelectorRangeTexels;
    for (Vec2 s : seedsEm) {
        // Texel (u, v) has its centre at u + 0.5 in field texel units.
        Vec2 st = (s - grid.originEm) * grid.res;
        int u0 = std::max(0, static_cast<int>(std::floor(st.x - reach - 0.5)));
        int u1 = std::min(grid.width - 1, static_cast<int>(std::ceil(st.x + reach - 0.5)));
        int v0 = std::max(0, static_cast<int>(std::floor(st.y - reach - 0.5)));
        int v1 = std::min(grid.height - 1, static_cast<int>(std::ceil(st.y + reach - 0.5)));
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u) {
                double d = glm::length(Vec2(u + 0.5, v + 0.5) - st);
                double& best = dist[static_cast<std::size_t>(v) * grid.width + u];
                best = std::min(best, d);
            }
    }
    std::vector<uint8_t> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        double x = 0.5 + (radiusTexels - dist[i]) / (2.0 * kSelectorRangeTexels);
        out[i] = static_cast<uint8_t>(std::lround(255.0 * std::clamp(x, 0.0, 1.0)));
    }
    return out;
}

std::vector<uint8_t> cornerSelector(const FieldGrid& grid, const std::vector<Corner>& corners, double radiusTexels) {
    std::vector<Vec2> seeds;
    for (const Corner& c : corners) seeds.push_back(c.position);
    return seedSelector(grid, seeds, radiusTexels);
}

}  // namespace gs
