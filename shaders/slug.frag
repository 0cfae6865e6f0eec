// Slug (thesis 4): coverage from the glyph's curves, or a debug colour (curves evaluated, bands).
in vec2 vEm;
flat in vec4 vGlyph;
flat in vec4 vBand;
#include "slug_common.glsl"
#include "output.glsl"

#ifdef SLUG_DEBUG
uniform int uDebug;  // 1: cost heat map, 2: band index, 3: probe (raw coverage, NaN flag, cost) for tests

// Black → blue → green → yellow → red → white over 0, 4, 8, 16, 32, 64+ curves.
vec3 slugHeat(int n) {
    float t = clamp(log2(float(n) + 1.0) / 6.0, 0.0, 1.0) * 5.0;
    vec3 c[6] = vec3[6](vec3(0, 0, 0), vec3(0, 0, 1), vec3(0, 0.8, 0), vec3(1, 1, 0), vec3(1, 0, 0), vec3(1, 1, 1));
    int i = min(int(t), 4);
    return mix(c[i], c[i + 1], t - float(i));
}
#endif

void main() {
    vec2 dx, dy;
    slugSteps(vEm, dx, dy);
    SlugGlyph g = SlugGlyph(int(vGlyph.x), ivec2(vGlyph.yz), vBand);
    float coverage = slugCoverage(vEm, dx, dy, g);
#ifdef SLUG_DEBUG
    if (uDebug == 1) {
        fragColor = vec4(mix(slugHeat(slugCost), vec3(1.0), 0.25 * clamp(coverage, 0.0, 1.0)), 1.0);
        return;
    }
    if (uDebug == 3) {
        fragColor = vec4(coverage, (slugNan || isnan(coverage)) ? 1.0 : 0.0, float(slugCost), 1.0);
        return;
    }
    if (uDebug == 2) {
        // Alternating tints per horizontal band and per vertical band; the glyph darkens them.
        vec3 tint = vec3((slugBand.y & 1) != 0 ? 0.55 : 0.85, (slugBand.x & 1) != 0 ? 0.55 : 0.85,
                         ((slugBand.x + slugBand.y) % 3) == 0 ? 0.95 : 0.7);
        fragColor = vec4(tint * (1.0 - 0.7 * clamp(coverage, 0.0, 1.0)), 1.0);
        return;
    }
#endif
    writeCoverage(coverage);
}
