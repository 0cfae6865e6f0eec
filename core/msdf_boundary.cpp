// [SECTION] index: cleaning, curve–curve intersection, fill classification, linking.
#include "msdf_boundary.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "curve_math.h"

namespace gs {

namespace {

constexpr double kMinCurveEm = 1e-9;   // shorter curves carry no direction: dropped
constexpr double kFlatEm = 1e-7;       // curves this near their chord intersect as the chord
constexpr double kParamEps = 1e-9;     // split parameters closer than this merge
constexpr double kJoinEps = 1e-7;      // a crossing this near the shared end of adjacent curves is the joint
constexpr double kSideEm = 1e-7;       // fill is sampled this far either side of a piece
constexpr double kLinkEm = 1e-6;       // end points closer than this are the same point

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

double polygonLength(const QuadCurve& c) { return glm::length(c.p1 - c.p0) + glm::length(c.p2 - c.p1); }

Box controlBox(const QuadCurve& c) {
    Box b;
    b.add(c.p0);
    b.add(c.p1);
    b.add(c.p2);
    return b;
}

bool overlaps(const Box& a, const Box& b, double eps) {
    return a.lo.x <= b.hi.x + eps && b.lo.x <= a.hi.x + eps && a.lo.y <= b.hi.y + eps && b.lo.y <= a.hi.y + eps;
}

QuadCurve reversed(const QuadCurve& c) { return {c.p2, c.p1, c.p0}; }

// [SECTION] cleaning

struct SourceCurve {
    QuadCurve c;
    int contour = 0, index = 0, count = 0;  // position in its contour of `count` curves
    Box box;
};

// Drops curves too short to have a direction and closes the gap they leave.
std::vector<std::vector<QuadCurve>> cleanContours(const Outline& outline) {
    std::vector<std::vector<QuadCurve>> out;
    for (const auto& contour : outline.contours) {
        std::vector<QuadCurve> kept;
        for (const auto& c : contour.curves) {
            if (polygonLength(c) <= kMinCurveEm) continue;
            Vec2 d = c.p2 - c.p0, e = c.p1 - c.p0;
            bool collinear = std::abs(cross(e, d)) <= 1e-9 * glm::length(e) * glm::length(d);
            if (!collinear) {
                kept.push_back(c);
                continue;
            }
            // A straight curve is a segment; one whose control point lies beyond an end runs
            // out and back, so it is two segments meeting in a cusp.
            double len = glm::length(d) > 0.0 ? glm::length(d) : glm::length(e);
            Vec2 u = glm::length(d) > 0.0 ? d / len : e / len;
            double b = glm::dot(e, u), cEnd = glm::dot(d, u), den = -2.0 * b + cEnd;
            double tTurn = std::abs(den) > 0.0 ? -b / den : 0.5;
            if (tTurn > 1e-9 && tTurn < 1.0 - 1e-9 && glm::dot(e, c.p2 - c.p1) < 0.0) {
                Vec2 turn = c.eval(tTurn);
                kept.push_back({c.p0, 0.5 * (c.p0 + turn), turn});
                kept.push_back({turn, 0.5 * (turn + c.p2), c.p2});
            } else {
                kept.push_back({c.p0, 0.5 * (c.p0 + c.p2), c.p2});
            }
        }
        for (auto it = kept.begin(); it != kept.end();)
            it = polygonLength(*it) <= kMinCurveEm ? kept.erase(it) : it + 1;
        if (kept.empty()) continue;
        for (std::size_t i = 0; i < kept.size(); ++i) kept[i].p0 = kept[(i + kept.size() - 1) % kept.size()].p2;
        out.push_back(std::move(kept));
    }
    return out;
}

// [SECTION] curve–curve intersection

struct PairSearch {
    const QuadCurve& a;
    const QuadCurve& b;
    std::vector<double>& splitsA;
    std::vector<double>& splitsB;
    int adjacency;  // +1: b starts where a ends; −1: a starts where b ends; 2: both; 0: none
    bool hit = false;  // the curves meet (a crossing, at an end point too, or an overlap)
};

// Polishes a crossing a(s) = b(t) by Newton's method on both parameters.
bool polish(const QuadCurve& a, const QuadCurve& b, double& s, double& t) {
    for (int k = 0; k < 16; ++k) {
        Vec2 f = a.eval(s) - b.eval(t);
        Vec2 da = a.derivative(s), db = b.derivative(t);
        double det = db.x * da.y - da.x * db.y;
        if (std::abs(det) < 1e-300) break;
        double ds = (f.x * db.y - db.x * f.y) / det;
        double dt = (f.x * da.y - da.x * f.y) / det;
        s = std::clamp(s + ds, -0.5, 1.5);
        t = std::clamp(t + dt, -0.5, 1.5);
        if (std::abs(ds) + std::abs(dt) < 1e-15) break;
    }
    return glm::length(a.eval(s) - b.eval(t)) < 10 * kFlatEm;
}

bool isJoint(const PairSearch& p, double s, double t) {
    bool endStart = s > 1.0 - kJoinEps && t < kJoinEps;    // a's end = b's start
    bool startEnd = s < kJoinEps && t > 1.0 - kJoinEps;    // a's start = b's end
    return ((p.adjacency == 1 || p.adjacency == 2) && endStart) || ((p.adjacency == -1 || p.adjacency == 2) && startEnd);
}

// Records a crossing near a(s) = b(t) once Newton's method has pinned it on both curves.
void addCrossing(PairSearch& p, double s, double t) {
    if (!polish(p.a, p.b, s, t)) return;
    if (s < -kParamEps || s > 1 + kParamEps || t < -kParamEps || t > 1 + kParamEps) return;
    s = std::clamp(s, 0.0, 1.0);
    t = std::clamp(t, 0.0, 1.0);
    if (isJoint(p, s, t)) return;
    // Even at an end point (no split there) the contours meet, so the fill changes along them.
    p.hit = true;
    p.splitsA.push_back(s);
    p.splitsB.push_back(t);
}

// A quadratic within kFlatEm of its chord is treated as the chord, then polished on the curve.
bool isFlat(const QuadCurve& c) { return glm::length(c.p0 - 2.0 * c.p1 + c.p2) * 0.25 < kFlatEm; }

// Both flat: the chords cross, or overlap when collinear (each overlap end splits both).
void intersectSegments(PairSearch& p) {
    const QuadCurve &qa = p.a, &qb = p.b;
    Vec2 d1 = qa.p2 - qa.p0, d2 = qb.p2 - qb.p0, w = qb.p0 - qa.p0;
    double l1 = glm::length(d1), l2 = glm::length(d2);
    if (l1 == 0.0 || l2 == 0.0) return;
    double den = cross(d1, d2);
    if (std::abs(den) > 1e-9 * l1 * l2) {
        double s = cross(w, d2) / den, t = cross(w, d1) / den;
        if (s >= -0.01 && s <= 1.01 && t >= -0.01 && t <= 1.01) addCrossing(p, s, t);
        return;
    }
    if (std::abs(cross(d1, w)) / l1 > 2 * kFlatEm) return;
    double q0 = glm::dot(w, d1) / (l1 * l1), q1 = glm::dot(qb.p2 - qa.p0, d1) / (l1 * l1);
    double lo = std::max(0.0, std::min(q0, q1)), hi = std::min(1.0, std::max(q0, q1));
    if ((hi - lo) * l1 < kMinCurveEm) return;
    double r0 = glm::dot(qa.p0 - qb.p0, d2) / (l2 * l2), r1 = glm::dot(qa.p2 - qb.p0, d2) / (l2 * l2);
    p.hit = true;
    p.splitsA.push_back(lo);
    p.splitsA.push_back(hi);
    p.splitsB.push_back(std::clamp(std::min(r0, r1), 0.0, 1.0));
    p.splitsB.push_back(std::clamp(std::max(r0, r1), 0.0, 1.0));
}

// One flat (the segment), one curved: the curve's signed distance to the segment's line is
// a quadratic in its parameter.
void intersectSegmentCurve(PairSearch& p, bool aIsSegment) {
    const QuadCurve& seg = aIsSegment ? p.a : p.b;
    const QuadCurve& cur = aIsSegment ? p.b : p.a;
    Vec2 d = seg.p2 - seg.p0;
    double dd = glm::dot(d, d);
    if (dd == 0.0) return;
    double f0 = cross(d, cur.p0 - seg.p0), f1 = cross(d, cur.p1 - seg.p0), f2 = cross(d, cur.p2 - seg.p0);
    std::array<double, 2> roots{};
    int n = solveQuadratic(f0 - 2.0 * f1 + f2, 2.0 * (f1 - f0), f0, roots);
    for (int i = 0; i < n; ++i) {
        double u = roots[i];
        if (u < -0.01 || u > 1.01) continue;
        double t = glm::dot(cur.eval(u) - seg.p0, d) / dd;
        if (t < -0.01 || t > 1.01) continue;
        if (aIsSegment) addCrossing(p, t, u);
        else addCrossing(p, u, t);
    }
}

// The parameter of point q on the parabola of c, from its barycentric coordinates in c's
// control triangle: s = λ2 / (λ2 + λ1 / 2).
double parabolaParameter(const QuadCurve& c, Vec2 q) {
    Vec2 e1 = c.p1 - c.p0, e2 = c.p2 - c.p0, r = q - c.p0;
    double m1 = cross(r, e2), m2 = cross(e1, r);
    return m2 / (m2 + 0.5 * m1);
}

// Power-basis polynomials in t, lowest degree first.
using Poly2 = std::array<double, 3>;
using Poly4 = std::array<double, 5>;
Poly4 product(const Poly2& a, const Poly2& b) {
    Poly4 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i + j] += a[i] * b[j];
    return r;
}
double evalPoly(const Poly4& p, double t) { return (((p[4] * t + p[3]) * t + p[2]) * t + p[1]) * t + p[0]; }

// Both curved: with μ the barycentric coordinates of a point in b's control triangle (scaled
// by the triangle's doubled area D), b's parabola is μ1² = 4 μ0 μ2; along a(t) that is a
// quartic, whose roots in [0, 1] are bracketed between the roots of its derivative.
void intersectCurves(PairSearch& p) {
    const QuadCurve &a = p.a, &b = p.b;
    Vec2 e1 = b.p1 - b.p0, e2 = b.p2 - b.p0;
    double D = cross(e1, e2);
    // a(t) − b.p0 in the power basis, then the μ's as quadratics in t.
    Vec2 c0 = a.p0 - b.p0, c1 = 2.0 * (a.p1 - a.p0), c2 = a.p0 - 2.0 * a.p1 + a.p2;
    Poly2 mu1 = {cross(c0, e2), cross(c1, e2), cross(c2, e2)};
    Poly2 mu2 = {cross(e1, c0), cross(e1, c1), cross(e1, c2)};
    Poly2 mu0 = {D - mu1[0] - mu2[0], -mu1[1] - mu2[1], -mu1[2] - mu2[2]};
    Poly4 f = product(mu1, mu1), g = product(mu0, mu2);
    double scale = 0.0;
    for (int i = 0; i < 5; ++i) {
        f[i] -= 4.0 * g[i];
        scale = std::max(scale, std::abs(f[i]));
    }
    double size = glm::length(e1) + glm::length(e2) + glm::length(c1) + glm::length(c2);
    if (scale <= 1e-18 * std::pow(size, 4)) {
        // The same parabola: where each curve's ends fall on the other split both.
        for (int side = 0; side < 2; ++side) {
            const QuadCurve& from = side == 0 ? a : b;
            const QuadCurve& onto = side == 0 ? b : a;
            for (Vec2 end : {from.p0, from.p2}) {
                double s = parabolaParameter(onto, end);
                if (!std::isfinite(s) || s < -kParamEps || s > 1.0 + kParamEps || glm::length(onto.eval(s) - end) >= 10 * kFlatEm)
                    continue;
                p.hit = true;
                (side == 0 ? p.splitsB : p.splitsA).push_back(s);
            }
        }
        return;
    }
    std::array<double, 3> crit{};
    int nc = solveCubic(4.0 * f[4], 3.0 * f[3], 2.0 * f[2], f[1], crit);
    std::array<double, 5> knots{};
    int nk = 0;
    knots[nk++] = 0.0;
    for (int i = 0; i < nc; ++i)
        if (crit[i] > 0.0 && crit[i] < 1.0) knots[nk++] = crit[i];
    knots[nk++] = 1.0;  // ascending: solveCubic sorts its roots
    for (int k = 0; k + 1 < nk; ++k) {
        double lo = knots[k], hi = knots[k + 1];
        double flo = evalPoly(f, lo), fhi = evalPoly(f, hi);
        if (flo == 0.0 && k > 0) continue;  // counted as the previous interval's end
        if ((flo > 0.0) == (fhi > 0.0) && fhi != 0.0 && flo != 0.0) continue;
        // f is monotone on [lo, hi]: bisection.
        for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
            double mid = 0.5 * (lo + hi), fm = evalPoly(f, mid);
            if ((fm > 0.0) == (flo > 0.0) && fm != 0.0) lo = mid, flo = fm;
            else hi = mid;
        }
        double t = 0.5 * (lo + hi);
        Vec2 q = a.eval(t) - b.p0;
        double m1 = cross(q, e2), m2 = cross(e1, q), m0 = D - m1 - m2;
        // On the parabola's arc between b's ends all three μ share D's sign.
        if (m0 * D < -1e-9 * D * D || m1 * D < -1e-9 * D * D || m2 * D < -1e-9 * D * D) continue;
        double s = parabolaParameter(b, a.eval(t));
        if (std::isfinite(s)) addCrossing(p, t, s);
    }
}

