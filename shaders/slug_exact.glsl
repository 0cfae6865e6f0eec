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
//    Two cases need fewer roots (both exact, both decided by the curve alone, so a warp walking
//    one list takes the same branch): a straight curve is its chord, clipped at one division,
//    and each side's ramp over a segment has a closed form; a curve monotone in y (the usual
//    case) has one piece and one root a height. SLUG_EXACT_GENERAL_ONLY leaves them out (timing
//    experiments only: the same coverage).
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

// Roots of a t² − 2b t + c, per component (two quadratics at once, no branches): the falling
// and the rising root, the discriminant clamped at zero (both at the vertex b / a without real
// roots). A line (|a| tiny against |b|) has its root c / (2b) on its one branch and 0 (rising
// line: falling branch) or 1 (falling line: rising branch) on the other, which makes that
// branch's interval empty in steps 3 and 4. c / q and q / a: the forms that do not cancel; the
// candidates a case does not use may be infinite and are selected away.
void slugExactRoots(vec2 a, vec2 b, vec2 c, out vec2 fall, out vec2 rise) {
    vec2 disc = b * b - a * c;
    vec2 d = sqrt(max(disc, vec2(0.0)));
    bvec2 pos = greaterThanEqual(b, vec2(0.0));
    vec2 q = b + mix(-d, d, pos);
    vec2 ia = 1.0 / a;
    vec2 r1 = c / q, r2 = q * ia;
    fall = mix(r2, r1, pos);
    rise = mix(r1, r2, pos);
    bvec2 real = greaterThan(disc, vec2(0.0));
    vec2 vertex = b * ia;
    fall = mix(vertex, fall, real);
    rise = mix(vertex, rise, real);
    bvec2 line = lessThanEqual(abs(a), 1e-6 * abs(b));
    vec2 t = 0.5 * c / b;
    bvec2 up = lessThan(b, vec2(0.0));
    fall = mix(fall, mix(t, vec2(0.0), up), line);
    rise = mix(rise, mix(vec2(1.0), t, up), line);
}

// Step 4 for both sides of a slab at once: (∫₀¹ r(x − mL y − kL) y′ du, the same for mR, kR) of
// the piece q0, q1, q2; sides = (mL, kL, mR, kR).
vec2 slugRampAreas(vec2 q0, vec2 q1, vec2 q2, vec4 sides) {
    vec2 m = sides.xz, k = sides.yw;
    vec2 x0 = q0.x - m * q0.y - k, x1 = q1.x - m * q1.y - k, x2 = q2.x - m * q2.y - k;
    vec2 hi = max(max(x0, x1), x2), lo = min(min(x0, x1), x2);
    vec2 A = x0 - 2.0 * x1 + x2, B = x0 - x1;
    float Ay = q0.y - 2.0 * q1.y + q2.y, By = q0.y - q1.y;
    // F(u) = u (k1 + u (k2 + u (k3 + u k4))) per side
    vec2 k1 = -2.0 * x0 * By, k2 = 2.0 * B * By + x0 * Ay, k3 = -(2.0 / 3.0) * (A * By + 2.0 * B * Ay), k4 = 0.5 * A * Ay;
    vec2 F1 = k1 + k2 + k3 + k4;
    vec2 R = mix(vec2(0.0), F1, greaterThanEqual(lo, vec2(0.0)));  // wholly right of the side, or left
    bvec2 straddle = bvec2(lo.x < 0.0 && hi.x > 0.0, lo.y < 0.0 && hi.y > 0.0);
    if (any(straddle)) {
        vec2 uf, ur;
        slugExactRoots(A, B, x0, uf, ur);
        uf = clamp(uf, 0.0, 1.0);
        ur = clamp(ur, 0.0, 1.0);
        vec2 Ff = uf * (k1 + uf * (k2 + uf * (k3 + uf * k4)));
        vec2 Fr = ur * (k1 + ur * (k2 + ur * (k3 + ur * k4)));
        bvec2 convex = bvec2(A.x > 0.0 || abs(A.x) <= 1e-6 * abs(B.x), A.y > 0.0 || abs(A.y) <= 1e-6 * abs(B.y));
        R = mix(R, Ff - Fr + mix(vec2(0.0), F1, convex), straddle);
    }
    return R;
}

