#include "slug_exact.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace gs {

namespace {

double sat(double t) { return std::clamp(t, 0.0, 1.0); }

// Roots of a t² − 2b t + c: t1 where the polynomial falls through zero, t2 where it rises (the
// thesis's eq. 4.1 corrected, as slugRoots in shaders/slug_common.glsl). The discriminant is
// clamped at zero, so without real roots both are the vertex b / a. A line (|a| tiny against |b|)
// has one root c / (2b); the branch it lacks gets the end of [0, 1] that makes its interval empty.
void roots(double a, double b, double c, double& t1, double& t2) {
    if (std::abs(a) <= 1e-6 * std::abs(b)) {
        double t = c / (2 * b);
        bool rising = b < 0;  // the derivative is −2b
        t1 = rising ? 0.0 : t;
        t2 = rising ? t : 1.0;
        return;
    }
    double disc = b * b - a * c;
    if (disc <= 0) {
        t1 = t2 = b / a;
        return;
    }
    double d = std::sqrt(disc);
    if (b >= 0) {
        double q = b + d;
        t1 = c / q, t2 = q / a;
    } else {
        double q = b - d;
        t1 = q / a, t2 = c / q;
    }
}

// ∫₀¹ max(0, x(u) − m·y(u) − k) y′(u) du for a piece q monotone in y (shaders/slug_exact.glsl).
double rampArea(const QuadCurve& q, double m, double k) {
    double x0 = q.p0.x - m * q.p0.y - k, x1 = q.p1.x - m * q.p1.y - k, x2 = q.p2.x - m * q.p2.y - k;
    if (std::max({x0, x1, x2}) <= 0) return 0;
    double A = x0 - 2 * x1 + x2, B = x0 - x1, C = x0;
    double Ay = q.p0.y - 2 * q.p1.y + q.p2.y, By = q.p0.y - q.p1.y;
    double k4 = 0.5 * A * Ay, k3 = -(2.0 / 3.0) * (A * By + 2 * B * Ay), k2 = 2 * B * By + C * Ay, k1 = -2 * C * By;
    auto F = [&](double u) { return u * (k1 + u * (k2 + u * (k3 + u * k4))); };
    if (std::min({x0, x1, x2}) >= 0) return F(1);
    double u1, u2;
    roots(A, B, C, u1, u2);
    bool line = std::abs(A) <= 1e-6 * std::abs(B);
    return F(sat(u1)) - F(sat(u2)) + (line || A > 0 ? F(1) : 0.0);
}

}  // namespace

ExactFootprint exactFootprint(Vec2 a, Vec2 b) {
    ExactFootprint f;
    if (a.y < 0) a = -a;
    if (b.y < 0) b = -b;
    if (a.y < b.y) std::swap(a, b);
    f.area = 4 * std::abs(a.x * b.y - a.y * b.x);
    f.left = -(std::abs(a.x) + std::abs(b.x));
    if (!(a.y > 0) || !(f.area > 0)) {
        f.area = 0;
        return f;
    }
    const double H = a.y + b.y, h = a.y - b.y, ma = a.x / a.y;
    const Vec2 B = -a - b, T = a + b, Q = b - a;
    // Middle: both sides along a, through B (to P = a − b) and through Q (to T).
    if (h > 0) {
        double k1 = B.x + ma * H, k2 = Q.x + ma * h;
        f.slabs[f.count++] = {-h, h, ma, std::min(k1, k2), ma, std::max(k1, k2)};
    }
    if (b.y > 0) {
        const double mb = b.x / b.y, lo = std::min(ma, mb), hi = std::max(ma, mb);
        // Below Q: the sides from B; the smaller slope is on the left. Above P: the sides into T;
        // the larger slope is on the left.
        f.slabs[f.count++] = {-H, -h, lo, B.x + lo * H, hi, B.x + hi * H};
        f.slabs[f.count++] = {h, H, hi, T.x - hi * H, lo, T.x - lo * H};
    }
    return f;
}

double exactSlabArea(const QuadCurve& c, const ExactSlab& s) {
    const Vec2 p0 = c.p0, p1 = c.p1, p2 = c.p2;
    double ylo = std::min({p0.y, p1.y, p2.y}), yhi = std::max({p0.y, p1.y, p2.y});
    if (yhi <= s.y0 || ylo >= s.y1 || ylo == yhi) return 0;
    auto dL = [&](Vec2 p) { return p.x - s.mL * p.y - s.kL; };
    auto dR = [&](Vec2 p) { return p.x - s.mR * p.y - s.kR; };
    if (std::max({dL(p0), dL(p1), dL(p2)}) <= 0) return 0;
    if (std::min({dR(p0), dR(p1), dR(p2)}) >= 0) {
        // Wholly right of the chord: the chord's area between the clipped end heights.
        auto W = [&](double y) {
            y = std::clamp(y, s.y0, s.y1);
            return 0.5 * (s.mR - s.mL) * y * y + (s.kR - s.kL) * y;
        };
        return W(p2.y) - W(p0.y);
    }
    const Vec2 a = p0 - 2.0 * p1 + p2, b = p0 - p1;
    double fa, ra, fb, rb;
    roots(a.y, b.y, p0.y - s.y0, fa, ra);
    roots(a.y, b.y, p0.y - s.y1, fb, rb);
    const double spans[2][2] = {{sat(fb), sat(fa)}, {sat(ra), sat(rb)}};
    double sum = 0;
    for (const auto& J : spans) {
        double t0 = J[0], t1 = J[1];
        if (!(t1 > t0)) continue;
        QuadCurve q;
        q.p0 = (a * t0 - 2.0 * b) * t0 + p0;
        q.p2 = (a * t1 - 2.0 * b) * t1 + p0;
        q.p1 = q.p0 + (t1 - t0) * (a * t0 - b);
        sum += rampArea(q, s.mL, s.kL) - rampArea(q, s.mR, s.kR);
    }
    return sum;
}

double exactMeanWinding(const std::vector<QuadCurve>& curves, Vec2 centreEm, Vec2 dx, Vec2 dy) {
    const Vec2 fw = glm::abs(dx) + glm::abs(dy);
    if (!(fw.x > 0) || !(fw.y > 0)) return 0;
    const Vec2 s = 1.0 / fw;
    ExactFootprint f = exactFootprint(0.5 * dx * s, 0.5 * dy * s);
    if (f.count == 0) return 0;
    double sum = 0;
    for (const auto& c : curves) {
        QuadCurve q{(c.p0 - centreEm) * s, (c.p1 - centreEm) * s, (c.p2 - centreEm) * s};
        if (std::max({q.p0.x, q.p1.x, q.p2.x}) <= f.left) continue;
        for (int i = 0; i < f.count; ++i) sum += exactSlabArea(q, f.slabs[i]);
    }
    return sum / f.area;
}

double exactFill(double w, bool evenOdd) {
    double a = std::abs(w);
    if (evenOdd) return std::min(std::abs(a - 2.0 * std::floor(0.5 * a + 0.5)), 1.0);
    return std::min(a, 1.0);
}

}  // namespace gs
