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

// The area of the pixel square inside a straight edge at signed distance distancePx from the
// pixel centre (inside positive) whose normal, in screen px, is `normal` (any length, any sign).
// The square projected onto the normal is the sum of two uniform widths a = |nx| and b = |ny|
// (a ≥ b): its cumulative distribution is linear over the middle a − b and quadratic over b at
// either end. The linear step is this for an edge along a pixel axis; at 45° it is off by up to
// 0.043 of coverage (11 grey levels).
float boxCoverage(float distancePx, vec2 normal) {
    float len = length(normal);
    if (!(len > 1e-6)) return stepCoverage(distancePx);  // a flat (clamped) field: no direction
    vec2 n = abs(normal) / len;
    float a = max(n.x, n.y), b = min(n.x, n.y);
    float outer = 0.5 * (a + b), inner = 0.5 * (a - b), x = abs(distancePx);
    float c = x >= outer ? 1.0 : x <= inner ? 0.5 + x / a : 1.0 - (outer - x) * (outer - x) / (2.0 * a * b);
    return distancePx >= 0.0 ? c : 1.0 - c;
}
