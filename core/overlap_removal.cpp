#include "overlap_removal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

#include "curve_math.h"

namespace gs {

namespace {

// Points this close are one point: far below any pixel (2·10⁻⁶ px at 2,000 px per em) and far
// above double round-off at the ±64 em outlines allow.
constexpr double kSnapEm = 1e-9;
// A sub-curve this close to its chord meets others as a segment.
constexpr double kFlatEm = 1e-12;
// Subdivision steps a pair may take: past it the pair runs together over a length (partly
// coincident curved pieces), which this file does not resolve.
constexpr int kMaxSteps = 50000;
// Pairs of curves whose hulls meet, and crossings, per outline: past these (tens of thousands of
// curves, or a star of segments through one point) the outline is left as it is.
constexpr long kMaxPairs = 2000000;
constexpr int kMaxCrossings = 20000;
// Ray tests to classify the pieces of crossed contours (each against every piece): about a second.
constexpr long kMaxClassifyTests = 50000000;

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

Box hull(const QuadCurve& c) {
    Box b;
    b.add(c.p0), b.add(c.p1), b.add(c.p2);
    return b;
}

bool meet(const Box& a, const Box& b, double eps) {
    return a.lo.x <= b.hi.x + eps && b.lo.x <= a.hi.x + eps && a.lo.y <= b.hi.y + eps && b.lo.y <= a.hi.y + eps;
}

// A straight curve traversed one way: its control point on the chord, between the ends.
bool straight(const QuadCurve& c) {
    Vec2 d = c.p2 - c.p0;
    double len2 = glm::dot(d, d);
    if (len2 == 0) return false;
    double f1 = glm::dot(c.p1 - c.p0, d) / len2;
    return std::abs(cross(d, c.p1 - c.p0)) <= 1e-13 * len2 && f1 >= 0 && f1 <= 1;
}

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

struct Hit {
    double t, s;  // on the first and the second curve of the pair
};

// Intersections of two curves by subdivision of the one with the larger hull, down to segments.
struct PairFinder {
    std::vector<Hit>& hits;
    int steps = 0;

