// Slug (thesis 4): one quad per glyph over its em box, dilated by half a pixel on screen.
#include "slug_vertex.glsl"

uniform mat4 uTransform;   // layout px → clip
uniform vec2 uViewport;    // px
uniform float uSizePx;     // layout px per em

out vec2 vEm;
flat out vec4 vGlyph;
flat out vec4 vBand;

#include "slug_dilate.glsl"

void main() {
    vec2 pos = aPos, em = aEm, outward;
    if (slugDilatedCorner(outward)) slugDilate(pos, em, outward, vec2(uSizePx, -uSizePx), uTransform, uViewport);
    vEm = em;
    vGlyph = aGlyph;
    vBand = aBand;
    gl_Position = uTransform * vec4(pos, 0.0, 1.0);
}
