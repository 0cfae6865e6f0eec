// The speed-vs-accuracy chart (issue 7): GPU time relative to the atlas (log) against the static
// RMSE, and beside it against the error under motion; one line per method variant through its
// sizes, Pareto-optimal points marked, axes, ticks, labels and a legend. Drawn into an RGB buffer
// by our own primitives, text by the exact rasterizer. It reads no files and writes none.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "chart_data.h"
#include "font_loader.h"

namespace gs {

struct RgbImage {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;  // RGB, row-major, top row first
    std::array<uint8_t, 3> at(int x, int y) const {
        std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
        return {pixels[i], pixels[i + 1], pixels[i + 2]};
    }
};

struct ChartStyle {
    int width = 1800, height = 760;
};

/// The colour of series `index` (cycled): also what the legend shows.
std::array<uint8_t, 3> chartColour(int index);

/// A point is Pareto-optimal at its size when no other variant at that size is at least as fast
/// and as accurate and better in one. Returns one flag per point, series by series.
std::vector<std::vector<bool>> paretoAtSize(const std::vector<ChartSeries>& series);

/// Draws both panels and the legend; labels in `labelFont` (Open Sans from fonts/ in the CLI).
RgbImage renderChart(const ChartData& data, const Font& labelFont, const ChartStyle& style = {});

}  // namespace gs
