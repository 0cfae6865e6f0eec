// Multi-channel SDF (thesis 3.2, Chlumský): the distance is the median of the three
// bilinearly filtered channels; MTSDF keeps the true distance in alpha and uses it when the
// glyph is minified.
//
// The filter is done here from textureGather, in float: filtering units that return 8-bit
// results (llvmpipe does) round each channel to 1/255 of the range before the median,
// which at 192 px moves edges by up to 0.05 px and costs about 0.15 grey RMSE.
in vec2 vUv;  // atlas texels
uniform sampler2D uField;
#include "field_common.glsl"
#include "output.glsl"

float median3(vec3 v) { return max(min(v.r, v.g), min(max(v.r, v.g), v.b)); }

// Bilinear filter of the four texels around uvTexels (clamped at the atlas edge like
// GL_CLAMP_TO_EDGE): textureGather returns them in the order (0,1), (1,1), (1,0), (0,0).
vec4 filteredChannels(vec2 uvTexels) {
    vec2 p = uvTexels - 0.5;
    vec2 f = fract(p);
    vec2 centre = (floor(p) + 1.0) / uAtlasSize;
    vec4 w = vec4((1.0 - f.x) * f.y, f.x * f.y, f.x * (1.0 - f.y), (1.0 - f.x) * (1.0 - f.y));
    vec4 c = vec4(dot(textureGather(uField, centre, 0), w), dot(textureGather(uField, centre, 1), w),
                  dot(textureGather(uField, centre, 2), w), 0.0);
#ifdef MTSDF
    c.a = dot(textureGather(uField, centre, 3), w);
#endif
    return c;
}

void main() {
    float tpp = texelsPerPixel(vUv);
    vec4 c = filteredChannels(vUv);
    float d = decodeTexels(median3(c.rgb));
#ifdef MTSDF
    // Minified, a pixel's ramp spans texels where the median (a pseudo-distance, square
    // around convex corners) is not the distance; from 1 to 2 texels a pixel the true
    // distance takes over.
    d = mix(d, decodeTexels(c.a), clamp(tpp - 1.0, 0.0, 1.0));
#endif
    writeCoverage(stepCoverage(d / tpp));
}
