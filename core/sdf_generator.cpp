#include "sdf_generator.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "curve_math.h"
#include "overlap_removal.h"
#include "scanline_winding.h"
#include "stopwatch.h"

namespace gs {

double signedDistance(const Outline& outline, Vec2 p) {
    double best = 1e300;
    for (const auto& contour : filledBoundary(outline))
        for (const auto& c : contour) best = std::min(best, distanceToCurve(c, p).distance);
    return windingNumber(outline, p) != 0 ? best : -best;
}

std::vector<double> boundaryDistances(const std::vector<std::vector<QuadCurve>>& boundary, const FieldGrid& g,
                                      double clampEm) {
    std::vector<double> dist(static_cast<std::size_t>(g.width) * g.height, clampEm * 1.0001);
    auto lo = [&](double em, double origin) { return static_cast<int>(std::floor((em - clampEm - origin) * g.res - 0.5)); };
    auto hi = [&](double em, double origin) { return static_cast<int>(std::ceil((em + clampEm - origin) * g.res - 0.5)); };
    for (const auto& contour : boundary)
        for (const auto& c : contour) {
            Box b = curveBounds(c);
            int u0 = std::max(0, lo(b.lo.x, g.originEm.x)), u1 = std::min(g.width - 1, hi(b.hi.x, g.originEm.x));
            int v0 = std::max(0, lo(b.lo.y, g.originEm.y)), v1 = std::min(g.height - 1, hi(b.hi.y, g.originEm.y));
            for (int v = v0; v <= v1; ++v)
                for (int u = u0; u <= u1; ++u) {
                    double& d = dist[static_cast<std::size_t>(v) * g.width + u];
                    d = std::min(d, distanceToCurve(c, g.texelCenterEm(u, v)).distance);
                }
        }
    return dist;
}

std::vector<int8_t> insideMask(const Outline& outline, const FieldGrid& grid) {
    std::vector<int8_t> mask(static_cast<std::size_t>(grid.width) * grid.height, -1);
    std::vector<QuadCurve> pieces = monotonePieces(outline);
    RowCrossings row;
    for (int v = 0; v < grid.height; ++v) {
        row.build(pieces, grid.texelCenterEm(0, v).y);
        if (row.empty()) continue;
        for (int u = 0; u < grid.width; ++u)
            if (row.windingRightOf(grid.texelCenterEm(u, v).x) != 0) mask[static_cast<std::size_t>(v) * grid.width + u] = 1;
    }
    return mask;
}

DistanceField generateSdf(const Outline& outline, const SdfSettings& settings) {
    auto start = std::chrono::steady_clock::now();
    DistanceField field;
    field.grid = fieldGridFor(outline, settings.res, settings.spreadTexels, 1);
    const FieldGrid& g = field.grid;
    // Distances past the spread clamp to it. Measured to the filled region's boundary: where
    // contours overlap, an edge inside the ink would otherwise read as an outline (a light
    // streak through the fill).
    std::vector<double> dist = boundaryDistances(filledBoundary(outline), g, settings.spreadTexels / g.res);
    std::vector<int8_t> sign = insideMask(outline, g);
    field.texels.resize(dist.size());
    if (settings.bits == 16) field.texels16.resize(dist.size());
    for (std::size_t i = 0; i < dist.size(); ++i) {
        const double d = sign[i] * dist[i] * g.res;
        if (settings.bits == 16) {
            field.texels16[i] = encodeDistance16(d, g.spreadTexels);
            field.texels[i] = narrowCode(field.texels16[i]);
        } else {
            field.texels[i] = encodeDistance(d, g.spreadTexels);
        }
    }
    field.buildMs = msSince(start);
    return field;
}

}  // namespace gs
