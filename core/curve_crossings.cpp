#include "curve_crossings.h"

#include <algorithm>
#include <cmath>

#include "curve_math.h"

namespace gs {

namespace {

// A sub-curve this close to its chord meets others as a segment.
constexpr double kFlatEm = 1e-12;
// Subdivision steps a pair may take: past it the pair runs together over a length (partly
// coincident curved pieces), which this file does not resolve.
constexpr int kMaxSteps = 50000;

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// The parameter of a straight curve where it has covered the fraction f of its chord:
// f(t) = 2t(1 − t)·f1 + t² with f1 the control point's fraction.
double lineParam(const QuadCurve& c, double f) {
    Vec2 d = c.p2 - c.p0;
    double f1 = glm::dot(c.p1 - c.p0, d) / glm::dot(d, d);
    std::array<double, 2> r;
    int n = solveQuadratic(1 - 2 * f1, 2 * f1, -f, r);
    double best = f, dist = 1e300;
    for (int i = 0; i < n; ++i) {
        double e = r[i] < 0 ? -r[i] : r[i] > 1 ? r[i] - 1 : 0;
        if (e < dist) dist = e, best = std::clamp(r[i], 0.0, 1.0);
    }
    return best;
}

// Intersections of two curves by subdivision of the one with the larger hull, down to segments.
struct PairFinder {
    std::vector<CurveHit>& hits;
    int steps = 0;

    bool find(const QuadCurve& a, double a0, double a1, const QuadCurve& b, double b0, double b1) {
        if (++steps > kMaxSteps) return false;
        Box ha = controlHull(a), hb = controlHull(b);
        if (!hullsMeet(ha, hb, kSnapEm)) return true;
        bool flatA = glm::length(a.p1 - 0.5 * (a.p0 + a.p2)) <= kFlatEm;
        bool flatB = glm::length(b.p1 - 0.5 * (b.p0 + b.p2)) <= kFlatEm;
        if (flatA && flatB) {
            chords(a, a0, a1, b, b0, b1);
            return true;
        }
        // The larger hull splits (a flat one too: a long line's hull would hold every piece of
        // a curve beside it otherwise).
        bool splitA = glm::length(ha.size()) >= glm::length(hb.size());
        const QuadCurve& c = splitA ? a : b;
        Vec2 l = 0.5 * (c.p0 + c.p1), r = 0.5 * (c.p1 + c.p2), m = 0.5 * (l + r);
        QuadCurve left{c.p0, l, m}, right{m, r, c.p2};
        if (splitA) {
            double am = 0.5 * (a0 + a1);
            return find(left, a0, am, b, b0, b1) && find(right, am, a1, b, b0, b1);
        }
        double bm = 0.5 * (b0 + b1);
        return find(a, a0, a1, left, b0, bm) && find(a, a0, a1, right, bm, b1);
    }

