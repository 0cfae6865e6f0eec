// The field methods' vertex shader for quads of the outline's box (mtsdf): each corner moves out
// by half a pixel on screen (slug_dilate.glsl), so the quad covers the anti-aliased fringe and
// not the field's padding, and the atlas coordinate moves with it. Never past the field's own
// texels: where half a pixel is more than the padding (strongly minified, grazing views) the
// corner goes to the padding's edge, i.e. the whole field's quad.
layout(location = 0) in vec2 aPos;    // layout px, y down: a corner of the outline's box
layout(location = 1) in vec2 aUv;     // field atlas texels of that corner
layout(location = 2) in vec4 aExtra;  // (±1, ±1): em directions away from the box; padding, em

uniform mat4 uTransform;   // layout px → clip
uniform vec2 uViewport;    // px
uniform float uSizePx;     // layout px per em
uniform float uFieldRes;   // field texels per em

out vec2 vUv;
flat out vec4 vExtra;

#include "slug_dilate.glsl"

void main() {
    vec2 pos = aPos, em = vec2(0.0);
    vec2 layoutPerEm = vec2(uSizePx, -uSizePx);
    slugDilate(pos, em, aExtra.xy, layoutPerEm, uTransform, uViewport);
    if (abs(em.x) > aExtra.z || abs(em.y) > aExtra.z) {
        em = aExtra.xy * aExtra.z;
        pos = aPos + em * layoutPerEm;
    }
    vUv = aUv + em * uFieldRes;
    vExtra = aExtra;
    gl_Position = uTransform * vec4(pos, 0.0, 1.0);
}
