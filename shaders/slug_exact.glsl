// Slug's `exact` anti-aliasing (ours, beyond thesis 4.2.1): the pixel's coverage is the area of
// the outline inside the pixel's square, integrated in closed form from the band's quadratics,
// where the other modes estimate it from one-dimensional rays. Included by slug_common.glsl with
// SLUG_AA_EXACT; core/slug_exact.cpp is the same maths in double (the CPU model and its tests).
// It does not find a glyph's bands or write the output (slug_common.glsl, the callers do).
//
// 1. Area from crossings. With the ray towards +x, the winding number of a point p is
//    w(p) = Σ over the curves' crossings right of p of ±1 (+1 rising, −1 falling). The pixel's
//    footprint S holds ∫∫_S w dA; swapping sum and integral, each curve adds, for every height y it
//    passes, the length of S's chord at y that lies left of the curve's point x(y):
//        ∫∫_S w dA = Σ_curves ∫ ℓ(x(t), y(t)) y′(t) dt,   ℓ(x, y) = clamp(x − L(y), 0, R(y) − L(y)),
//    where the chord at height y runs from L(y) to R(y). y′(t) dt carries the direction's sign, so a
//    curve that turns in y needs no special case. Coverage = ∫∫_S w / |S| when w ∈ {0, 1}: nonzero
//    takes min(|·|, 1) (exact wherever a pixel holds no winding 0 and 2 together), even-odd the
//    distance to the nearest even number (exact where it holds two neighbouring windings only).
//    Outer contours of either direction only flip the sign, which both rules ignore.
//
// 2. The footprint. In the frame (em − centre) / fwidth(em) (per axis) the pixel's square is the
//    parallelogram ±a ± b, a and b half the em steps along the screen's x and y: exact for an
//    affine view, the tangent map of a perspective one (the error is the footprint's curvature).
//    Its x and y extents are ±½. Curves mapped by this affine frame stay quadratics, and horizontal
//    lines stay horizontal, so the band lists (curves meeting a range of em y) still hold for rays
//    along the frame's x. With a.y ≥ b.y ≥ 0 (flip and swap; ±a ± b is the same set) the vertices
//    are B = −a − b (lowest), Q = b − a, P = a − b and T = a + b (highest), at heights −H, −h, h, H
//    (H = a.y + b.y, h = a.y − b.y). Between consecutive heights each chord end is one straight
//    side: L(y) = mL y + kL, R(y) = mR y + kR (slugFootprint). Upright, b is horizontal: one slab.
//
// 3. One slab, one curve. For lines L ≤ R, clamp(x − L, 0, R − L) = r(x − L) − r(x − R) with the
//    ramp r(z) = max(z, 0). The curve's part within the slab's heights [y0, y1]: with
//    y(t) = a t² − 2b t + p0 (a = p0 − 2p1 + p2, b = p0 − p1) and roots t1(Y) (falling through Y)
//    and t2(Y) (rising), it is t ∈ [t1(y1), t1(y0)] (the falling branch, from y1 down to y0) and
//    [t2(y0), t2(y1)] (the rising one), clamped to [0, 1]. A clamped discriminant puts both roots
//    at the vertex, which is that branch's end, so a level beyond the extremum needs no case; a
//    line has one branch, the other gets an empty interval (slugExactRoots).
//
// 4. A piece. Each interval [t0, t1] is a quadratic of its own (de Casteljau / blossom):
//    q0 = C(t0), q2 = C(t1), q1 = q0 + (t1 − t0) C′(t0)/2. Its coordinates are near the pixel,
//    so the polynomial below stays accurate for curves hundreds of pixels long. For a side
//    x = m y + k let D(u) = x(u) − m y(u) − k = A u² − 2B u + C (the piece sheared: A, B, C from
//    the sheared control points) and y′(u) = 2(Ay u − By). Then
//        F(u) = ∫₀ᵘ D y′ = ½A·Ay u⁴ − ⅔(A·By + 2B·Ay) u³ + (2B·By + C·Ay) u² − 2C·By u,
//    and ∫ r(D) y′ = ∫ over {D > 0}. With the falling root u1 and the rising root u2 of D, that
//    set is [0, u1] ∪ [u2, 1] when D is convex (A > 0), [u2, u1] when concave, so
//        ∫₀¹ r(D) y′ du = F(u1) − F(u2) + (A > 0 ? F(1) : 0)        (u clamped to [0, 1]);
//    a line counts as convex with its missing root at the end that empties its interval.
//
// 5. Shortcuts, all exact. A curve whose control points lie left of L adds 0 (r(x − L) = 0 on
//    its hull); right of R it adds ∫ (R − L) dy between its clamped end heights, an exact
//    differential, whatever it does in between. A curve left of the footprint's leftmost point
//    (x ≤ −½ on every control point) adds 0 in every slab: the lists run by descending maximum x,
//    so the walk stops there (the same rule as the rays', with −½ for the footprint's reach).
//
// 6. Bands. The lists are grown by half a pixel at slug.ss_min_px (as for ss), so from that
//    size on an upright pixel's heights lie within its centre band's reach: one list. Where
//    they do not (smaller sizes, rotated views near a boundary), the integral is additive over
//    heights: each band the footprint meets integrates only its own heights, cut at the band
//    boundaries, which neighbours compute from one expression (every list holds the curves
//    meeting its band): no curve counts twice and none is missed, at any size. Growing beats
//    always cutting: measured on Open Sans (test CurvesWalkedPerPixelBesideWa, llvmpipe), curves
//    walked per pixel at 12 / 24 / 48 / 96 / 192 px are 2.66 / 2.51 / 2.53 / 2.53 / 2.50 grown
//    against 5.46 / 3.48 / 2.71 / 2.24 / 2.02 cut (WA's two rays: 3.51 / 3.29 / 3.42 / 3.41 /
//    3.41). Cost per pixel: the curves walked (those right of the footprint, each a compare and
//    the clipped height) plus, for the few that meet its bounds, two y roots and per piece (at
//    most two) and side one x root and two quartics; three slabs a pixel in a rotated view.