    bool find(const QuadCurve& a, double a0, double a1, const QuadCurve& b, double b0, double b1) {
        if (++steps > kMaxSteps) return false;
        Box ha = hull(a), hb = hull(b);
        if (!meet(ha, hb, kSnapEm)) return true;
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
void refine(const QuadCurve& A, const QuadCurve& B, Hit& h) {
    for (int k = 0; k < 4; ++k) {
        Vec2 F = A.eval(h.t) - B.eval(h.s);
        Vec2 da = A.derivative(h.t), db = B.derivative(h.s);
        double det = -cross(da, db);
        if (std::abs(det) < 1e-300) return;
        Hit n{h.t + cross(F, db) / det, h.s + cross(F, da) / det};
        if (n.t < 0 || n.t > 1 || n.s < 0 || n.s > 1) return;
        if (glm::length(A.eval(n.t) - B.eval(n.s)) >= glm::length(F)) return;
        h = n;
    }
}

// Two straight curves on one line: each splits where the other ends inside it.
bool collinearHits(const QuadCurve& a, const QuadCurve& b, std::vector<Hit>& hits) {
    if (!straight(a) || !straight(b)) return false;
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

bool sameCurve(const QuadCurve& a, const QuadCurve& b) {
    return (a.p0 == b.p0 && a.p1 == b.p1 && a.p2 == b.p2) || (a.p0 == b.p2 && a.p1 == b.p1 && a.p2 == b.p0);
}

struct Split {
    double t;
    Vec2 point;  // where the pieces meet: the mean of both curves' points at the hit
};

struct Piece {
    QuadCurve c;
    int contour = 0;
    bool straight = false;
    int group = -1;  // coincident pieces share one
    int dir = 1;     // +1 along the group's first piece, −1 against it
};

bool filled(int w, bool evenOdd) { return evenOdd ? (w % 2) != 0 : w != 0; }

}  // namespace

OverlapRemoval removeOverlaps(const Outline& outline, bool evenOdd) {
    OverlapRemoval out;
    out.outline = outline;
    struct Ref {
        int contour;
        QuadCurve c;
    };
    std::vector<Ref> curves;
    for (std::size_t k = 0; k < outline.contours.size(); ++k)
        for (const auto& c : outline.contours[k].curves)
            if (!(c.p0 == c.p1 && c.p1 == c.p2)) curves.push_back({static_cast<int>(k), c});
    const std::size_t n = curves.size();
    if (n == 0) return out;

    // 1. Where curves cross: every pair whose hulls meet (a sweep along x).
    std::vector<std::vector<Split>> splits(n);
    std::vector<Box> hulls(n);
    for (std::size_t i = 0; i < n; ++i) hulls[i] = hull(curves[i].c);
    std::vector<std::size_t> byX(n);
    std::iota(byX.begin(), byX.end(), std::size_t(0));
    std::sort(byX.begin(), byX.end(), [&](std::size_t p, std::size_t q) { return hulls[p].lo.x < hulls[q].lo.x; });
    long pairs = 0;
    for (std::size_t u = 0; u < n; ++u)
        for (std::size_t v = u + 1; v < n && hulls[byX[v]].lo.x <= hulls[byX[u]].hi.x + kSnapEm; ++v) {
            const std::size_t i = std::min(byX[u], byX[v]), j = std::max(byX[u], byX[v]);
            if (!meet(hulls[i], hulls[j], kSnapEm)) continue;
            if (++pairs > kMaxPairs || out.crossings > kMaxCrossings) {
                out.resolved = false;  // far past any font's glyph: not worth the time
                return out;
            }
            const QuadCurve &A = curves[i].c, &B = curves[j].c;
            if (sameCurve(A, B)) continue;  // coincident whole: merged below
            std::vector<Hit> hits;
            if (!collinearHits(A, B, hits)) {
                PairFinder f{hits};
                if (!f.find(A, 0, 1, B, 0, 1)) {
                    out.resolved = false;
                    return out;
                }
                for (Hit& h : hits) refine(A, B, h);
            }
            // One point each: hits within kSnapEm on both curves are one crossing.
            std::sort(hits.begin(), hits.end(), [](const Hit& p, const Hit& q) { return p.t < q.t; });
            std::vector<Hit> kept;
            for (const Hit& h : hits) {
                bool dup = false;
                for (const Hit& k : kept)
                    dup = dup || (glm::length(A.eval(h.t) - A.eval(k.t)) <= kSnapEm &&
                                  glm::length(B.eval(h.s) - B.eval(k.s)) <= kSnapEm);
                if (!dup) kept.push_back(h);
            }
            // A hit this near a curve's end is the end.
            auto nearEnd = [](const QuadCurve& c, double t) {
                Vec2 p = c.eval(t);
                return glm::length(p - c.p0) <= kSnapEm || glm::length(p - c.p2) <= kSnapEm;
            };
            for (const Hit& h : kept) {
                bool endA = nearEnd(A, h.t), endB = nearEnd(B, h.s);
                if (endA && endB) continue;  // a shared vertex: nothing to split
                Vec2 x = 0.5 * (A.eval(h.t) + B.eval(h.s));
                if (!endA) splits[i].push_back({h.t, x});
                if (!endB) splits[j].push_back({h.s, x});
                ++out.crossings;
            }
        }

    // 2. Pieces between splits, their ends snapped: points within kSnapEm become one point,
    // an original vertex where one is among them.
    std::vector<Piece> pieces;
    std::vector<char> original;  // per piece end (2 per piece): an end of the input curve
    for (std::size_t i = 0; i < n; ++i) {
        auto& s = splits[i];
        std::sort(s.begin(), s.end(), [](const Split& p, const Split& q) { return p.t < q.t; });
        double t0 = 0;
        Vec2 a = curves[i].c.p0;
        bool aOriginal = true;
        for (std::size_t k = 0; k <= s.size(); ++k) {
            bool last = k == s.size();
            double t1 = last ? 1.0 : s[k].t;
            // Splits at one point (a crossing seen from several pairs) make one.
            if (!last && glm::length(s[k].point - a) <= kSnapEm) continue;
            QuadCurve c = subCurve(curves[i].c, t0, t1);
            c.p0 = a;
            c.p2 = last ? curves[i].c.p2 : s[k].point;
            pieces.push_back({c, curves[i].contour, straight(curves[i].c)});
            original.push_back(aOriginal);
            original.push_back(last);
            t0 = t1;
            a = c.p2;
            aOriginal = false;
        }
    }
    {
        std::vector<Vec2> pts;
        for (const auto& p : pieces) pts.push_back(p.c.p0), pts.push_back(p.c.p2);
        std::vector<int> order(pts.size()), root(pts.size());
        std::iota(order.begin(), order.end(), 0);
        std::iota(root.begin(), root.end(), 0);
        auto findRoot = [&](int k) {
            while (root[k] != k) k = root[k] = root[root[k]];
            return k;
        };
        std::sort(order.begin(), order.end(), [&](int p, int q) { return pts[p].x < pts[q].x; });
        for (std::size_t a = 0; a < order.size(); ++a)
            for (std::size_t b = a + 1; b < order.size() && pts[order[b]].x - pts[order[a]].x <= kSnapEm; ++b)
                if (std::abs(pts[order[b]].y - pts[order[a]].y) <= kSnapEm) {
                    int ra = findRoot(order[a]), rb = findRoot(order[b]);
                    if (ra == rb) continue;
                    // The root keeps an original vertex where the cluster has one.
                    if (original[rb] && !original[ra]) std::swap(ra, rb);
                    root[rb] = ra;
                }
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            pieces[k].c.p0 = pts[findRoot(static_cast<int>(2 * k))];
            pieces[k].c.p2 = pts[findRoot(static_cast<int>(2 * k + 1))];
        }
    }
    // Changed: a piece dropped or merged, or the kept ones turned different ways (step 5).
    bool changed = false;
    std::erase_if(pieces, [&](const Piece& p) { return p.c.p0 == p.c.p2 && glm::length(p.c.p1 - p.c.p0) <= kSnapEm; });

    // 3. Coincident pieces (a contour repeated, shared edges): one group, its net direction.
    std::map<std::pair<std::pair<double, double>, std::pair<double, double>>, std::vector<int>> byEnds;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        const QuadCurve& c = pieces[k].c;
        if (c.p0 == c.p2) continue;
        auto a = std::make_pair(c.p0.x, c.p0.y), b = std::make_pair(c.p2.x, c.p2.y);
        byEnds[a < b ? std::make_pair(a, b) : std::make_pair(b, a)].push_back(static_cast<int>(k));
    }
    int groups = 0;
    std::vector<int> groupSize;
    for (auto& [key, list] : byEnds)
        for (std::size_t u = 0; u < list.size(); ++u) {
            Piece& p = pieces[list[u]];
            if (p.group >= 0) continue;
            p.group = groups++;
            groupSize.push_back(1);
            for (std::size_t v = u + 1; v < list.size(); ++v) {
                Piece& q = pieces[list[v]];
                bool same = (p.straight && q.straight) || glm::length(p.c.p1 - q.c.p1) <= 1e-9;
                if (q.group >= 0 || !same) continue;
                q.group = p.group;
                q.dir = q.c.p0 == p.c.p0 ? 1 : -1;
                ++groupSize.back();
                changed = true;
            }
        }
    for (auto& p : pieces)
        if (p.group < 0) p.group = groups++, groupSize.push_back(1);

