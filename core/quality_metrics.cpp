#include "quality_metrics.h"

#include <algorithm>
#include <cmath>

namespace gs {

ImageError compareToReference(const GreyImage& method, int ox, int oy, const CoverageImage& reference) {
    ImageError e;
    double sum2 = 0, sum = 0;
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x) {
            double ref = 255.0 * (1.0 - reference.at(x, y));
            double d = static_cast<double>(method.at(ox + x, oy + y)) - ref;
            sum2 += d * d;
            sum += d;
            e.maxAbs = std::max(e.maxAbs, std::abs(d));
            if (std::abs(d) > 127.5) ++e.speckles;
        }
    e.pixels = reference.width * reference.height;
    if (e.pixels > 0) {
        e.rmse = std::sqrt(sum2 / e.pixels);
        e.meanSigned = sum / e.pixels;
    }
    return e;
}

SetStatistics statistics(const std::vector<double>& v) {
    SetStatistics s;
    if (v.empty()) return s;
    for (double x : v) s.mean += x;
    s.mean /= static_cast<double>(v.size());
    for (double x : v) {
        s.variance += (x - s.mean) * (x - s.mean);
        s.max = std::max(s.max, x);
    }
    s.variance /= static_cast<double>(v.size());
    return s;
}

}  // namespace gs
