// Slug coverage (thesis 4, Lengyel 2017): the fractional winding number along a ray from the
// sample towards +x through the glyph's horizontal band, and towards +y through its vertical
// band, each crossing counted by how far into the pixel it lies. Data layout: core/slug_bands.h.
// It does not write the output; the caller decides (slug.frag, the hybrids).
//
// Options (defines): SLUG_AA_SS (three rays a direction, ±1/4 px), SLUG_AA_WA (weights from the
// slope at the nearest crossing), SLUG_AA_EXACT (the area inside the pixel's square, in closed
// form: slug_exact.glsl), none: the average of the two rays; SLUG_EVEN_ODD;
// SLUG_DEBUG (slugCost counts curves evaluated); SLUG_PLAIN (the thesis's band walk only: no
// cell shortcut, rays always towards +x and +y — the same coverage, for comparison).
// For timing experiments only (GS_SLUG_DEFINES, core/gl/slug_renderer.cpp): SLUG_HEADERS (the
// cell and both band headers fetched separately, as before the cells' inline texels: the same
// coverage), SLUG_FLOOR (a constant, no fetch: the cost of the quads alone, wrong coverage) and
// SLUG_EXACT_GENERAL_ONLY (exact without its line and monotone shortcuts: the same coverage).
//
// Beyond the thesis, by default: a pixel whose rays' footprint stays inside a cell that no curve
// meets takes the cell's winding number without walking any list (exact: every crossing would
// lie more than half a pixel away and count 0 or 1), and each ray runs the way (±x, ±y) the
// cell found to cross fewer curves — mirrored, a ray gives the same |winding| (the crossings of
// a closed outline along a whole line sum to zero).
uniform sampler2D uSlugCurves;   // RGBA16F or RGBA32F control points
uniform usampler2D uSlugBands;   // RG16UI headers (count, offset) and lists (texel x, y)
uniform usampler2D uSlugInline;  // RGBA32UI: each list entry's curve (packed halves, or floats over 2 texels)
uniform int uSlugInlineStride;   // texels an inline entry takes: 1 (precision 16) or 2 (32)
uniform float uSlugGrowEm;       // how far each band's lists reach past it, em (besides the overlap)

struct SlugGlyph {
    int bandStart;       // band texel (linear) of the first header
    ivec2 bandCount;     // (horizontal bands, vertical bands)
    vec4 bandTransform;  // band index = floor(em · xy + zw): x → vertical band, y → horizontal band
};

int slugCost = 0;             // curves evaluated by the last slugCoverage (SLUG_DEBUG)
bool slugNan = false;         // a counted root was not finite (SLUG_DEBUG): clamp and min would hide it
ivec2 slugBand = ivec2(0);    // (vertical band, horizontal band) of the last sample

// Texel i of a 4096-wide texture, row-major.
ivec2 slugTexel(int i) { return ivec2(i & 4095, i >> 12); }

// The control points (em) of the curve that list entry `entry` (a band texel) names.
void slugFetchCurve(int entry, out vec2 p0, out vec2 p1, out vec2 p2) {
#ifdef SLUG_PLAIN
    // The thesis's indirection: the entry names the curve's texels.
    ivec2 loc = ivec2(texelFetch(uSlugBands, slugTexel(entry), 0).xy);
    vec4 a = texelFetch(uSlugCurves, loc, 0);
    vec2 c = texelFetch(uSlugCurves, ivec2(loc.x + 1, loc.y), 0).xy;
#else
    // The same curve from the inline copy: one fetch, no dependent one.
    vec4 a;
    vec2 c;
    if (uSlugInlineStride == 1) {
        uvec4 q = texelFetch(uSlugInline, slugTexel(entry), 0);
        a = vec4(unpackHalf2x16(q.x), unpackHalf2x16(q.y));
        c = unpackHalf2x16(q.z);
    } else {
        ivec2 t = slugTexel(2 * entry);
        a = uintBitsToFloat(texelFetch(uSlugInline, t, 0));
        c = uintBitsToFloat(texelFetch(uSlugInline, ivec2(t.x + 1, t.y), 0).xy);
    }
#endif
    p0 = a.xy;
    p1 = a.zw;
    p2 = c;
}

