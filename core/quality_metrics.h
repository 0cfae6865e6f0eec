// Error of a method's 8-bit image against the exact reference coverage (docs/protocols.md
// "How methods are measured"): RMSE in grey levels, worst pixel, speckles and NaNs.
#pragma once
#include <vector>

#include "coverage_image.h"

namespace gs {

struct ImageError {
    double rmse = 0;        // grey levels, over the compared pixels
    double maxAbs = 0;      // worst pixel, grey levels
    double meanSigned = 0;  // method − reference, grey levels (positive = too light)
    int speckles = 0;       // pixels off by more than half coverage (127.5 grey levels)
    int pixels = 0;
};

/// Compares `method` (grey, 255 = white) with `reference` coverage over the reference's size;
/// the method image is read at offset (ox, oy).
ImageError compareToReference(const GreyImage& method, int ox, int oy, const CoverageImage& reference);

struct SetStatistics {
    double mean = 0, variance = 0, max = 0;  // population variance, as the thesis
};
SetStatistics statistics(const std::vector<double>& values);

}  // namespace gs