    // 4. Which side of each group is filled. A contour no other curve crosses or runs along has
    // the same windings beside it everywhere: one sample for all its pieces.
    std::vector<char> involved(outline.contours.size(), 0);
    for (std::size_t i = 0; i < n; ++i)
        if (!splits[i].empty()) involved[curves[i].contour] = 1;
    for (const auto& p : pieces)
        if (groupSize[p.group] > 1) involved[p.contour] = 1;
    long involvedPieces = 0;
    for (const auto& p : pieces) involvedPieces += involved[p.contour];
    if (involvedPieces * static_cast<long>(pieces.size()) > kMaxClassifyTests) {
        out.resolved = false;
        return out;
    }
    std::vector<int> verdict(groups, 2);  // +1 keep, −1 keep reversed, 0 drop; 2 not yet known
    std::vector<int> contourVerdict(outline.contours.size(), 2);
    auto classify = [&](const Piece& rep) {
        const QuadCurve& c = rep.c;
        Vec2 m = c.eval(0.5), T = c.derivative(0.5);
        if (T == Vec2(0.0)) T = c.p2 - c.p0;
        // Rays along x for a steep piece, along y (the frame mirrored) for a flat one, so the
        // ray leaves the piece at a clear angle.
        bool swap = std::abs(T.x) > std::abs(T.y);
        auto sw = [swap](Vec2 p) { return swap ? Vec2(p.y, p.x) : p; };
        int w = 0, mu = 0;
        for (const auto& q : pieces) {
            if (q.group == rep.group) {
                mu += q.dir;
                continue;
            }
            w += crossingWinding({sw(q.c.p0), sw(q.c.p1), sw(q.c.p2)}, sw(m));
        }
        mu *= rep.dir;  // relative to this piece
        // Just left of a rising piece the ray crosses it: the left side counts μ more.
        bool rising = (swap ? T.x : T.y) > 0;
        int wl = rising ? w + mu : w, wr = rising ? w : w - mu;
        if (swap) std::tie(wl, wr) = std::make_pair(-wr, -wl);  // a mirror swaps sides and signs
        return int(filled(wl, evenOdd)) - int(filled(wr, evenOdd));
    };
    for (const auto& p : pieces) {
        if (verdict[p.group] != 2) continue;
        if (!involved[p.contour]) {
            if (contourVerdict[p.contour] == 2) contourVerdict[p.contour] = classify(p);
            verdict[p.group] = contourVerdict[p.contour];
        } else {
            verdict[p.group] = classify(p) * p.dir;  // per the group's first piece
        }
    }