// Which roots cross the ray (thesis Table 4.1 with the errata): the y-signs of the three control
// points index the table 0x2E74 with a 2-bit stride; bit 0 → t1 counts, bit 1 → t2 counts.
// Lengyel's classes make this exact in the signs alone, so curves sharing an end point agree.
uint slugRootCode(float y0, float y1, float y2) {
    uint shift = (y0 > 0.0 ? 2u : 0u) + (y1 > 0.0 ? 4u : 0u) + (y2 > 0.0 ? 8u : 0u);
    return (0x2E74u >> shift) & 3u;
}

// Rays of one direction: `w` sums crossings (up to 3 rays), `nearest` / `slope` the crossing
// closest to the sample in pixels and the curve's derivative there (x, y in pixels, for WA).
struct SlugRays {
    vec3 w;
    float nearest;
    vec2 slope;
};

// Roots of C_y(t) = a t² − 2b t + c (eq. 4.1 corrected): t1 = (b − √(b² − ac))/a where C_y falls
// through zero, t2 = (b + √(b² − ac))/a where it rises. A line (|a| tiny against |b|) has
// t = c/(2b). The discriminant is clamped at zero: classes C and F without real roots then get
// t1 = t2 = b/a, and their two contributions cancel exactly. Otherwise each root is taken in the
// form that does not cancel (t1 = c/(b + √·) for b ≥ 0) — that form equals (b − √·)/a only
// where the discriminant is not clamped, hence the separate case.
vec2 slugRoots(float a, float b, float c) {
    if (abs(a) <= 1e-6 * abs(b)) return vec2(c / (2.0 * b));
    float disc = b * b - a * c;
    if (disc <= 0.0) return vec2(b / a);
    float d = sqrt(disc);
    if (b >= 0.0) {
        float q = b + d;
        return vec2(c / q, q / a);
    }
    float q = b - d;
    return vec2(q / a, c / q);
}

// One curve, already translated so the sample is at the origin and swizzled so the ray runs
// along +x; `offsets` are the rays' heights (em). A crossing at x adds clamp(x·ppe + 1/2, 0, 1):
// 1 past half a pixel ahead, 0 half a pixel behind. Rising crossings count +1, falling −1
// (outer contours counter-clockwise, y up; a swizzled frame only flips the sign, which the fill
// rules ignore).
void slugCurve(vec2 p0, vec2 p1, vec2 p2, float ppe, vec3 offsets, int rays, bool swapped, vec2 slopeScale,
               inout SlugRays r) {
    float ay = p0.y - 2.0 * p1.y + p2.y, by = p0.y - p1.y;
    float ax = p0.x - 2.0 * p1.x + p2.x, bx = p0.x - p1.x;
    for (int k = 0; k < rays; ++k) {
        float o = offsets[k];
        uint code = slugRootCode(p0.y - o, p1.y - o, p2.y - o);
        if (code == 0u) continue;
        vec2 t = slugRoots(ay, by, p0.y - o);
        vec2 x = ((ax * t - 2.0 * bx) * t + p0.x) * ppe;  // crossings, px along the ray
        float cover = 0.0;
        if ((code & 1u) != 0u) cover -= clamp(x.x + 0.5, 0.0, 1.0);
        if (code > 1u) cover += clamp(x.y + 0.5, 0.0, 1.0);
#ifdef SLUG_DEBUG
        if (((code & 1u) != 0u && (isnan(x.x) || isinf(x.x))) || (code > 1u && (isnan(x.y) || isinf(x.y))))
            slugNan = true;
#endif
        r.w[k] += cover;
#ifdef SLUG_AA_WA
        // C'(t)/2 = (a t − b) per axis; kept for the crossing nearest to the sample.
        // Only real crossings: with the discriminant clamped (no real root) the vertex is not one.
        bool real = by * by - ay * (p0.y - o) > 0.0 || abs(ay) <= 1e-6 * abs(by);
        for (int j = 0; j < 2 && real; ++j) {
            bool counts = j == 0 ? (code & 1u) != 0u : code > 1u;
            float dist = abs(x[j]);
            if (counts && dist < r.nearest) {
                r.nearest = dist;
                vec2 s = vec2(ax * t[j] - bx, ay * t[j] - by);
                r.slope = (swapped ? s.yx : s) * slopeScale;
            }
        }
#endif
    }
}

