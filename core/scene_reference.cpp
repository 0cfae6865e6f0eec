#include "scene_reference.h"

namespace gs {

void rasterizeScene(const Font& font, const std::vector<PlacedOutline>& glyphs, double sizePx,
                    const PointTransform& layoutToImage, double maxScale, CoverageImage& image) {
    Polygons polys;
    for (const auto& g : glyphs) {
        auto glyph = font.glyph(g.glyph);
        if (!glyph.ok() || glyph.value()->outline.empty()) continue;
        Vec2 pen = g.penPx;
        PointTransform t = [&layoutToImage, pen, sizePx](Vec2 p) {
            return layoutToImage(Vec2(pen.x + sizePx * p.x, pen.y - sizePx * p.y));
        };
        appendFlattened(glyph.value()->outline, t, sizePx * maxScale, kReferenceTolerancePx, polys);
    }
    rasterizePolygons(polys, image);
}

}  // namespace gs
