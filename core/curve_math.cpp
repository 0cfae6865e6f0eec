#include "curve_math.h"

#include <algorithm>
#include <cmath>

namespace gs {

int solveQuadratic(double a, double b, double c, std::array<double, 2>& roots) {
    double scale = std::max({std::abs(a), std::abs(b), std::abs(c)});
    if (scale == 0.0) return 0;
    if (std::abs(a) <= 1e-14 * scale) {
        if (std::abs(b) <= 1e-300) return 0;
        roots[0] = -c / b;
        return 1;
    }
    double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) {
        // A near-double root lost to rounding: keep it when the discriminant is tiny.
        if (disc > -1e-12 * b * b) disc = 0.0;
        else return 0;
    }
    double s = std::sqrt(disc);
    // The numerically stable pair: avoid subtracting nearly equal numbers.
    double q = -0.5 * (b + std::copysign(s, b));
    if (q == 0.0) {
        roots[0] = 0.0;
        roots[1] = 0.0;
        return 2;
    }
    roots[0] = q / a;
    roots[1] = c / q;
    if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    return 2;
}

int solveCubic(double a, double b, double c, double d, std::array<double, 3>& roots) {
    double scale = std::max({std::abs(a), std::abs(b), std::abs(c), std::abs(d)});
    if (scale == 0.0) return 0;
    if (std::abs(a) <= 1e-12 * scale) {
        std::array<double, 2> r{};
        int n = solveQuadratic(b, c, d, r);
        for (int i = 0; i < n; ++i) roots[i] = r[i];
        return n;
    }
    // Depressed cubic t = x − B/3: x³ + p x + q = 0 (Cardano / trigonometric form).
    double B = b / a, C = c / a, D = d / a;
    double B2 = B * B;
    double p = (3.0 * C - B2) / 9.0;   // p/3
    double q = (2.0 * B2 * B - 9.0 * B * C + 27.0 * D) / 54.0;  // q/2
    double p3 = p * p * p;
    double disc = q * q + p3;
    double shift = B / 3.0;
    int n;
    if (disc < 0.0) {
        // Three real roots.
        double r = std::sqrt(-p);
        double cosArg = std::clamp(q / (r * r * r), -1.0, 1.0);
        double theta = std::acos(cosArg);
        roots[0] = -2.0 * r * std::cos(theta / 3.0) - shift;
        roots[1] = -2.0 * r * std::cos((theta + 2.0 * M_PI) / 3.0) - shift;
        roots[2] = -2.0 * r * std::cos((theta - 2.0 * M_PI) / 3.0) - shift;
        n = 3;
    } else {
        double s = std::sqrt(disc);
        double u = std::cbrt(-q + s);
        double v = std::cbrt(-q - s);
        roots[0] = u + v - shift;
        n = 1;
        if (std::abs(u - v) <= 1e-9 * std::max(1.0, std::abs(u) + std::abs(v))) {
            // Double root at −(u+v)/2.
            roots[1] = -0.5 * (u + v) - shift;
            n = 2;
        }
    }
    // One Newton step each polishes the closed-form roots.
    for (int i = 0; i < n; ++i) {
        double t = roots[i];
        for (int k = 0; k < 2; ++k) {
            double f = ((a * t + b) * t + c) * t + d;
            double df = (3.0 * a * t + 2.0 * b) * t + c;
            if (std::abs(df) < 1e-300) break;
            double nt = t - f / df;
            if (!std::isfinite(nt)) break;
            t = nt;
        }
        roots[i] = t;
    }
    std::sort(roots.begin(), roots.begin() + n);
    return n;
}

CurveDistance distanceToCurve(const QuadCurve& c, Vec2 p) {
    // C(t) − p = a t² + b t + c0 with a = p0 − 2p1 + p2, b = 2(p1 − p0), c0 = p0 − p.
    Vec2 a = c.p0 - 2.0 * c.p1 + c.p2;
    Vec2 b = 2.0 * (c.p1 - c.p0);
    Vec2 c0 = c.p0 - p;
    // d/dt |C − p|² / 2 = 2a²t³ + 3ab t² + (b² + 2ac) t + bc, halved (thesis 3.1).
    std::array<double, 3> roots{};
    int n = solveCubic(2.0 * glm::dot(a, a), 3.0 * glm::dot(a, b), glm::dot(b, b) + 2.0 * glm::dot(a, c0),
                       glm::dot(b, c0), roots);
    CurveDistance best{glm::length(c0), 0.0};
    double dEnd = glm::length(c.p2 - p);
    if (dEnd < best.distance) best = {dEnd, 1.0};
    for (int i = 0; i < n; ++i) {
        double t = roots[i];
        if (t > 0.0 && t < 1.0) {
            double d = glm::length(c.eval(t) - p);
            if (d < best.distance) best = {d, t};
        }
    }
    return best;
}

