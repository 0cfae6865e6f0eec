#include "overlap_removal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

#include "curve_crossings.h"
#include "curve_math.h"

namespace gs {

namespace {

// Pairs of curves whose hulls meet, and crossings, per outline: past these (tens of thousands of
// curves, or a star of segments through one point) the outline is left as it is.
constexpr long kMaxPairs = 2000000;
constexpr int kMaxCrossings = 20000;
// Ray tests to classify the pieces of crossed contours (each against every piece): about a second.
constexpr long kMaxClassifyTests = 50000000;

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

// Where the pieces could not be classified: each contour turned so that its fill lies on its
// left beside the middle of its longest curve (one buried in ink, filled both sides, stays).
// True when one was turned.
bool orientByOwnFill(Outline& o, bool evenOdd) {
    constexpr double kSideEm = 1e-7;  // far below a pixel, far above round-off at ±64 em
    const Outline before = o;         // the fill is the input's, whatever was turned already
    bool turned = false;
    for (std::size_t k = 0; k < o.contours.size(); ++k) {
        const auto& curves = o.contours[k].curves;
        auto longest = std::max_element(curves.begin(), curves.end(), [](const QuadCurve& a, const QuadCurve& b) {
            return glm::length(a.p2 - a.p0) + glm::length(a.p1 - a.p0) < glm::length(b.p2 - b.p0) + glm::length(b.p1 - b.p0);
        });
        if (longest == curves.end()) continue;
        Vec2 m = longest->eval(0.5), d = longest->derivative(0.5);
        if (d == Vec2(0.0)) d = longest->p2 - longest->p0;
        if (d == Vec2(0.0)) continue;
        Vec2 n = kSideEm * Vec2(-d.y, d.x) / glm::length(d);
        if (!filled(windingNumber(before, m + n), evenOdd) && filled(windingNumber(before, m - n), evenOdd)) {
            o.reverseContour(k);
            turned = true;
        }
    }
    return turned;
}

}  // namespace

OverlapRemoval removeOverlaps(const Outline& input, const OverlapOptions& options) {
    const bool evenOdd = options.evenOdd;
    Outline outline = input;
    const bool cleaned = options.clean && removeDegenerateCurves(outline);
    if (cleaned) outline.cubicContours.clear(), outline.cubicErrorEm = 0;  // no longer the same contours
    OverlapRemoval out;
    out.outline = outline;
    out.changed = cleaned;
    auto unresolved = [&] {
        out.resolved = false;
        out.outline = outline;
        out.changed = (options.fillLeft && orientByOwnFill(out.outline, evenOdd)) || cleaned;
        return out;
    };
    struct Ref {
        int contour;
        QuadCurve c;
        std::size_t next = 0;  // the curve after it in its contour
    };
    std::vector<Ref> curves;
    for (std::size_t k = 0; k < outline.contours.size(); ++k) {
        const std::size_t first = curves.size();
        for (const auto& c : outline.contours[k].curves)
            if (!(c.p0 == c.p1 && c.p1 == c.p2)) curves.push_back({static_cast<int>(k), c, curves.size() + 1});
        if (curves.size() > first) curves.back().next = first;
    }
    const std::size_t n = curves.size();
    if (n == 0) return out;
    // Contours that another curve (of theirs or not) meets away from a joint: the fill beside
    // them may change along them even where nothing splits (a vertex on another's edge).
    std::vector<char> met(outline.contours.size(), 0);
    auto joint = [&](std::size_t i, std::size_t j, Vec2 p) {
        return (curves[i].next == j && glm::length(curves[i].c.p2 - p) <= kSnapEm) ||
               (curves[j].next == i && glm::length(curves[i].c.p0 - p) <= kSnapEm);
    };

    // 1. Where curves cross: every pair whose hulls meet (a sweep along x).
    std::vector<std::vector<Split>> splits(n);
    std::vector<Box> hulls(n);
    for (std::size_t i = 0; i < n; ++i) hulls[i] = controlHull(curves[i].c);
    std::vector<std::size_t> byX(n);
    std::iota(byX.begin(), byX.end(), std::size_t(0));
    std::sort(byX.begin(), byX.end(), [&](std::size_t p, std::size_t q) { return hulls[p].lo.x < hulls[q].lo.x; });
    long pairs = 0;
    for (std::size_t u = 0; u < n; ++u)
        for (std::size_t v = u + 1; v < n && hulls[byX[v]].lo.x <= hulls[byX[u]].hi.x + kSnapEm; ++v) {
            const std::size_t i = std::min(byX[u], byX[v]), j = std::max(byX[u], byX[v]);
            if (!hullsMeet(hulls[i], hulls[j], kSnapEm)) continue;
            if (++pairs > kMaxPairs || out.crossings > kMaxCrossings)
                return unresolved();  // far past any font's glyph: not worth the time
            const QuadCurve &A = curves[i].c, &B = curves[j].c;
            if (sameCurve(A, B)) continue;  // coincident whole: merged below
            if (curves[i].next == j && A.p2 == B.p0 && onlyTheJoint(A.p2, {A.p0, A.p1}, {B.p1, B.p2})) continue;
            if (curves[j].next == i && B.p2 == A.p0 && onlyTheJoint(A.p0, {A.p1, A.p2}, {B.p0, B.p1})) continue;
            std::vector<CurveHit> hits;
            if (!findCurveHits(A, B, hits)) return unresolved();
            // A hit this near a curve's end is the end.
            auto nearEnd = [](const QuadCurve& c, double t) {
                Vec2 p = c.eval(t);
                return glm::length(p - c.p0) <= kSnapEm || glm::length(p - c.p2) <= kSnapEm;
            };
            for (const CurveHit& h : hits) {
                bool endA = nearEnd(A, h.t), endB = nearEnd(B, h.s);
                if (!(endA && endB) || !joint(i, j, A.eval(h.t))) met[curves[i].contour] = met[curves[j].contour] = 1;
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
            pieces.push_back({c, curves[i].contour, isStraightOneWay(curves[i].c)});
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

    // 4. Which side of each group is filled. A contour no other curve meets or runs along has
    // the same windings beside it everywhere: one sample for all its pieces.
    std::vector<char> involved = met;
    for (const auto& p : pieces)
        if (groupSize[p.group] > 1) involved[p.contour] = 1;
    long involvedPieces = 0;
    for (const auto& p : pieces) involvedPieces += involved[p.contour];
    if (involvedPieces * static_cast<long>(pieces.size()) > kMaxClassifyTests) return unresolved();
    std::vector<int> verdict(groups, 2);  // +1 keep, −1 keep reversed, 0 drop; 2 not yet known
    std::vector<int> contourVerdict(outline.contours.size(), 2);
    std::vector<Box> pieceHulls(pieces.size());
    for (std::size_t k = 0; k < pieces.size(); ++k) pieceHulls[k] = controlHull(pieces[k].c);
    auto classify = [&](const Piece& rep) {
        const QuadCurve& c = rep.c;
        Vec2 m = c.eval(0.5), T = c.derivative(0.5);
        if (T == Vec2(0.0)) T = c.p2 - c.p0;
        // Rays along x for a steep piece, along y (the frame mirrored) for a flat one, so the
        // ray leaves the piece at a clear angle.
        const bool swap = std::abs(T.x) > std::abs(T.y);
        auto fx = [swap](Vec2 p) { return swap ? p.y : p.x; };
        auto fy = [swap](Vec2 p) { return swap ? p.x : p.y; };
        // A hook meets the line of its ray a second time (t2, the other root of fy(c(t)) = fy(m));
        // the group's own crossings are not counted, so the ray then goes the other way (−x).
        const double a = fy(c.p0) - 2 * fy(c.p1) + fy(c.p2), b = 2 * (fy(c.p1) - fy(c.p0));
        const double t2 = a != 0 ? -b / a - 0.5 : -1;
        const bool flip = t2 >= 0 && t2 <= 1 && std::abs(t2 - 0.5) > 1e-9 && fx(c.eval(t2)) > fx(m);
        auto fr = [&](Vec2 p) { return Vec2(flip ? -fx(p) : fx(p), fy(p)); };
        const Vec2 mf = fr(m);
        int w = 0, mu = 0;
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            const Piece& q = pieces[k];
            if (q.group == rep.group) {
                mu += q.dir;
                continue;
            }
            // A piece whose control hull the ray misses adds nothing (crossingWinding's own
            // test, on the exact bounds inside the hull, would say so at more cost).
            const Box& h = pieceHulls[k];
            const double xMax = flip ? -fx(h.lo) : fx(h.hi);
            if (mf.y < fy(h.lo) || mf.y > fy(h.hi) || mf.x >= xMax) continue;
            w += crossingWinding({fr(q.c.p0), fr(q.c.p1), fr(q.c.p2)}, mf);
        }
        mu *= rep.dir;  // relative to this piece
        // Just left of a rising piece the ray crosses it: the left side counts μ more.
        bool rising = fy(T) > 0;
        int wl = rising ? w + mu : w, wr = rising ? w : w - mu;
        if (swap != flip) std::tie(wl, wr) = std::make_pair(-wr, -wl);  // a mirror swaps sides and signs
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

    // 5. Which way each piece stays (+1, −1 reversed, 0 dropped), and per contour whether all
    // its pieces agree (2: they do not).
    std::vector<int> contourSign(outline.contours.size(), 0);
    for (const auto& p : pieces) {
        int v = verdict[p.group] * p.dir;  // this piece's own direction
        if (v == 0) changed = true;
        int& s = contourSign[p.contour];
        s = s == 0 ? v : (s == v ? s : 2);
    }
    if (!changed && std::find(contourSign.begin(), contourSign.end(), 2) == contourSign.end()) {
        // Every piece stays, each contour's all one way: the input, its backward contours
        // reversed, has windings 0 and 1 only, splits or not. All backward (windings 0 and −1)
        // is as good where the caller does not ask for the filled side on the left.
        bool forward = std::find(contourSign.begin(), contourSign.end(), 1) != contourSign.end();
        if (!forward && !options.fillLeft) return out;
        bool turned = false;
        for (std::size_t k = 0; k < contourSign.size(); ++k)
            if (contourSign[k] == -1) out.outline.reverseContour(k), turned = true;
        out.changed = cleaned || turned;
        return out;
    }
    // 6. The kept pieces, oriented filled-side-left: a contour no other curve meets as it was
    // (or reversed, or dropped), in the input's order; the others' pieces chained into loops.
    Outline result;
    std::vector<QuadCurve> kept;
    std::vector<char> seen(groups, 0);
    for (std::size_t a = 0, b = 0; a < pieces.size(); a = b) {
        const int k = pieces[a].contour;
        for (b = a; b < pieces.size() && pieces[b].contour == k;) ++b;
        if (!involved[k]) {
            if (contourVerdict[k] == 0) continue;
            Contour c;
            for (std::size_t q = a; q < b; ++q) c.curves.push_back(pieces[q].c);
            result.contours.push_back(std::move(c));
            if (contourVerdict[k] < 0) result.reverseContour(result.contours.size() - 1);
            continue;
        }
        for (std::size_t q = a; q < b; ++q) {
            const Piece& p = pieces[q];
            int v = verdict[p.group] * p.dir;
            if (v == 0 || seen[p.group]) continue;
            seen[p.group] = 1;
            if (v > 0) kept.push_back(p.c);
            else kept.push_back({p.c.p2, p.c.p1, p.c.p0});
        }
    }
    std::multimap<std::pair<double, double>, int> starts;
    for (std::size_t k = 0; k < kept.size(); ++k) starts.insert({{kept[k].p0.x, kept[k].p0.y}, static_cast<int>(k)});
    std::vector<char> used(kept.size(), 0);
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
            if (next < 0) return unresolved();  // an open chain: the classification disagreed with itself
            cur = next;
        }
        result.contours.push_back(std::move(loop));
    }
    out.outline = std::move(result);
    out.changed = true;
    return out;
}

std::vector<std::vector<QuadCurve>> filledBoundary(const Outline& outline) {
    OverlapRemoval r = removeOverlaps(outline, {.evenOdd = false, .fillLeft = true, .clean = true});
    std::vector<std::vector<QuadCurve>> out;
    for (auto& c : r.outline.contours) out.push_back(std::move(c.curves));
    return out;
}

}  // namespace gs
