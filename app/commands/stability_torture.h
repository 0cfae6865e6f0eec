// The synthetic torture outlines of `stability` (docs/protocols.md "Stability"): hair-thin stems, 1° spikes,
// overlapping and duplicated contours, coincident and collinear control points, and horizontal
// tangents exactly on pixel-centre rows. Geometry only; it renders and measures nothing.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "font_loader.h"

namespace gs::cli {

struct TortureCase {
    std::string name;        // e.g. "spike-1deg"
    std::string description;
    uint32_t glyph = 0;      // index in tortureFont()
};

/// The sizes at which the pixel-centre-row case is exact: its coordinates are odd multiples of
/// 1/32 em, which land on pixel centres at 16 and 48 px per em with an integer pen.
const std::vector<double>& tortureSizesPx();

/// A synthetic font holding one glyph per case (outer contours counter-clockwise, y up).
std::shared_ptr<Font> tortureFont();
const std::vector<TortureCase>& tortureCases();

}  // namespace gs::cli
