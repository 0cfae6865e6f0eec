#include "reference_rasterizer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "curve_math.h"
#include "scanline_winding.h"

namespace gs {

PointTransform placeGlyph(Vec2 penPx, double sizePx) {
    return [penPx, sizePx](Vec2 p) { return Vec2(penPx.x + sizePx * p.x, penPx.y - sizePx * p.y); };
}

namespace {

template <class ContourList>
void flattenContours(const ContourList& contours, const PointTransform& transform, double toleranceEm, Polygons& out) {
    std::vector<Vec2> emPoints;
    for (const auto& contour : contours) {
        emPoints.clear();
        emPoints.push_back(contour.curves.front().p0);
        for (const auto& c : contour.curves) flattenCurve(c, toleranceEm, emPoints);
        std::vector<Vec2> poly;
        poly.reserve(emPoints.size());
        for (Vec2 p : emPoints) poly.push_back(transform(p));
        out.push_back(std::move(poly));
    }
}

}  // namespace

void appendFlattened(const Outline& outline, const PointTransform& transform, double pxPerEm,
                     double tolerancePx, Polygons& out) {
    // The font's own curves: a CFF glyph's cubics, not the quadratics the methods draw.
    if (!outline.cubicContours.empty()) flattenContours(outline.cubicContours, transform, tolerancePx / pxPerEm, out);
    else flattenContours(outline.contours, transform, tolerancePx / pxPerEm, out);
}

namespace {

struct Edge {
    double x0, y0, x1, y1;  // y0 < y1
    int dir;                // +1 when the original edge went down in image space
    double xAt(double y) const { return x0 + (x1 - x0) * (y - y0) / (y1 - y0); }
};

// ∫ clamp(u, 0, 1) du, the antiderivative used for the area left of an edge in a column.
double clampIntegral(double u) {
    if (u <= 0.0) return 0.0;
    if (u >= 1.0) return u - 0.5;
    return 0.5 * u * u;
}

// Mean of clamp(x(y) − column, 0, 1) over a sub-strip where x goes linearly from u0 to u1.
double meanClamped(double u0, double u1) {
    double d = u1 - u0;
    if (std::abs(d) < 1e-7) return std::clamp(0.5 * (u0 + u1), 0.0, 1.0);
    return (clampIntegral(u1) - clampIntegral(u0)) / d;
}

// Adds sign · (area left of the edge) for every column of one row: columns left of the edge get
// the full strip height through `fill`, the columns it passes through get the exact area.
void addEdgeArea(double xa, double xb, double h, double sign, int width, std::vector<double>& partial,
                 std::vector<double>& fill) {
    double xmin = std::min(xa, xb), xmax = std::max(xa, xb);
    int cmin = static_cast<int>(std::floor(xmin));
    int cmax = static_cast<int>(std::floor(xmax));
    int fillEnd = std::clamp(cmin, 0, width);
    fill[0] += sign * h;
    fill[fillEnd] -= sign * h;
    for (int c = std::max(cmin, 0); c <= std::min(cmax, width - 1); ++c)
        partial[c] += sign * h * meanClamped(xa - c, xb - c);
}

}  // namespace

void rasterizePolygons(const Polygons& polygons, CoverageImage& image) {
    const int W = image.width, H = image.height;
    std::fill(image.coverage.begin(), image.coverage.end(), 0.0);
    if (W <= 0 || H <= 0) return;
    std::vector<Edge> edges;
    std::vector<std::vector<int>> rows(H);
    for (const auto& poly : polygons) {
        std::size_t n = poly.size();
        for (std::size_t i = 0; i < n; ++i) {
            Vec2 a = poly[i], b = poly[(i + 1) % n];
            if (a.y == b.y) continue;
            Edge e = a.y < b.y ? Edge{a.x, a.y, b.x, b.y, 1} : Edge{b.x, b.y, a.x, a.y, -1};
            if (e.y1 <= 0.0 || e.y0 >= H) continue;
            int j0 = std::max(0, static_cast<int>(std::floor(e.y0)));
            int j1 = std::min(H - 1, static_cast<int>(std::ceil(e.y1)) - 1);
            int id = static_cast<int>(edges.size());
            edges.push_back(e);
            for (int j = j0; j <= j1; ++j) rows[j].push_back(id);
        }
    }
    std::vector<double> partial(W), fill(W + 1), cuts;
    struct Active {
        double xa, xb, xm;
        int dir;
    };
    std::vector<Active> active;
    struct Extent {
        double xmin, xmax;  // of the edge within the row
        int id;
    };
    std::vector<Extent> extents;
    std::vector<int> byStart, live;  // positions in the row's list: by start in the row; active now
    // Two edges whose x extents in a row are this far apart cannot cross there, even by the
    // round-off of xAt (ulps of coordinates of at most 10⁸ px).
    constexpr double kApartPx = 1e-7;
    for (int j = 0; j < H; ++j) {
        const auto& ids = rows[j];
        if (ids.empty()) continue;
        std::fill(partial.begin(), partial.end(), 0.0);
        std::fill(fill.begin(), fill.end(), 0.0);
        double top = j, bottom = j + 1.0;
        // Sub-strip boundaries: end points inside the row and pairwise crossings, so that
        // between two cuts the edges keep their left-to-right order.
        cuts.assign({top, bottom});
        extents.clear();
        for (int id : ids) {
            const Edge& e = edges[id];
            if (e.y0 > top) cuts.push_back(e.y0);
            if (e.y1 < bottom) cuts.push_back(e.y1);
            double xa = e.xAt(std::max(top, e.y0)), xb = e.xAt(std::min(bottom, e.y1));
            extents.push_back({std::min(xa, xb), std::max(xa, xb), id});
        }
        // Only edges whose extents overlap can cross: a sweep in x finds every crossing that
        // comparing all pairs would, and each cut is the same number whichever edge comes first.
        std::sort(extents.begin(), extents.end(), [](const Extent& p, const Extent& q) { return p.xmin < q.xmin; });
        for (std::size_t a = 0; a < extents.size(); ++a) {
            const Edge& ea = edges[extents[a].id];
            for (std::size_t b = a + 1; b < extents.size() && extents[b].xmin <= extents[a].xmax + kApartPx; ++b) {
                const Edge& eb = edges[extents[b].id];
                double lo = std::max({top, ea.y0, eb.y0}), hi = std::min({bottom, ea.y1, eb.y1});
                if (hi <= lo) continue;
                double d0 = ea.xAt(lo) - eb.xAt(lo), d1 = ea.xAt(hi) - eb.xAt(hi);
                if ((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0)) cuts.push_back(lo + (hi - lo) * d0 / (d0 - d1));
            }
        }
        std::sort(cuts.begin(), cuts.end());
        // The edges active in a sub-strip (y0 ≤ its middle ≤ y1), in the order of the row's list:
        // the middles rise, so an edge joins once and leaves once.
        byStart.resize(ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i) byStart[i] = static_cast<int>(i);
        std::sort(byStart.begin(), byStart.end(), [&](int p, int q) { return edges[ids[p]].y0 < edges[ids[q]].y0; });
        live.clear();
        std::size_t next = 0;
        for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
            double s0 = cuts[k], s1 = cuts[k + 1];
            double h = s1 - s0;
            if (h <= 1e-15) continue;
            double sm = 0.5 * (s0 + s1);
            for (; next < byStart.size() && edges[ids[byStart[next]]].y0 <= sm; ++next)
                live.insert(std::upper_bound(live.begin(), live.end(), byStart[next]), byStart[next]);
            live.erase(std::remove_if(live.begin(), live.end(), [&](int p) { return edges[ids[p]].y1 < sm; }), live.end());
            active.clear();
            for (int p : live) {
                const Edge& e = edges[ids[p]];
                active.push_back({e.xAt(s0), e.xAt(s1), e.xAt(sm), e.dir});
            }
            std::sort(active.begin(), active.end(), [](const Active& p, const Active& q) { return p.xm < q.xm; });
            int winding = 0;
            for (const Active& e : active) {
                int before = winding;
                winding += e.dir;
                if (before == 0 && winding != 0) addEdgeArea(e.xa, e.xb, h, -1.0, W, partial, fill);
                else if (before != 0 && winding == 0) addEdgeArea(e.xa, e.xb, h, 1.0, W, partial, fill);
            }
        }
        double run = 0.0;
        for (int i = 0; i < W; ++i) {
            run += fill[i];
            image.at(i, j) = std::clamp(run + partial[i], 0.0, 1.0);
        }
    }
}