void intersect(PairSearch& p) {
    bool fa = isFlat(p.a), fb = isFlat(p.b);
    if (fa && fb) intersectSegments(p);
    else if (fa || fb) intersectSegmentCurve(p, fa);
    else intersectCurves(p);
}

// [SECTION] fill classification

// +1: filled on the left only, −1: on the right only, 0: the same both sides (not boundary).
int fillSide(const Outline& outline, const QuadCurve& piece) {
    Vec2 m = piece.eval(0.5), d = piece.derivative(0.5);
    if (glm::length(d) < 1e-12) d = piece.p2 - piece.p0;
    double l = glm::length(d);
    if (l == 0.0) return 0;
    Vec2 n(-d.y / l, d.x / l);
    bool left = windingNumber(outline, m + kSideEm * n) != 0;
    bool right = windingNumber(outline, m - kSideEm * n) != 0;
    return left == right ? 0 : (left ? 1 : -1);
}

// [SECTION] linking

struct Piece {
    QuadCurve c;  // oriented with the fill on its left
    int source = 0;
    bool used = false;
};

std::vector<std::vector<QuadCurve>> linkPieces(std::vector<Piece>& pieces) {
    std::vector<std::vector<QuadCurve>> out;
    // Same-direction duplicates (coincident contours) would link ambiguously: keep one.
    std::vector<std::size_t> byX(pieces.size());
    for (std::size_t i = 0; i < pieces.size(); ++i) byX[i] = i;
    std::sort(byX.begin(), byX.end(), [&](std::size_t a, std::size_t b) { return pieces[a].c.p0.x < pieces[b].c.p0.x; });
    auto startsNear = [&](Vec2 p, auto&& visit) {
        auto it = std::lower_bound(byX.begin(), byX.end(), p.x - kLinkEm,
                                   [&](std::size_t i, double x) { return pieces[i].c.p0.x < x; });
        for (; it != byX.end() && pieces[*it].c.p0.x <= p.x + kLinkEm; ++it)
            if (glm::length(pieces[*it].c.p0 - p) <= kLinkEm) visit(*it);
    };
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (pieces[i].used) continue;
        startsNear(pieces[i].c.p0, [&](std::size_t j) {
            if (j > i && !pieces[j].used && glm::length(pieces[j].c.p2 - pieces[i].c.p2) <= kLinkEm &&
                glm::length(pieces[j].c.eval(0.5) - pieces[i].c.eval(0.5)) <= kLinkEm)
                pieces[j].used = true;
        });
    }
    for (std::size_t first = 0; first < pieces.size(); ++first) {
        if (pieces[first].used) continue;
        std::vector<QuadCurve> contour;
        std::size_t cur = first;
        pieces[cur].used = true;
        contour.push_back(pieces[cur].c);
        for (;;) {
            Vec2 end = contour.back().p2;
            if (contour.size() > 1 && glm::length(end - contour.front().p0) <= kLinkEm) break;
            // Prefer the piece that continued this one in the outline; at a crossing any
            // unused piece starting there closes a valid boundary loop.
            std::size_t next = pieces.size();
            startsNear(end, [&](std::size_t j) {
                if (pieces[j].used) return;
                if (next == pieces.size() || pieces[j].source == pieces[cur].source + 1) next = j;
            });
            if (next == pieces.size()) break;
            pieces[next].used = true;
            QuadCurve c = pieces[next].c;
            c.p0 = end;
            contour.push_back(c);
            cur = next;
        }
        // Closed within the link tolerance: make it exact. (A chain that does not close is
        // kept open; its gap reads as a corner.)
        if (glm::length(contour.back().p2 - contour.front().p0) <= kLinkEm) contour.back().p2 = contour.front().p0;
        out.push_back(std::move(contour));
    }
    return out;
}

}  // namespace