// Steps 3 and 4 for one clipped span [t0, t1] of the curve C(t) = a t² − 2b t + p0: its piece,
// then the two ramps of the slab's sides.
float slugSpanArea(vec2 p0, vec2 a, vec2 b, float t0, float t1, vec4 sides) {
    if (!(t1 > t0)) return 0.0;
    vec2 q0 = (a * t0 - 2.0 * b) * t0 + p0;
    vec2 q2 = (a * t1 - 2.0 * b) * t1 + p0;
    vec2 q1 = q0 + (t1 - t0) * (a * t0 - b);
    vec2 R = slugRampAreas(q0, q1, q2, sides);
    return R.x - R.y;
}

// Steps 3 and 5: the curve's share of ∫∫ w over one slab (frame coordinates).
float slugSlabArea(vec2 p0, vec2 p1, vec2 p2, SlugSlab s) {
    float ylo = min(min(p0.y, p1.y), p2.y), yhi = max(max(p0.y, p1.y), p2.y);
    if (yhi <= s.y.x || ylo >= s.y.y || !(s.y.y > s.y.x) || !(yhi > ylo)) return 0.0;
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
    // A straight curve (its control point within 10⁻⁴ px of the chord, so its area within about
    // that of the chord's): whatever its speed, even doubling back, the area is the chord's.
    // Clipped to the slab's heights at one division; a side's ramp over the clipped segment, whose
    // values run linearly from d0 to d1, averages (d0 + d1) / 2 where both are positive and
    // max(d0, d1)² / (2 |d1 − d0|) where it crosses the side.
    vec2 e = p2 - p0, g = p1 - p0;
    float cr = e.x * g.y - e.y * g.x;
#ifndef SLUG_EXACT_GENERAL_ONLY
    if (cr * cr <= 4e-8 * dot(e, e)) {
        if (e.y == 0.0) return 0.0;  // out and back along a line: no area
        float iy = 1.0 / e.y;
        vec2 t = clamp((s.y - p0.y) * iy, 0.0, 1.0);  // the chord at y0 and y1
        vec2 q0 = p0 + min(t.x, t.y) * e, q1 = p0 + max(t.x, t.y) * e;  // in the curve's direction
        vec2 d0 = q0.x - s.sides.xz * q0.y - s.sides.yw, d1 = q1.x - s.sides.xz * q1.y - s.sides.yw;
        vec2 hi = max(d0, d1), lo = min(d0, d1);
        vec2 mean = mix(mix(vec2(0.0), 0.5 * (d0 + d1), greaterThanEqual(lo, vec2(0.0))),
                        0.5 * hi * hi / max(hi - lo, vec2(1e-30)), bvec2(lo.x < 0.0 && hi.x > 0.0, lo.y < 0.0 && hi.y > 0.0));
        return (q1.y - q0.y) * (mean.x - mean.y);
    }
#endif
    // Wholly within the slab's heights: the curve is its own piece (step 4 needs no monotony).
    if (ylo >= s.y.x && yhi <= s.y.y) {
        vec2 R = slugRampAreas(p0, p1, p2, s.sides);
        return R.x - R.y;
    }
    vec2 a = p0 - 2.0 * p1 + p2, b = p0 - p1;
#ifndef SLUG_EXACT_GENERAL_ONLY
    if ((p1.y - p0.y) * (p2.y - p1.y) >= 0.0) {
        // Monotone in y (the usual case: fonts put on-curve points at extrema): one piece, and
        // per height one root, of the branch the curve is on. The heights clamped to the curve's
        // own make it real and in [0, 1]; q = b ∓ d is then the form that does not cancel
        // (b < 0 rising, b > 0 falling), and t = c / q.
        bool up = p2.y > p0.y;
        vec2 c = p0.y - clamp(s.y, min(p0.y, p2.y), max(p0.y, p2.y));
        vec2 d = sqrt(max(b.y * b.y - a.y * c, vec2(0.0)));
        vec2 q = up ? min(b.y - d, vec2(-1e-30)) : max(b.y + d, vec2(1e-30));
        vec2 t = clamp(c / q, 0.0, 1.0);  // at y0, y1
        vec2 span = up ? t : t.yx;
        return slugSpanArea(p0, a, b, span.x, span.y, s.sides);
    }
#endif
    vec2 fall, rise;  // at heights (y0, y1)
    slugExactRoots(vec2(a.y), vec2(b.y), p0.y - s.y, fall, rise);
    fall = clamp(fall, 0.0, 1.0);
    rise = clamp(rise, 0.0, 1.0);
    // The falling piece runs from y1 down to y0, the rising one from y0 up to y1.
    return slugSpanArea(p0, a, b, fall.y, fall.x, s.sides) + slugSpanArea(p0, a, b, rise.x, rise.y, s.sides);
}