    void chords(const QuadCurve& a, double a0, double a1, const QuadCurve& b, double b0, double b1) {
        Vec2 da = a.p2 - a.p0, db = b.p2 - b.p0, d0 = b.p0 - a.p0;
        double den = cross(da, db);
        if (den == 0) return;  // parallel: collinear pairs are found apart (collinearHits)
        double u = cross(d0, db) / den, v = cross(d0, da) / den;
        const double slack = 1e-6;  // chords that end on the other (T-junctions, shared ends)
        if (u < -slack || u > 1 + slack || v < -slack || v > 1 + slack) return;
        hits.push_back({a0 + std::clamp(u, 0.0, 1.0) * (a1 - a0), b0 + std::clamp(v, 0.0, 1.0) * (b1 - b0)});
    }
};

// Newton's method on A(t) − B(s) = 0 from a hit, kept only while the residual shrinks.
void refine(const QuadCurve& A, const QuadCurve& B, CurveHit& h) {
    for (int k = 0; k < 4; ++k) {
        Vec2 F = A.eval(h.t) - B.eval(h.s);
        Vec2 da = A.derivative(h.t), db = B.derivative(h.s);
        double det = -cross(da, db);
        if (std::abs(det) < 1e-300) return;
        CurveHit n{h.t + cross(F, db) / det, h.s + cross(F, da) / det};
        if (n.t < 0 || n.t > 1 || n.s < 0 || n.s > 1) return;
        if (glm::length(A.eval(n.t) - B.eval(n.s)) >= glm::length(F)) return;
        h = n;
    }
}

// Two straight curves on one line: each splits where the other ends inside it.
bool collinearHits(const QuadCurve& a, const QuadCurve& b, std::vector<CurveHit>& hits) {
    if (!isStraightOneWay(a) || !isStraightOneWay(b)) return false;
    Vec2 d = a.p2 - a.p0;
    double len = glm::length(d);
    if (std::abs(cross(d, b.p0 - a.p0)) > kSnapEm * len || std::abs(cross(d, b.p2 - a.p0)) > kSnapEm * len) return false;
    Vec2 e = b.p2 - b.p0;
    auto fa = [&](Vec2 p) { return glm::dot(p - a.p0, d) / glm::dot(d, d); };
    auto fb = [&](Vec2 p) { return glm::dot(p - b.p0, e) / glm::dot(e, e); };
    const double ea = kSnapEm / len, eb = kSnapEm / glm::length(e);
    for (double s : {0.0, 1.0}) {
        double f = fa(s == 0 ? b.p0 : b.p2);
        if (f > ea && f < 1 - ea) hits.push_back({lineParam(a, f), s});
    }
    for (double t : {0.0, 1.0}) {
        double f = fb(t == 0 ? a.p0 : a.p2);
        if (f > eb && f < 1 - eb) hits.push_back({t, lineParam(b, f)});
    }
    return true;
}

}  // namespace

Box controlHull(const QuadCurve& c) {
    Box b;
    b.add(c.p0), b.add(c.p1), b.add(c.p2);
    return b;
}

bool hullsMeet(const Box& a, const Box& b, double eps) {
    return a.lo.x <= b.hi.x + eps && b.lo.x <= a.hi.x + eps && a.lo.y <= b.hi.y + eps && b.lo.y <= a.hi.y + eps;
}

bool isStraightOneWay(const QuadCurve& c) {
    Vec2 d = c.p2 - c.p0;
    double len2 = glm::dot(d, d);
    if (len2 == 0) return false;
    double f1 = glm::dot(c.p1 - c.p0, d) / len2;
    return std::abs(cross(d, c.p1 - c.p0)) <= 1e-13 * len2 && f1 >= 0 && f1 <= 1;
}

bool findCurveHits(const QuadCurve& a, const QuadCurve& b, std::vector<CurveHit>& out) {
    std::vector<CurveHit> hits;
    if (!collinearHits(a, b, hits)) {
        PairFinder f{hits};
        if (!f.find(a, 0, 1, b, 0, 1)) return false;
        for (CurveHit& h : hits) refine(a, b, h);
    }
    // One point each: hits within kSnapEm on both curves are one crossing.
    std::sort(hits.begin(), hits.end(), [](const CurveHit& p, const CurveHit& q) { return p.t < q.t; });
    out.clear();
    for (const CurveHit& h : hits) {
        bool dup = false;
        for (const CurveHit& k : out)
            dup = dup || (glm::length(a.eval(h.t) - a.eval(k.t)) <= kSnapEm &&
                          glm::length(b.eval(h.s) - b.eval(k.s)) <= kSnapEm);
        if (!dup) out.push_back(h);
    }
    return true;
}

bool onlyTheJoint(Vec2 j, std::array<Vec2, 2> a, std::array<Vec2, 2> b) {
    for (auto* g : {&a[0], &a[1], &b[0], &b[1]}) {
        *g -= j;
        if (*g == Vec2(0.0)) return false;
    }
    for (Vec2 e : {a[0], a[1], b[0], b[1]})
        for (double side : {1.0, -1.0}) {
            bool apart = true;
            for (Vec2 u : a) apart = apart && side * cross(e, u) >= 0;
            for (Vec2 v : b) apart = apart && side * cross(e, v) <= 0;
            for (Vec2 u : a)  // on the line, the two must point opposite ways
                for (Vec2 v : b)
                    apart = apart && !(cross(e, u) == 0 && cross(e, v) == 0 && glm::dot(u, v) >= 0);
            if (apart) return true;
        }
    return false;
}

}  // namespace gs
