// The Slug part of hybrid-stencil and hybrid-tiles: slug_common.glsl's coverage on the corner
// triangles or tiles (thesis 5.2, 5.3).
#include "output.glsl"
#include "slug_common.glsl"
#include "hybrid_common.glsl"

void main() {
    vec2 dx, dy;
    slugSteps(vEm, dx, dy);
    writeHybrid(slugCoverage(vEm, dx, dy, SlugGlyph(int(vGlyph.x), ivec2(vGlyph.yz), vBand)), true);
}