QuadCurve subCurve(const QuadCurve& c, double t0, double t1) {
    Vec2 a = c.eval(t0);
    Vec2 b = c.eval(t1);
    // The control point is where the end tangents meet: a + (t1 − t0)/2 · C'(t0).
    Vec2 m = a + 0.5 * (t1 - t0) * c.derivative(t0);
    return {a, m, b};
}

int splitYMonotone(const QuadCurve& c, std::array<QuadCurve, 2>& pieces) {
    double a = c.p0.y - 2.0 * c.p1.y + c.p2.y;
    if (std::abs(a) > 1e-300) {
        double t = (c.p0.y - c.p1.y) / a;
        if (t > 1e-12 && t < 1.0 - 1e-12) {
            pieces[0] = subCurve(c, 0.0, t);
            pieces[1] = subCurve(c, t, 1.0);
            // The split point is an exact y extremum: keep both pieces flat there.
            double yExt = c.eval(t).y;
            pieces[0].p1.y = pieces[0].p2.y = yExt;
            pieces[1].p0.y = pieces[1].p1.y = yExt;
            pieces[1].p0 = pieces[0].p2;
            return 2;
        }
    }
    pieces[0] = c;
    return 1;
}

double monotoneCrossingX(const QuadCurve& c, double y) {
    // Solve y(t) = y on [0, 1]: (y0 − 2y1 + y2)t² + 2(y1 − y0)t + (y0 − y) = 0.
    double a = c.p0.y - 2.0 * c.p1.y + c.p2.y, b = 2.0 * (c.p1.y - c.p0.y), cc = c.p0.y - y;
    std::array<double, 2> r{};
    int n = solveQuadratic(a, b, cc, r);
    double t = (y - c.p0.y) / (c.p2.y - c.p0.y), bestErr = 1e300;
    for (int i = 0; i < n; ++i) {
        double ti = std::clamp(r[i], 0.0, 1.0);
        if (std::abs(r[i] - ti) < bestErr) bestErr = std::abs(r[i] - ti), t = ti;
    }
    return c.eval(t).x;
}

int monotoneCrossingDir(const QuadCurve& c, double y) {
    double y0 = c.p0.y, y2 = c.p2.y;
    if (y0 == y2) return 0;
    bool up = y2 > y0;
    double ylo = up ? y0 : y2, yhi = up ? y2 : y0;
    if (y < ylo || y >= yhi) return 0;
    return up ? 1 : -1;
}

namespace {

// Crossing of the ray with one y-monotone quadratic, half-open: [ymin, ymax).
int monotoneCrossing(const QuadCurve& c, Vec2 p) {
    int dir = monotoneCrossingDir(c, p.y);
    if (dir == 0 || monotoneCrossingX(c, p.y) <= p.x) return 0;
    return dir;
}

}  // namespace

int crossingWinding(const QuadCurve& c, Vec2 p) {
    Box b = curveBounds(c);
    if (p.y < b.lo.y || p.y > b.hi.y || p.x >= b.hi.x) return 0;
    std::array<QuadCurve, 2> pieces;
    int n = splitYMonotone(c, pieces);
    int w = 0;
    for (int i = 0; i < n; ++i) w += monotoneCrossing(pieces[i], p);
    return w;
}

