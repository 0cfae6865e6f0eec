// Slug (thesis 4): one quad per glyph over its em box, dilated by half a pixel on screen.
layout(location = 0) in vec2 aPos;    // layout px of a box corner, y down
layout(location = 1) in vec2 aEm;     // em coordinate of that corner, y up
layout(location = 2) in vec4 aGlyph;  // band start, horizontal bands, vertical bands, corner (bit 0 right, bit 1 top)
layout(location = 3) in vec4 aBand;   // band transform (scale x, y, offset x, y)

uniform mat4 uTransform;   // layout px → clip
uniform vec2 uViewport;    // px
uniform float uSizePx;     // layout px per em

out vec2 vEm;
flat out vec4 vGlyph;
flat out vec4 vBand;

#include "slug_dilate.glsl"

void main() {
    int corner = int(aGlyph.w);
    vec2 outward = vec2((corner & 1) != 0 ? 1.0 : -1.0, (corner & 2) != 0 ? 1.0 : -1.0);
    vec2 pos = aPos, em = aEm;
    slugDilate(pos, em, outward, vec2(uSizePx, -uSizePx), uTransform, uViewport);
    vEm = em;
    vGlyph = aGlyph;
    vBand = aBand;
    gl_Position = uTransform * vec4(pos, 0.0, 1.0);
}