struct SlugSlab {
    vec2 y;      // heights y0 < y1 (frame)
    vec4 sides;  // (mL, kL, mR, kR): the chord from x = mL y + kL to x = mR y + kR
};

// Roots of a t² − 2b t + c: (falling, rising), the discriminant clamped at zero (both at the vertex
// b / a without real roots). A line (|a| tiny against |b|) has its root c / (2b) on its one branch
// and 0 (rising line: falling branch) or 1 (falling line: rising branch) on the other, which makes
// that branch's interval empty in steps 3 and 4. c / q and q / a: the forms that do not cancel.
vec2 slugExactRoots(float a, float b, float c) {
    if (abs(a) <= 1e-6 * abs(b)) {
        float t = c / (2.0 * b);
        return b < 0.0 ? vec2(0.0, t) : vec2(t, 1.0);
    }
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

// Step 4: ∫₀¹ r(x(u) − m y(u) − k) y′(u) du of the piece q0, q1, q2, side (m, k).
float slugRampArea(vec2 q0, vec2 q1, vec2 q2, vec2 side) {
    float x0 = q0.x - side.x * q0.y - side.y;
    float x1 = q1.x - side.x * q1.y - side.y;
    float x2 = q2.x - side.x * q2.y - side.y;
    if (max(max(x0, x1), x2) <= 0.0) return 0.0;
    float A = x0 - 2.0 * x1 + x2, B = x0 - x1;
    float Ay = q0.y - 2.0 * q1.y + q2.y, By = q0.y - q1.y;
    // F(u) = u (k.x + u (k.y + u (k.z + u k.w)))
    vec4 k = vec4(-2.0 * x0 * By, 2.0 * B * By + x0 * Ay, -(2.0 / 3.0) * (A * By + 2.0 * B * Ay), 0.5 * A * Ay);
    float F1 = k.x + k.y + k.z + k.w;
    if (min(min(x0, x1), x2) >= 0.0) return F1;
    vec2 u = clamp(slugExactRoots(A, B, x0), 0.0, 1.0);
    vec2 F = u * (k.x + u * (k.y + u * (k.z + u * k.w)));
    bool convex = A > 0.0 || abs(A) <= 1e-6 * abs(B);
    return F.x - F.y + (convex ? F1 : 0.0);
}

// Steps 3 and 5: the curve's share of ∫∫ w over one slab (frame coordinates).
float slugSlabArea(vec2 p0, vec2 p1, vec2 p2, SlugSlab s) {
    float ylo = min(min(p0.y, p1.y), p2.y), yhi = max(max(p0.y, p1.y), p2.y);
    if (yhi <= s.y.x || ylo >= s.y.y || !(s.y.y > s.y.x)) return 0.0;
    vec3 xs = vec3(p0.x, p1.x, p2.x), ys = vec3(p0.y, p1.y, p2.y);
    vec3 dL = xs - s.sides.x * ys - s.sides.y;
    if (max(max(dL.x, dL.y), dL.z) <= 0.0) return 0.0;
    vec3 dR = xs - s.sides.z * ys - s.sides.w;
    if (min(min(dR.x, dR.y), dR.z) >= 0.0) {
        // Wholly right of the chord: ∫ (R − L) dy = [½(mR − mL) y² + (kR − kL) y] between the ends.
        vec2 e = clamp(vec2(p0.y, p2.y), s.y.x, s.y.y);
        vec2 W = (0.5 * (s.sides.z - s.sides.x) * e + (s.sides.w - s.sides.y)) * e;
        return W.y - W.x;
    }
    vec2 a = p0 - 2.0 * p1 + p2, b = p0 - p1;
    vec2 r0 = slugExactRoots(a.y, b.y, p0.y - s.y.x), r1 = slugExactRoots(a.y, b.y, p0.y - s.y.y);
    vec4 span = clamp(vec4(r1.x, r0.x, r0.y, r1.y), 0.0, 1.0);  // [falling piece], [rising piece]
    float sum = 0.0;
    for (int j = 0; j < 2; ++j) {
        float t0 = j == 0 ? span.x : span.z, t1 = j == 0 ? span.y : span.w;
        if (!(t1 > t0)) continue;
        vec2 q0 = (a * t0 - 2.0 * b) * t0 + p0;
        vec2 q2 = (a * t1 - 2.0 * b) * t1 + p0;
        vec2 q1 = q0 + (t1 - t0) * (a * t0 - b);
        sum += slugRampArea(q0, q1, q2, s.sides.xy) - slugRampArea(q0, q1, q2, s.sides.zw);
    }
    return sum;
}

// Step 2: the slabs of the footprint ±a ± b; returns how many (0: degenerate). `area`: |S|,
// `left`: its smallest x.
int slugFootprint(vec2 a, vec2 b, out SlugSlab slabs[3], out float area, out float left) {
    if (a.y < 0.0) a = -a;
    if (b.y < 0.0) b = -b;
    if (a.y < b.y) {
        vec2 t = a;
        a = b;
        b = t;
    }
    area = 4.0 * abs(a.x * b.y - a.y * b.x);
    left = -(abs(a.x) + abs(b.x));
    slabs[0] = slabs[1] = slabs[2] = SlugSlab(vec2(0.0), vec4(0.0));
    if (!(a.y > 0.0) || !(area > 0.0)) return 0;
    float H = a.y + b.y, h = a.y - b.y, ma = a.x / a.y;
    vec2 B = -a - b, T = a + b, Q = b - a;
    int n = 0;
    if (h > 0.0) {
        // Middle: both sides along a, one through B (to P), one through Q (to T).
        float k1 = B.x + ma * H, k2 = Q.x + ma * h;
        slabs[n++] = SlugSlab(vec2(-h, h), vec4(ma, min(k1, k2), ma, max(k1, k2)));
    }
    if (b.y > 0.0) {
        // Below Q the sides leave B (the smaller slope on the left); above P they meet at T
        // (the larger slope on the left).
        float mb = b.x / b.y, lo = min(ma, mb), hi = max(ma, mb);
        slabs[n++] = SlugSlab(vec2(-H, -h), vec4(lo, B.x + lo * H, hi, B.x + hi * H));
        slabs[n++] = SlugSlab(vec2(h, H), vec4(hi, T.x - hi * H, lo, T.x - lo * H));
    }
    return n;
}

// Walks `count` entries of a horizontal band's list from texel `list`, integrating the heights
// `range` (frame) of the footprint's slabs. `em`: the centre; `scale` = 1 / fwidth(em); `mirror`:
// −1 for a list sorted for rays towards −x (the frame mirrored, so it runs towards +x).
float slugExactList(int list, int count, vec2 em, vec2 scale, float mirror, SlugSlab slabs[3], int n, vec2 range,
                    float left) {
    SlugSlab cut[3];
    for (int k = 0; k < 3; ++k)
        cut[k] = SlugSlab(vec2(max(slabs[k].y.x, range.x), min(slabs[k].y.y, range.y)), slabs[k].sides);
    vec2 f = vec2(mirror, 1.0) * scale;
    float sum = 0.0;
    for (int i = 0; i < count; ++i) {
        vec2 c0, c1, c2;
        slugFetchCurve(list + i, c0, c1, c2);
        vec2 p0 = (c0 - em) * f, p1 = (c1 - em) * f, p2 = (c2 - em) * f;
        if (max(max(p0.x, p1.x), p2.x) <= left) break;  // step 5: so is every curve after it
#ifdef SLUG_DEBUG
        ++slugCost;
#endif
        float ylo = min(min(p0.y, p1.y), p2.y), yhi = max(max(p0.y, p1.y), p2.y);
        if (yhi <= range.x || ylo >= range.y) continue;
        for (int k = 0; k < n; ++k) sum += slugSlabArea(p0, p1, p2, cut[k]);
    }
    return sum;
}

/// Coverage in [0, 1] of the pixel at em point `em` whose screen steps are `dx`, `dy` em.
float slugExactCoverage(vec2 em, vec2 dx, vec2 dy, SlugGlyph g) {
    vec2 fw = abs(dx) + abs(dy);
    vec2 scale = 1.0 / max(fw, vec2(1e-12));
    vec2 band = clamp(floor(em * g.bandTransform.xy + g.bandTransform.zw), vec2(0.0), vec2(g.bandCount.yx - 1));
    slugBand = ivec2(band);
    slugCost = 0;
    slugNan = false;
    float mirror = 1.0;
    int centreList = -1, centreCount = 0;
#ifndef SLUG_PLAIN
    // The cell's inline texel (slug_common.glsl): no curve within the footprint's farthest corner
    // means the cell's winding number everywhere in it; else the centre band's list, turned the
    // way the cell chose.
    int cellIndex = g.bandStart + g.bandCount.x + g.bandCount.y + slugBand.y * g.bandCount.y + slugBand.x;
    uvec4 cell = texelFetch(uSlugInline, slugTexel(cellIndex * uSlugInlineStride), 0);
    uint code = (cell.x & 0xFFFFu) >> 2;
    float reach = 0.5 * max(length(dx + dy), length(dx - dy));
    if (code != 0x3FFFu && unpackHalf2x16(cell.x >> 16).x > reach) return slugFill(float(int(code) - 8192));
    mirror = (cell.x & 1u) != 0u ? -1.0 : 1.0;
    centreList = int(cell.y);
    centreCount = int(cell.w & 0xFFFFu);
#endif
    SlugSlab slabs[3];
    float area, left;
    vec2 m = vec2(mirror, 1.0) * scale;
    int n = slugFootprint(0.5 * dx * m, 0.5 * dy * m, slabs, area, left);
    if (n == 0) return 0.0;
    // Step 6: the horizontal bands the footprint's heights meet, each integrating its own.
    float sy = g.bandTransform.y, oy = g.bandTransform.w;
    int last = g.bandCount.x - 1;
    int b0 = clamp(int(floor((em.y - 0.5 * fw.y) * sy + oy)), 0, last);
    int b1 = clamp(int(floor((em.y + 0.5 * fw.y) * sy + oy)), 0, last);
    // Within the centre band's grown reach (its lists grown by uSlugGrowEm past the boundaries,
    // which lie at (b − oy) / sy; the end bands reach to infinity): that band alone.
    int c = slugBand.y;
    if ((c == 0 || em.y - 0.5 * fw.y >= (float(c) - oy) / sy - uSlugGrowEm) &&
        (c == last || em.y + 0.5 * fw.y <= (float(c + 1) - oy) / sy + uSlugGrowEm))
        b0 = b1 = c;
    float sum = 0.0, y0 = -0.5;
    for (int b = b0; b <= b1; ++b) {
        float y1 = b == b1 ? 0.5 : ((float(b + 1) - oy) / sy - em.y) * scale.y;
        int list, count;
        if (b == slugBand.y && centreList >= 0) {
            list = centreList;
            count = centreCount;
        } else {
            uvec2 h = texelFetch(uSlugBands, slugTexel(g.bandStart + b), 0).xy;
            count = int(h.x);
            list = g.bandStart + int(h.y) + (mirror < 0.0 ? count : 0);
        }
        sum += slugExactList(list, count, em, scale, mirror, slabs, n, vec2(y0, y1), left);
        y0 = y1;
    }
#ifdef SLUG_DEBUG
    if (isnan(sum) || isinf(sum)) slugNan = true;
#endif
    return slugFill(sum / area);
}
