#include "slug_vertex.h"

#include <cstddef>

namespace gs {

SlugVertex slugVertex(Vec2 penPx, double sizePx, Vec2 em, const SlugGlyphInfo* slug, int dilateCorner) {
    SlugVertex v{};
    v.x = static_cast<float>(penPx.x + em.x * sizePx);
    v.y = static_cast<float>(penPx.y - em.y * sizePx);
    const Vec2 rel = slug && !slug->empty ? em - slug->originEm : em;
    v.ex = static_cast<float>(rel.x);
    v.ey = static_cast<float>(rel.y);
    if (slug && !slug->empty) {
        v.glyph[0] = static_cast<float>(slug->bandStart);
        v.glyph[1] = static_cast<float>(slug->hbands);
        v.glyph[2] = static_cast<float>(slug->vbands);
        v.band[0] = slug->bandScaleX;
        v.band[1] = slug->bandScaleY;
        v.band[2] = slug->bandOffsetX;
        v.band[3] = slug->bandOffsetY;
    }
    v.glyph[3] = static_cast<float>(dilateCorner + 1);
    return v;
}

std::vector<VertexAttrib> slugVertexFormat(std::size_t offset) {
    return {{0, 2, offset + offsetof(SlugVertex, x)},
            {1, 2, offset + offsetof(SlugVertex, ex)},
            {2, 4, offset + offsetof(SlugVertex, glyph)},
            {3, 4, offset + offsetof(SlugVertex, band)}};
}

}  // namespace gs