namespace {

CubicCurve splitCubic(const CubicCurve& c, double t0, double t1) {
    // de Casteljau-free form: end points and scaled end derivatives.
    auto d = [&](double t) {
        double s = 1.0 - t;
        return 3.0 * (s * s * (c.p1 - c.p0) + 2.0 * s * t * (c.p2 - c.p1) + t * t * (c.p3 - c.p2));
    };
    double h = (t1 - t0) / 3.0;
    Vec2 a = c.eval(t0), b = c.eval(t1);
    return {a, a + h * d(t0), b - h * d(t1), b};
}

// Largest distance from the cubic to the quadratic that replaces it, at 31 points of the cubic.
// C(t) − Q(t) = (p3 − 3p2 + 3p1 − p0)/2 · t(1 − t)(1 − 2t) peaks at t = 1/2 ∓ √3/6, between samples
// 1/32 apart, where it is flat: the samples miss under 1% of the peak.
double measuredDistance(const CubicCurve& c, const QuadCurve& q) {
    double worst = 0.0;
    for (int i = 1; i < 32; ++i) worst = std::max(worst, distanceToCurve(q, c.eval(i / 32.0)).distance);
    return worst;
}

double cubicToQuadRec(const CubicCurve& c, double tolerance, int depth, std::vector<QuadCurve>& out) {
    // One quadratic through the ends with control point at the mean of the tangent
    // extrapolations; its deviation from the cubic is bounded by √3/36 · |p3 − 3p2 + 3p1 − p0|.
    Vec2 q1 = (3.0 * (c.p1 + c.p2) - c.p0 - c.p3) * 0.25;
    double err = std::sqrt(3.0) / 36.0 * glm::length(c.p3 - 3.0 * c.p2 + 3.0 * c.p1 - c.p0);
    if (err <= tolerance || depth >= 16) {
        out.push_back({c.p0, q1, c.p3});
        return measuredDistance(c, out.back());
    }
    double a = cubicToQuadRec(splitCubic(c, 0.0, 0.5), tolerance, depth + 1, out);
    return std::max(a, cubicToQuadRec(splitCubic(c, 0.5, 1.0), tolerance, depth + 1, out));
}

}  // namespace

double cubicToQuadratics(const CubicCurve& c, double tolerance, std::vector<QuadCurve>& out) {
    std::size_t first = out.size();
    double distance = cubicToQuadRec(c, tolerance, 0, out);
    // Make the pieces share end points exactly (moves them by round-off only).
    out[first].p0 = c.p0;
    out.back().p2 = c.p3;
    for (std::size_t i = first + 1; i < out.size(); ++i) out[i].p0 = out[i - 1].p2;
    return distance;
}

void flattenCurve(const QuadCurve& c, double tolerance, std::vector<Vec2>& out) {
    // With n uniform steps each piece deviates from its chord by at most |a|/(4n²).
    Vec2 a = c.p0 - 2.0 * c.p1 + c.p2;
    double dev = glm::length(a);
    int n = 1;
    if (dev > 0.0) n = std::max(1, static_cast<int>(std::ceil(std::sqrt(dev / (4.0 * tolerance)))));
    n = std::min(n, 100000);
    for (int i = 1; i < n; ++i) out.push_back(c.eval(static_cast<double>(i) / n));
    out.push_back(c.p2);
}

void flattenCurve(const CubicCurve& c, double tolerance, std::vector<Vec2>& out) {
    // A chord over a parameter step h deviates from the curve by at most h²/8 · max |C''| on the
    // step (as for the quadratic above), and C''(t) = 6·v(t), v(t) = (1 − t)·d1 + t·d2, is linear
    // in t, so its length on a step peaks at an end. Each step is the longest that bound allows
    // from its start, shortened where |C''| is larger at its far end (on that shorter step it
    // stays below the far end's value, by convexity): the points follow the curvature, as many as
    // the curve as quadratics flattened piece by piece takes (+1% on Linux Libertine), where one
    // uniform step sized by the largest |C''| takes more (+8% in four spans, more in one).
    const Vec2 d1 = c.p0 - 2.0 * c.p1 + c.p2, d2 = c.p1 - 2.0 * c.p2 + c.p3;
    auto v2 = [&](double t) {  // |v(t)|², compared without a root
        Vec2 v = (1.0 - t) * d1 + t * d2;
        return glm::dot(v, v);
    };
    // h²/8 · 6|v| = tolerance  ⇒  h = √(4·tolerance/3) · |v|^(−1/2).
    const double k = std::sqrt(4.0 * tolerance / 3.0);
    auto step = [&](double vv) { return vv > 0.0 ? k / std::sqrt(std::sqrt(vv)) : 1.0; };
    const double minStep = 1e-5;  // at most 100000 points, as for a quadratic
    // Power basis, for Horner: C(t) = p0 + t(b + t(e + t·f)).
    const Vec2 b = 3.0 * (c.p1 - c.p0), e = 3.0 * d1, f = d2 - d1;
    double t = 0.0, v0 = v2(0.0);
    for (;;) {
        double h = step(v0), v1 = v2(std::min(1.0, t + h));
        bool farEndKnown = true;
        if (v1 > v0) {
            h = step(v1);
            farEndKnown = false;
        }
        if (h < minStep) {
            h = minStep;
            farEndKnown = false;
        }
        t += h;
        if (t >= 1.0) break;
        out.push_back(c.p0 + t * (b + t * (e + t * f)));
        v0 = farEndKnown ? v1 : v2(t);
    }
    out.push_back(c.p3);
}

}  // namespace gs
