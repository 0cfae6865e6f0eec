// Multi-channel SDF (thesis 3.2, Chlumský): the distance is the median of the three
// bilinearly filtered channels; MTSDF keeps the true distance in alpha and mixes it in as the
// glyph is minified (msdf.mode=mtsdf from 1 to 2 texels a pixel, `mtsdf` where its settings say).
//
// Who filters (msdf.filter, mtsdf.filter):
//  - gather: the shader, in float, from textureGather: filtering units that return 8-bit
//    results (llvmpipe does) round each channel of an RGBA8 field to 1/255 of the range before
//    the median, which at 192 px moves edges by up to 0.05 px and costs about 0.15 grey RMSE;
//  - HARDWARE_FILTER: the texture unit, in one fetch. An RGBA16 field keeps 16 bits through
//    the filter; an RGBA8 one is rounded as above where the GPU rounds.
// Coverage from the distance: the linear step of field_common.glsl, or (BOX_STEP, mtsdf) the area
// of the pixel square inside the edge along the distance's screen gradient, and (FOOTPRINT) from
// a given minification four half-pixel squares, each with its own distance.
in vec2 vUv;  // atlas texels
uniform sampler2D uField;
#include "field_common.glsl"
#include "output.glsl"

float median3(vec3 v) { return max(min(v.r, v.g), min(max(v.r, v.g), v.b)); }

// Bilinear filter of the four texels around uvTexels (clamped at the atlas edge like
// GL_CLAMP_TO_EDGE): textureGather returns them in the order (0,1), (1,1), (1,0), (0,0).
vec4 gatheredChannels(vec2 uvTexels) {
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

#ifdef HARDWARE_FILTER
// Texture units place the sample between texels in fixed point (NVIDIA documents 8 fractional
// bits for CUDA's linear filtering): magnified to 8 px a texel or more, that is 1/32 px steps of
// edge position, so there the shader filters itself. An explicit level: the fetch may sit in a
// branch that not every pixel takes.
const float kGatherBelowTexelsPerPixel = 0.125;
vec4 filteredChannels(vec2 uvTexels, float tpp) {
    return tpp < kGatherBelowTexelsPerPixel ? gatheredChannels(uvTexels) : textureLod(uField, uvTexels / uAtlasSize, 0.0);
}
#else
vec4 filteredChannels(vec2 uvTexels, float tpp) { return gatheredChannels(uvTexels); }
#endif

#ifdef MTSDF
// From uBlendFrom texels a pixel, over uBlendWidth more, the true distance takes over (0: a switch).
uniform float uBlendFrom;
uniform float uBlendWidth;
float trueDistanceWeight(float tpp) {
    return uBlendWidth > 0.0 ? clamp((tpp - uBlendFrom) / uBlendWidth, 0.0, 1.0) : step(uBlendFrom, tpp);
}
#endif

// The distance at uvTexels, texels: the median, and for MTSDF the true distance mixed in.
float fieldDistance(vec2 uvTexels, float tpp) {
    vec4 c = filteredChannels(uvTexels, tpp);
    float d = decodeTexels(median3(c.rgb));
#ifdef MTSDF
    // Minified, a pixel's ramp spans texels where the median (a pseudo-distance, square
    // around convex corners) is not the distance; there the true distance takes over.
    d = mix(d, decodeTexels(c.a), trueDistanceWeight(tpp));
#endif
    return d;
}

#ifdef FOOTPRINT
// From uFootprintFrom texels a pixel the pixel is four half-pixel squares, each with its own
// distance and the box step at its scale: a footprint filter where one distance per pixel
// cannot tell a stem thinner than the pixel from a wide one. The edge's direction comes from
// the four distances themselves. Texels per pixel from coarse derivatives are one value per
// 2 × 2 quad where the GPU computes them once a quad (and constant over an upright or rotated
// glyph anyway), so a quad takes one branch and the derivatives in the other stay defined.
uniform float uFootprintFrom;

/// `dx`, `dy`: atlas texels per screen pixel along x and y.
float footprintCoverage(vec2 uvTexels, vec2 dx, vec2 dy, float tpp) {
    vec2 ax = 0.25 * dx, ay = 0.25 * dy;
    float d[4];
    for (int k = 0; k < 4; ++k)
        d[k] = 2.0 * fieldDistance(uvTexels + ax * ((k & 1) != 0 ? 1.0 : -1.0) + ay * ((k & 2) != 0 ? 1.0 : -1.0), tpp) / tpp;
    vec2 normal = vec2(d[1] + d[3] - d[0] - d[2], d[2] + d[3] - d[0] - d[1]);
    return 0.25 * (boxCoverage(d[0], normal) + boxCoverage(d[1], normal) + boxCoverage(d[2], normal) +
                   boxCoverage(d[3], normal));
}
#endif

void main() {
#ifdef FOOTPRINT
    vec2 dx = dFdxCoarse(vUv), dy = dFdyCoarse(vUv);
    float tppQuad = max(sqrt(0.5 * (dot(dx, dx) + dot(dy, dy))), 1e-6);
    if (tppQuad >= uFootprintFrom) {
        writeCoverage(footprintCoverage(vUv, dx, dy, tppQuad));
        return;
    }
#endif
    float tpp = texelsPerPixel(vUv);
    float distancePx = fieldDistance(vUv, tpp) / tpp;
#ifdef BOX_STEP
    // The edge's direction on screen from the distance's derivatives across the 2 × 2 quad.
    writeCoverage(boxCoverage(distancePx, vec2(dFdx(distancePx), dFdy(distancePx))));
#else
    writeCoverage(stepCoverage(distancePx));
#endif
}
