// Combined shading (thesis 5.4, Listing 5.2) and the error-driven hybrid: one quad per glyph;
// the field texture holds the SDF in R and a selector in G (corner distance) or, with
// HYBRID_ERROR, in G, B, A (measured-error masks at 1×, 2× and 4× the field resolution, picked
// by this pixel's scale). Slug where the selector exceeds 1/2, the SDF elsewhere.
uniform sampler2D uField;
#include "field_common.glsl"
#include "output.glsl"
#include "slug_common.glsl"
#include "hybrid_common.glsl"

void main() {
    // Everything that needs derivatives or implicit-LOD sampling comes before the branch.
    vec4 t = texture(uField, vUv / uAtlasSize);
    float tpp = texelsPerPixel(vUv);
    vec2 dx, dy;
    slugSteps(vEm, dx, dy);
#ifdef HYBRID_ERROR
    // Pixels per texel below √2 read the 1× mask, below √8 the 2× mask, above that the 4× mask.
    float ppt = 1.0 / tpp;
    float select = ppt < 1.41421356 ? t.g : (ppt < 2.82842712 ? t.b : t.a);
#else
    float select = t.g;
#endif
    if (select <= 0.5) {
        writeHybrid(stepCoverage(decodeTexels(t.r) / tpp), false);
        return;
    }
    writeHybrid(slugCoverage(vEm, dx, dy, SlugGlyph(int(vGlyph.x), ivec2(vGlyph.yz), vBand)), true);
}
