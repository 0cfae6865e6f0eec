#include "hybrid_regions_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "curve_math.h"
#include "sdf_generator.h"
#include "stopwatch.h"

namespace gs {

HybridField generateHybridSdf(const Outline& outline, double res, double spreadTexels) {
    auto start = std::chrono::steady_clock::now();
    HybridField f;
    f.grid = fieldGridFor(outline, res, spreadTexels, 1);
    const FieldGrid& g = f.grid;
    const double spreadEm = spreadTexels / g.res;
    // As generateSdf: distances clamp at the spread, so a curve only visits texels within the
    // spread of its bounding box.
    std::vector<double> dist(static_cast<std::size_t>(g.width) * g.height, spreadEm * 1.0001);
    for (const auto& contour : outline.contours)
        for (const auto& c : contour.curves) {
            Box b = curveBounds(c);
            auto lo = [&](double em, double origin) { return static_cast<int>(std::floor((em - spreadEm - origin) * g.res - 0.5)); };
            auto hi = [&](double em, double origin) { return static_cast<int>(std::ceil((em + spreadEm - origin) * g.res - 0.5)); };
            int u0 = std::max(0, lo(b.lo.x, g.originEm.x)), u1 = std::min(g.width - 1, hi(b.hi.x, g.originEm.x));
            int v0 = std::max(0, lo(b.lo.y, g.originEm.y)), v1 = std::min(g.height - 1, hi(b.hi.y, g.originEm.y));
            for (int v = v0; v <= v1; ++v)
                for (int u = u0; u <= u1; ++u) {
                    double& d = dist[static_cast<std::size_t>(v) * g.width + u];
                    d = std::min(d, distanceToCurve(c, g.texelCenterEm(u, v)).distance);
                }
        }
    std::vector<int8_t> sign = insideMask(outline, g);
    f.texels.resize(dist.size());
    for (std::size_t i = 0; i < dist.size(); ++i) {
        double d = std::clamp(sign[i] * dist[i] * g.res, -spreadTexels, spreadTexels);
        f.texels[i] = static_cast<uint16_t>(std::lround((d + spreadTexels) / (2.0 * spreadTexels) * 65535.0));
    }
    f.buildMs = msSince(start);
    return f;
}

void appendSelectors(HybridField& f, const std::vector<std::vector<uint8_t>>& selectors) {
    const std::size_t n = static_cast<std::size_t>(f.grid.width) * f.grid.height;
    const int from = f.grid.channels, ch = from + static_cast<int>(selectors.size());
    std::vector<uint16_t> out(n * ch);
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < from; ++k) out[i * ch + k] = f.texels[i * from + k];
        // 257 · x maps 0..255 onto 0..65535 exactly, so the threshold 1/2 stays where it was.
        for (int k = from; k < ch; ++k) out[i * ch + k] = static_cast<uint16_t>(257 * selectors[k - from][i]);
    }
    f.texels = std::move(out);
    f.grid.channels = ch;
}

}  // namespace gs
