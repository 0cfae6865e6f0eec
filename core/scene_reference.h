// The exact reference of a whole scene of placed glyphs under any layout → image mapping
// (rotation, perspective): all glyphs flattened into one polygon set, nonzero, exact area.
#pragma once
#include <functional>
#include <vector>

#include "coverage_image.h"
#include "font_loader.h"
#include "reference_rasterizer.h"

namespace gs {

struct PlacedOutline {
    uint32_t glyph = 0;
    Vec2 penPx{0.0};  // layout px
};

/// `layoutToImage` maps layout px (y down) to image px; `maxScale` bounds its local
/// magnification (1 for the identity), so curves are flattened finely enough.
void rasterizeScene(const Font& font, const std::vector<PlacedOutline>& glyphs, double sizePx,
                    const PointTransform& layoutToImage, double maxScale, CoverageImage& image);

}  // namespace gs
