// The hybrids' vertex shader (thesis 5): one layout for SDF quads, Slug triangles and tiles —
// the Slug vertex (slug_vertex.glsl) plus the field atlas coordinate.
// A glyph's single quad (its exact em box) is dilated by half a pixel on screen, as Slug's is,
// so it covers the anti-aliased fringe without drawing the field's padding.
#include "slug_vertex.glsl"
layout(location = 4) in vec2 aUv;     // field atlas texels

uniform mat4 uTransform;   // layout px → clip
uniform vec2 uViewport;    // px
uniform float uSizePx;     // layout px per em
uniform float uFieldRes;   // field texels per em (atlas texels move with em)

out vec2 vUv;
out vec2 vEm;
flat out vec4 vGlyph;
flat out vec4 vBand;

#include "slug_dilate.glsl"

void main() {
    vec2 pos = aPos, em = aEm, uv = aUv, outward;
    if (slugDilatedCorner(outward)) {
        vec2 em0 = em;
        slugDilate(pos, em, outward, vec2(uSizePx, -uSizePx), uTransform, uViewport);
        uv += (em - em0) * uFieldRes;
    }
    vUv = uv;
    vEm = em;
    vGlyph = vec4(aGlyph.xyz, 0.0);
    vBand = aBand;
    gl_Position = uTransform * vec4(pos, 0.0, 1.0);
}
