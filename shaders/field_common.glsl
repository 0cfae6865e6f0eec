// Shared by the distance-field shaders: field units → screen pixels → coverage.
uniform vec2 uAtlasSize;   // texels
uniform float uSpread;     // texels; encoded 0..1 ↔ −spread..+spread (thesis 3.3)

// Texels per screen pixel from the texture-coordinate derivatives (rms of the two axes),
// so the anti-aliasing band stays one pixel wide at any scale or angle.
float texelsPerPixel(vec2 uvTexels) {
    vec2 dx = dFdx(uvTexels), dy = dFdy(uvTexels);
    return max(sqrt(0.5 * (dot(dx, dx) + dot(dy, dy))), 1e-6);
}

float decodeTexels(float encoded) { return (encoded - 0.5) * 2.0 * uSpread; }

// Linear step over one pixel (the thesis's choice, Fig. 3.2), or smoothstep.
float stepCoverage(float distancePx) {
#ifdef SMOOTH_STEP
    return smoothstep(-0.5, 0.5, distancePx);
#else
    return clamp(distancePx + 0.5, 0.0, 1.0);
#endif
}