std::vector<std::vector<QuadCurve>> filledBoundary(const Outline& outline) {
    std::vector<std::vector<QuadCurve>> contours = cleanContours(outline);
    std::vector<SourceCurve> src;
    for (std::size_t k = 0; k < contours.size(); ++k)
        for (std::size_t i = 0; i < contours[k].size(); ++i)
            src.push_back({contours[k][i], static_cast<int>(k), static_cast<int>(i),
                           static_cast<int>(contours[k].size()), controlBox(contours[k][i])});

    // Every pair of curves whose boxes overlap, by a sweep in x.
    std::vector<std::vector<double>> splits(src.size());
    std::vector<bool> touched(contours.size(), false);
    std::vector<std::size_t> order(src.size());
    for (std::size_t i = 0; i < src.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return src[a].box.lo.x < src[b].box.lo.x; });
    for (std::size_t oi = 0; oi < order.size(); ++oi) {
        const SourceCurve& A = src[order[oi]];
        for (std::size_t oj = oi + 1; oj < order.size() && src[order[oj]].box.lo.x <= A.box.hi.x + 1e-12; ++oj) {
            const SourceCurve& B = src[order[oj]];
            if (!overlaps(A.box, B.box, 1e-12)) continue;
            int adjacency = 0;
            if (A.contour == B.contour) {
                bool bAfter = (A.index + 1) % A.count == B.index, aAfter = (B.index + 1) % B.count == A.index;
                adjacency = bAfter && aAfter ? 2 : (bAfter ? 1 : (aAfter ? -1 : 0));
            }
            PairSearch p{A.c, B.c, splits[order[oi]], splits[order[oj]], adjacency};
            intersect(p);
            if (p.hit) touched[A.contour] = touched[B.contour] = true;
        }
    }

    for (std::size_t i = 0; i < src.size(); ++i) {
        auto& s = splits[i];
        std::sort(s.begin(), s.end());
        std::vector<double> u;
        for (double t : s)
            if (t > kParamEps && t < 1.0 - kParamEps && (u.empty() || t - u.back() > kParamEps)) u.push_back(t);
        s = std::move(u);
    }

    std::vector<std::vector<QuadCurve>> out;
    std::vector<Piece> pool;
    std::size_t base = 0;
    int counter = 0;
    for (std::size_t k = 0; k < contours.size(); ++k) {
        const std::size_t n = contours[k].size();
        if (!touched[k]) {
            // No crossing: the fill on either side is the same all along the contour.
            int side = fillSide(outline, contours[k][0]);
            if (side == 1) out.push_back(contours[k]);
            if (side == -1) {
                std::vector<QuadCurve> r;
                for (std::size_t i = n; i-- > 0;) r.push_back(reversed(contours[k][i]));
                out.push_back(std::move(r));
            }
        } else {
            for (std::size_t i = 0; i < n; ++i) {
                const QuadCurve& c = contours[k][i];
                std::vector<double> ts = {0.0};
                ts.insert(ts.end(), splits[base + i].begin(), splits[base + i].end());
                ts.push_back(1.0);
                for (std::size_t j = 0; j + 1 < ts.size(); ++j) {
                    QuadCurve piece = subCurve(c, ts[j], ts[j + 1]);
                    // Pieces are numbered in outline order (from 1, so a reversed one can be
                    // negative): a piece's successor, in either direction, is numbered one more.
                    int id = ++counter;
                    if (polygonLength(piece) <= kMinCurveEm) continue;
                    int side = fillSide(outline, piece);
                    if (side == 1) pool.push_back({piece, id});
                    if (side == -1) pool.push_back({reversed(piece), -id});
                }
            }
        }
        base += n;
    }
    for (auto& c : linkPieces(pool)) out.push_back(std::move(c));
    return out;
}

}  // namespace gs
