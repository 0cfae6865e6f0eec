#include "hybrid_regions_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "overlap_removal.h"
#include "sdf_generator.h"
#include "stopwatch.h"

namespace gs {

HybridField generateHybridSdf(const Outline& outline, double res, double spreadTexels) {
    auto start = std::chrono::steady_clock::now();
    HybridField f;
    f.grid = fieldGridFor(outline, res, spreadTexels, 1);
    const FieldGrid& g = f.grid;
    // As generateSdf: the distance to the filled region's boundary (overlapping contours leave
    // no edge inside the ink), clamped at the spread.
    std::vector<double> dist = boundaryDistances(filledBoundary(outline), g, spreadTexels / g.res);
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