// Walks `count` list entries from band texel `list`. `vertical`: the band is a column and the
// ray runs along y; `reverse`: towards −x / −y (the list sorted by ascending min).
void slugListRays(int list, int count, vec2 em, vec2 ppe, vec3 offsets, int rays, bool vertical,
                  bool reverse, inout SlugRays r) {
    vec2 e = vertical ? em.yx : em;
    float ppeRay = vertical ? ppe.y : ppe.x;
    vec2 mirror = vec2(reverse ? -1.0 : 1.0, 1.0);  // a reversed ray is a +x ray of the mirrored frame
    for (int i = 0; i < count; ++i) {
        vec2 c0, c1, c2;
        slugFetchCurve(list + i, c0, c1, c2);
        vec2 p0 = ((vertical ? c0.yx : c0) - e) * mirror;
        vec2 p1 = ((vertical ? c1.yx : c1) - e) * mirror;
        vec2 p2 = ((vertical ? c2.yx : c2) - e) * mirror;
        // Early exit: lists are sorted by descending max along the ray, so once a curve lies
        // wholly more than half a pixel behind the sample, so do all that follow.
        if (max(max(p0.x, p1.x), p2.x) * ppeRay < -0.5) break;
#ifdef SLUG_DEBUG
        ++slugCost;
#endif
        slugCurve(p0, p1, p2, ppeRay, offsets, rays, vertical, ppe, r);
    }
}

// The same through a band's header (count, offset); `reverse` takes the list that follows.
void slugBandRays(int header, int bandStart, vec2 em, vec2 ppe, vec3 offsets, int rays, bool vertical,
                  bool reverse, inout SlugRays r) {
    uvec2 h = texelFetch(uSlugBands, slugTexel(header), 0).xy;
    int list = bandStart + int(h.y) + (reverse ? int(h.x) : 0);
    slugListRays(list, int(h.x), em, ppe, offsets, rays, vertical, reverse, r);
}

// Coverage of a winding number: nonzero (|w| clamped) or even-odd (distance to the nearest even).
float slugFill(float w) {
#ifdef SLUG_EVEN_ODD
    float a = abs(w);
    return min(abs(a - 2.0 * floor(0.5 * a + 0.5)), 1.0);
#else
    return min(abs(w), 1.0);
#endif
}

#ifdef SLUG_AA_EXACT
#include "slug_exact.glsl"
#endif

/// The em steps of one pixel along the screen's x and y at `em`, for slugCoverage; call it in
/// uniform control flow. Exact needs the two steps themselves, per pixel (fine derivatives: in a
/// perspective view a 2 × 2 quad's shared difference would tilt the footprint); the rays need
/// only fwidth = |dx| + |dy|.
void slugSteps(vec2 em, out vec2 dx, out vec2 dy) {
#ifdef SLUG_AA_EXACT
    dx = dFdxFine(em);
    dy = dFdyFine(em);
#else
    dx = dFdx(em);
    dy = dFdy(em);
#endif
}

