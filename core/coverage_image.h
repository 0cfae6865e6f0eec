// A coverage buffer (0 = empty, 1 = fully covered) and its 8-bit grey encoding.
// The image convention of docs/cli.md: pixel (i, j) covers [i, i+1] × [j, j+1], y down;
// grey = round(255 · (1 − coverage)), black text on white.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

namespace gs {

struct CoverageImage {
    int width = 0, height = 0;
    std::vector<double> coverage;  // row-major, width × height

    CoverageImage() = default;
    CoverageImage(int w, int h) : width(w), height(h), coverage(static_cast<std::size_t>(w) * h, 0.0) {}
    double& at(int x, int y) { return coverage[static_cast<std::size_t>(y) * width + x]; }
    double at(int x, int y) const { return coverage[static_cast<std::size_t>(y) * width + x]; }
};

/// A grey image, one byte a pixel, row-major.
struct GreyImage {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;
    GreyImage() = default;
    GreyImage(int w, int h, uint8_t fill = 255) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
    uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

inline uint8_t coverageToGrey(double c) {
    if (!(c > 0.0)) c = 0.0;  // NaN reads as empty here; quality code counts NaNs separately
    if (c > 1.0) c = 1.0;
    return static_cast<uint8_t>(std::lround(255.0 * (1.0 - c)));
}

inline GreyImage toGrey(const CoverageImage& img) {
    GreyImage out(img.width, img.height);
    for (std::size_t i = 0; i < img.coverage.size(); ++i) out.pixels[i] = coverageToGrey(img.coverage[i]);
    return out;
}

}  // namespace gs
