#include "sdf_generator.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "curve_math.h"
#include "scanline_winding.h"
#include "stopwatch.h"

namespace gs {

double signedDistance(const Outline& outline, Vec2 p) {
    double best = 1e300;
    for (const auto& contour : outline.contours)
        for (const auto& c : contour.curves) best = std::min(best, distanceToCurve(c, p).distance);
    return windingNumber(outline, p) != 0 ? best : -best;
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
    const double spreadEm = settings.spreadTexels / g.res;
    // Distances past the spread clamp to it, so each curve only visits texels within the
    // spread of its bounding box.
    std::vector<double> dist(static_cast<std::size_t>(g.width) * g.height, spreadEm * 1.0001);
    for (const auto& contour : outline.contours)
        for (const auto& c : contour.curves) {
            Box b = curveBounds(c);
            int u0 = std::max(0, static_cast<int>(std::floor((b.lo.x - spreadEm - g.originEm.x) * g.res - 0.5)));
            int u1 = std::min(g.width - 1, static_cast<int>(std::ceil((b.hi.x + spreadEm - g.originEm.x) * g.res - 0.5)));
            int v0 = std::max(0, static_cast<int>(std::floor((b.lo.y - spreadEm - g.originEm.y) * g.res - 0.5)));
            int v1 = std::min(g.height - 1, static_cast<int>(std::ceil((b.hi.y + spreadEm - g.originEm.y) * g.res - 0.5)));
            for (int v = v0; v <= v1; ++v)
                for (int u = u0; u <= u1; ++u) {
                    double& d = dist[static_cast<std::size_t>(v) * g.width + u];
                    double cd = distanceToCurve(c, g.texelCenterEm(u, v)).distance;
                    if (cd < d) d = cd;
                }
        }
    std::vector<int8_t> sign = insideMask(outline, g);
    field.texels.resize(dist.size());
    for (std::size_t i = 0; i < dist.size(); ++i)
        field.texels[i] = encodeDistance(sign[i] * dist[i] * g.res, g.spreadTexels);
    field.buildMs = msSince(start);
    return field;
}

}  // namespace gs