void rasterizeReference(const Outline& outline, const PointTransform& transform, double pxPerEm,
                        CoverageImage& image) {
    Polygons polys;
    appendFlattened(outline, transform, pxPerEm, kReferenceTolerancePx, polys);
    rasterizePolygons(polys, image);
}

void rasterizeSupersampled(const Outline& outline, Vec2 penPx, double sizePx, int n, CoverageImage& image) {
    std::fill(image.coverage.begin(), image.coverage.end(), 0.0);
    // The font's own cubics, where it has them, as quadratics within the reference's bound.
    std::vector<QuadCurve> curves;
    if (outline.cubicContours.empty())
        for (const auto& contour : outline.contours) curves.insert(curves.end(), contour.curves.begin(), contour.curves.end());
    for (const auto& contour : outline.cubicContours)
        for (const auto& c : contour.curves) cubicToQuadratics(c, kReferenceTolerancePx / sizePx, curves);
    std::vector<QuadCurve> pieces;
    for (const auto& c : curves) {
        auto f = [&](Vec2 p) { return Vec2(penPx.x + sizePx * p.x, penPx.y - sizePx * p.y); };
        appendMonotonePieces(QuadCurve{f(c.p0), f(c.p1), f(c.p2)}, pieces);
    }
    RowCrossings row;
    const double w = 1.0 / (static_cast<double>(n) * n);
    for (int j = 0; j < image.height; ++j)
        for (int sy = 0; sy < n; ++sy) {
            row.build(pieces, j + (sy + 0.5) / n);
            if (row.empty()) continue;
            for (int i = 0; i < image.width; ++i)
                for (int sx = 0; sx < n; ++sx)
                    if (row.windingRightOf(i + (sx + 0.5) / n) != 0) image.at(i, j) += w;
        }
}

}  // namespace gs
