// The Slug vertex: the attributes every vertex shader that draws with slug_common.glsl reads —
// position, em coordinate, the glyph's band header and band transform — declared once for the
// `slug` quads and the hybrids' batches. shaders/slug_vertex.glsl declares the same locations
// for GLSL; keep the two in step. It decides nothing about which pixels use Slug.
#pragma once
#include <vector>

#include "slug_bands.h"
#include "triangle_buffer.h"

namespace gs {

struct SlugVertex {
    float x, y;      // layout px, y down (location 0)
    float ex, ey;    // em, y up, relative to the glyph's curve origin (location 1)
    float glyph[4];  // band start, horizontal bands, vertical bands, dilation: 0 none, else 1 + the
                     // corner of the em box it sits on (bit 0 right, bit 1 top) (location 2)
    float band[4];   // band transform: scale x, y, offset x, y (location 3)
};

/// Locations 0–3; a vertex type that embeds a SlugVertex puts its own attributes from here on.
constexpr GLuint kSlugVertexLocations = 4;

/// The vertex at em point `em` of a glyph instance with its pen at `penPx` and `sizePx` per em.
/// The em coordinate it carries is `em` − the glyph's curve origin (SlugGlyphInfo::originEm), the
/// space of its curves and bands; `slug` null or empty: `em` itself and band fields zero (the
/// shader must not draw that primitive with Slug).
/// `dilateCorner` 0–3: the em-box corner the vertex sits on, to be moved out by half a pixel on
/// screen (shaders/slug_dilate.glsl); −1: not dilated.
SlugVertex slugVertex(Vec2 penPx, double sizePx, Vec2 em, const SlugGlyphInfo* slug, int dilateCorner = -1);

/// The attribute format of a SlugVertex that starts `offset` bytes into a larger vertex.
std::vector<VertexAttrib> slugVertexFormat(std::size_t offset = 0);

}  // namespace gs