    // 5. The kept pieces, oriented filled-side-left, chained into closed contours. Where every
    // piece stays, each the way it ran (or each reversed), the input already has windings 0 and
    // 1 only (or 0 and −1): it comes back as it was, splits or not.
    std::vector<QuadCurve> kept;
    std::vector<char> seen(groups, 0);
    bool forward = false, backward = false;
    for (const auto& p : pieces) {
        int v = verdict[p.group] * p.dir;  // this piece's own direction
        if (v == 0) changed = true;
        forward = forward || v > 0;
        backward = backward || v < 0;
        if (v == 0 || seen[p.group]) continue;
        seen[p.group] = 1;
        if (v > 0) kept.push_back(p.c);
        else kept.push_back({p.c.p2, p.c.p1, p.c.p0});
    }
    if (forward && backward) changed = true;
    if (!changed) return out;
    std::multimap<std::pair<double, double>, int> starts;
    for (std::size_t k = 0; k < kept.size(); ++k) starts.insert({{kept[k].p0.x, kept[k].p0.y}, static_cast<int>(k)});
    std::vector<char> used(kept.size(), 0);
    Outline result;
    for (std::size_t k = 0; k < kept.size(); ++k) {
        if (used[k]) continue;
        Contour loop;
        int cur = static_cast<int>(k);
        while (true) {
            used[cur] = 1;
            loop.curves.push_back(kept[cur]);
            if (kept[cur].p2 == kept[k].p0) break;
            auto range = starts.equal_range({kept[cur].p2.x, kept[cur].p2.y});
            int next = -1;
            for (auto it = range.first; it != range.second && next < 0; ++it)
                if (!used[it->second]) next = it->second;
            if (next < 0) {  // an open chain: the classification disagreed with itself
                out.resolved = false;
                return out;
            }
            cur = next;
        }
        result.contours.push_back(std::move(loop));
    }
    out.outline = std::move(result);
    out.changed = true;
    return out;
}

}  // namespace gs