/// Coverage in [0, 1] of the pixel at em point `em` whose screen steps are `dx`, `dy` em (slugSteps).
float slugCoverage(vec2 em, vec2 dx, vec2 dy, SlugGlyph g) {
#ifdef SLUG_AA_EXACT
    return slugExactCoverage(em, dx, dy, g);
#else
    vec2 emPerPixel = abs(dx) + abs(dy);  // fwidth(em)
    vec2 ppe = 1.0 / max(emPerPixel, vec2(1e-12));
    vec2 band = clamp(floor(em * g.bandTransform.xy + g.bandTransform.zw), vec2(0.0), vec2(g.bandCount.yx - 1));
    slugBand = ivec2(band);
    slugCost = 0;
    slugNan = false;
#ifdef SLUG_AA_SS
    // Three rays a direction, the outer ones a quarter pixel to either side (bands were grown
    // by half a pixel at slug.ss_min_px so their lists hold for these rays too).
    const int rays = 3;
    vec3 offX = vec3(0.0, -0.25, 0.25) * emPerPixel.y;
    vec3 offY = vec3(0.0, -0.25, 0.25) * emPerPixel.x;
    const float reach = 0.57;  // √(0.5² + 0.25²): the farthest point an offset ray counts, px
#else
    const int rays = 1;
    vec3 offX = vec3(0.0), offY = vec3(0.0);
    const float reach = 0.51;  // half a pixel along the ray, and a margin
#endif
    SlugRays rx = SlugRays(vec3(0.0), 1e30, vec2(0.0));
    SlugRays ry = SlugRays(vec3(0.0), 1e30, vec2(0.0));
    int hHeader = g.bandStart + slugBand.y;
    int vHeader = g.bandStart + g.bandCount.x + slugBand.x;
    int cellIndex = g.bandStart + g.bandCount.x + g.bandCount.y + slugBand.y * g.bandCount.y + slugBand.x;
#ifdef SLUG_FLOOR
    return 0.5 + 0.0 * float(hHeader + vHeader + cellIndex);  // keeps the band arithmetic
#endif
#if defined(SLUG_PLAIN)
    // The thesis's walk: both band headers, rays towards +x and +y.
    slugBandRays(hHeader, g.bandStart, em, ppe, offX, rays, false, false, rx);
    slugBandRays(vHeader, g.bandStart, em, ppe, offY, rays, true, false, ry);
#elif defined(SLUG_HEADERS)
    uvec2 cell = texelFetch(uSlugBands, slugTexel(cellIndex), 0).xy;
    uint code = cell.x >> 2;
    if (code != 0x3FFFu && unpackHalf2x16(cell.y).x * min(ppe.x, ppe.y) > reach)
        return slugFill(float(int(code) - 8192));
    slugBandRays(hHeader, g.bandStart, em, ppe, offX, rays, false, (cell.x & 1u) != 0u, rx);
    slugBandRays(vHeader, g.bandStart, em, ppe, offY, rays, true, (cell.x & 2u) != 0u, ry);
#else
    // The cell's inline texel (core/slug_bands.h): x = the cell (R = reverse x | reverse y << 1 |
    // (winding + 8192, or 0x3FFF where curves are) << 2; G = half-float distance to the nearest
    // curve, em), y / z = where the horizontal / vertical lists start, already turned the way the
    // cell chose, w = their lengths. One fetch, then the curves.
    uvec4 cell = texelFetch(uSlugInline, slugTexel(cellIndex * uSlugInlineStride), 0);
    uint code = (cell.x & 0xFFFFu) >> 2;
    if (code != 0x3FFFu && unpackHalf2x16(cell.x >> 16).x * min(ppe.x, ppe.y) > reach)
        return slugFill(float(int(code) - 8192));
    slugListRays(int(cell.y), int(cell.w & 0xFFFFu), em, ppe, offX, rays, false, (cell.x & 1u) != 0u, rx);
    slugListRays(int(cell.z), int(cell.w >> 16), em, ppe, offY, rays, true, (cell.x & 2u) != 0u, ry);
#endif
#if defined(SLUG_AA_SS)
    return (slugFill(rx.w.x) + slugFill(rx.w.y) + slugFill(rx.w.z) + slugFill(ry.w.x) + slugFill(ry.w.y) +
            slugFill(ry.w.z)) / 6.0;
#elif defined(SLUG_AA_WA)
    // Eq. 4.4 corrected: the horizontal ray is exact for a vertical edge, so it gets the weight
    // |C'y| / (|C'x| + |C'y|); a zero derivative (no crossing) falls back to the average.
    vec2 s = abs(rx.nearest <= ry.nearest ? rx.slope : ry.slope);
    float sum = s.x + s.y;
    float wx = sum > 0.0 ? s.y / sum : 0.5;
    return wx * slugFill(rx.w.x) + (1.0 - wx) * slugFill(ry.w.x);
#else
    return 0.5 * (slugFill(rx.w.x) + slugFill(ry.w.x));  // eq. 4.2
#endif
#endif  // SLUG_AA_EXACT
}