// Step 2: the slabs of the footprint ±a ± b, in s0 (upright and sheared views: the only one) and
// s1, s2 (empty where absent); returns 1 or 3, 0 for a degenerate footprint. `area`: |S|,
// `left`: its smallest x.
int slugFootprint(vec2 a, vec2 b, out SlugSlab s0, out SlugSlab s1, out SlugSlab s2, out float area, out float left) {
    if (a.y < 0.0) a = -a;
    if (b.y < 0.0) b = -b;
    if (a.y < b.y) {
        vec2 t = a;
        a = b;
        b = t;
    }
    area = 4.0 * abs(a.x * b.y - a.y * b.x);
    left = -(abs(a.x) + abs(b.x));
    s0 = s1 = s2 = SlugSlab(vec2(0.0), vec4(0.0));
    if (!(a.y > 0.0) || !(area > 0.0)) return 0;
    float H = a.y + b.y, h = a.y - b.y, ma = a.x / a.y;
    vec2 B = -a - b, T = a + b, Q = b - a;
    // Middle: both sides along a, one through B (to P), one through Q (to T); empty at h = 0.
    float k1 = B.x + ma * H, k2 = Q.x + ma * h;
    s0 = SlugSlab(vec2(-h, h), vec4(ma, min(k1, k2), ma, max(k1, k2)));
    if (!(b.y > 0.0)) return 1;
    // Below Q the sides leave B (the smaller slope on the left); above P they meet at T (the
    // larger slope on the left).
    float mb = b.x / b.y, lo = min(ma, mb), hi = max(ma, mb);
    s1 = SlugSlab(vec2(-H, -h), vec4(lo, B.x + lo * H, hi, B.x + hi * H));
    s2 = SlugSlab(vec2(h, H), vec4(hi, T.x - hi * H, lo, T.x - lo * H));
    return 3;
}

// A slab's heights cut to `range`.
SlugSlab slugCut(SlugSlab s, vec2 range) { return SlugSlab(vec2(max(s.y.x, range.x), min(s.y.y, range.y)), s.sides); }

// Walks `count` entries of a horizontal band's list from texel `list`, integrating the heights
// `range` (frame) of the footprint's slabs (n of them: 1, or 3 in s0, s1, s2). `em`: the centre;
// `scale` = 1 / fwidth(em); `mirror`: −1 for a list sorted for rays towards −x (the frame
// mirrored, so it runs towards +x).
float slugExactList(int list, int count, vec2 em, vec2 scale, float mirror, SlugSlab s0, SlugSlab s1, SlugSlab s2,
                    int n, vec2 range, float left) {
    s0 = slugCut(s0, range);
    s1 = slugCut(s1, range);
    s2 = slugCut(s2, range);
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
        sum += slugSlabArea(p0, p1, p2, s0);
        if (n > 1) sum += slugSlabArea(p0, p1, p2, s1) + slugSlabArea(p0, p1, p2, s2);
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
    SlugSlab s0, s1, s2;
    float area, left;
    vec2 m = vec2(mirror, 1.0) * scale;
    int n = slugFootprint(0.5 * dx * m, 0.5 * dy * m, s0, s1, s2, area, left);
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
        sum += slugExactList(list, count, em, scale, mirror, s0, s1, s2, n, vec2(y0, y1), left);
        y0 = y1;
    }
#ifdef SLUG_DEBUG
    if (isnan(sum) || isinf(sum)) slugNan = true;
#endif
    return slugFill(sum / area);
}
