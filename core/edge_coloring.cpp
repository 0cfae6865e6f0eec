// [SECTION] index: tangents and corners, short contours, proximity of edges, colouring.
#include "edge_coloring.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "curve_math.h"

namespace gs {

namespace {

Vec2 unitOr(Vec2 v, Vec2 fallback) {
    double l = glm::length(v);
    if (l > 0.0) return v / l;
    double lf = glm::length(fallback);
    return lf > 0.0 ? fallback / lf : Vec2(1.0, 0.0);
}

// A control point closer than this (relative to the curve's size) to an end point gives no
// reliable tangent there; the chord does.
constexpr double kTangentEps = 1e-9;

double approxLength(const QuadCurve& c) {
    return 0.5 * (glm::length(c.p1 - c.p0) + glm::length(c.p2 - c.p1) + glm::length(c.p2 - c.p0));
}

constexpr std::array<uint8_t, 3> kColors = {kCyan, kMagenta, kYellow};

}  // namespace

// [SECTION] tangents and corners

Vec2 startDirection(const QuadCurve& c) {
    Vec2 d = c.p1 - c.p0;
    if (glm::length(d) <= kTangentEps * glm::length(c.p2 - c.p0)) d = c.p2 - c.p0;
    return unitOr(d, c.p2 - c.p0);
}

Vec2 endDirection(const QuadCurve& c) {
    Vec2 d = c.p2 - c.p1;
    if (glm::length(d) <= kTangentEps * glm::length(c.p2 - c.p0)) d = c.p2 - c.p0;
    return unitOr(d, c.p2 - c.p0);
}

bool isCorner(Vec2 inDir, Vec2 outDir, double angleDeg) {
    // Eq. 5.1: inDir · (−outDir) > cos θmax.
    return glm::dot(inDir, -outDir) > std::cos(angleDeg * M_PI / 180.0);
}

namespace {

// [SECTION] short contours

// A contour of one or two edges is split until it has three: a teardrop's two edges beside
// its corner must differ and a free one between them lets each meet the rest of the shape
// independently; a one- or two-arc circle gets edges that can take different colours where
// it runs close to other contours.
std::vector<QuadCurve> splitShortContour(std::vector<QuadCurve> e) {
    while (e.size() < 3) {
        std::size_t longest = 0;
        for (std::size_t k = 1; k < e.size(); ++k)
            if (approxLength(e[k]) > approxLength(e[longest])) longest = k;
        QuadCurve a = subCurve(e[longest], 0.0, 0.5), b = subCurve(e[longest], 0.5, 1.0);
        b.p0 = a.p2;
        e[longest] = a;
        e.insert(e.begin() + static_cast<std::ptrdiff_t>(longest) + 1, b);
    }
    return e;
}

// [SECTION] proximity of edges

struct Node {
    QuadCurve curve;
    int contour = 0, index = 0;
    Box box;
    std::vector<int> hard;                     // neighbours across a corner: must differ
    std::vector<std::pair<int, double>> soft;  // nearby edges: should differ, with a weight
};

// How much of the two edges lies within `reach` of the other, weighted by how close:
// ∫ max(0, reach − distance) along both, sampled.
double proximity(const QuadCurve& a, const QuadCurve& b, double reach) {
    constexpr int kSamples = 6;
    double w = 0.0;
    for (int side = 0; side < 2; ++side) {
        const QuadCurve& from = side == 0 ? a : b;
        const QuadCurve& to = side == 0 ? b : a;
        double step = approxLength(from) / kSamples;
        for (int k = 0; k < kSamples; ++k) {
            double d = distanceToCurve(to, from.eval((k + 0.5) / kSamples)).distance;
            if (d < reach) w += (reach - d) * step;
        }
    }
    return w;
}

bool boxesWithin(const Box& a, const Box& b, double reach) {
    return a.lo.x <= b.hi.x + reach && b.lo.x <= a.hi.x + reach && a.lo.y <= b.hi.y + reach && b.lo.y <= a.hi.y + reach;
}

// [SECTION] colouring

double softCost(const std::vector<Node>& nodes, const std::vector<uint8_t>& color, int n, uint8_t c) {
    double cost = 0.0;
    for (const auto& [m, w] : nodes[n].soft)
        if (color[m] == c) cost += w;
    return cost;
}

// The colour of node n that its hard neighbours allow and that costs least against the
// soft ones; `keep` wins ties, so local search only moves when it gains.
uint8_t bestColor(const std::vector<Node>& nodes, const std::vector<uint8_t>& color, int n, uint8_t keep) {
    uint8_t best = 0;
    double bestCost = 0.0;
    for (uint8_t c : kColors) {
        bool allowed = true;
        for (int m : nodes[n].hard) allowed = allowed && color[m] != c;
        if (!allowed) continue;
        double cost = softCost(nodes, color, n, c);
        if (best == 0 || cost < bestCost - 1e-15 || (cost <= bestCost + 1e-15 && c == keep)) {
            best = c;
            bestCost = cost;
        }
    }
    return best;
}

}  // namespace

std::vector<ColoredContour> colorEdges(const std::vector<std::vector<QuadCurve>>& contours, double angleDeg,
                                       double proximityEm) {
    std::vector<ColoredContour> out;
    std::vector<Node> nodes;
    std::vector<int> first;  // first node of each contour
    for (const auto& input : contours) {
        if (input.empty()) continue;
        std::vector<QuadCurve> curves = input;
        auto cornersOf = [&](const std::vector<QuadCurve>& c) {
            std::vector<int> k;
            const int m = static_cast<int>(c.size());
            for (int i = 0; i < m; ++i)
                if (isCorner(endDirection(c[(i + m - 1) % m]), startDirection(c[i]), angleDeg)) k.push_back(i);
            return k;
        };
        std::vector<int> corners = cornersOf(curves);
        if (curves.size() < 3) {
            // Rotate so a corner starts edge 0, then split (the halves join smoothly, so the
            // corners stay where they were).
            if (!corners.empty()) std::rotate(curves.begin(), curves.begin() + corners[0], curves.end());
            curves = splitShortContour(curves);
            corners = cornersOf(curves);
        }
        ColoredContour cc;
        cc.corners = corners;
        const int base = static_cast<int>(nodes.size()), m = static_cast<int>(curves.size());
        first.push_back(base);
        for (int i = 0; i < m; ++i) {
            cc.edges.push_back({curves[i], kWhite});
            Node n;
            n.curve = curves[i];
            n.contour = static_cast<int>(out.size());
            n.index = i;
            n.box = curveBounds(curves[i]);
            nodes.push_back(n);
        }
        for (int k : corners) {
            int a = base + (k + m - 1) % m, b = base + k;
            if (a == b) continue;
            nodes[a].hard.push_back(b);
            nodes[b].hard.push_back(a);
        }
        out.push_back(std::move(cc));
    }

    if (proximityEm > 0.0) {
        // Every pair of edges within reach, except neighbours at a smooth joint, which
        // continue each other and need not differ.
        std::vector<int> order(nodes.size());
        for (std::size_t i = 0; i < nodes.size(); ++i) order[i] = static_cast<int>(i);
        std::sort(order.begin(), order.end(), [&](int a, int b) { return nodes[a].box.lo.x < nodes[b].box.lo.x; });
        for (std::size_t oi = 0; oi < order.size(); ++oi) {
            int i = order[oi];
            for (std::size_t oj = oi + 1;
                 oj < order.size() && nodes[order[oj]].box.lo.x <= nodes[i].box.hi.x + proximityEm; ++oj) {
                int j = order[oj];
                if (!boxesWithin(nodes[i].box, nodes[j].box, proximityEm)) continue;
                const Node &a = nodes[i], &b = nodes[j];
                if (a.contour == b.contour) {
                    int m = static_cast<int>(out[a.contour].edges.size());
                    bool adjacent = (a.index + 1) % m == b.index || (b.index + 1) % m == a.index;
                    bool hard = std::find(a.hard.begin(), a.hard.end(), j) != a.hard.end();
                    if (adjacent && !hard) continue;
                }
                double w = proximity(a.curve, b.curve, proximityEm);
                if (w <= 0.0) continue;
                nodes[i].soft.push_back({j, w});
                nodes[j].soft.push_back({i, w});
            }
        }
    }

    // Start from the plain colouring of each contour: the runs between corners cycle cyan,
    // magenta, yellow (with runs ≡ 1 (mod 3) the last takes magenta, which differs from its
    // neighbours); a teardrop's first and last thirds differ. Then local search: each pass
    // gives every edge its cheapest allowed colour until nothing changes.
    std::vector<uint8_t> color(nodes.size(), kCyan);
    for (std::size_t k = 0; k < out.size(); ++k) {
        const auto& corners = out[k].corners;
        const int m = static_cast<int>(out[k].edges.size()), runs = static_cast<int>(corners.size());
        if (runs == 1) {
            const int third = std::max(1, m / 3);
            for (int s = 0; s < m; ++s)
                color[first[k] + (corners[0] + s) % m] = s < third ? kMagenta : (s >= m - third ? kYellow : kCyan);
        }
        for (int r = 0; r < runs && runs > 1; ++r) {
            uint8_t c = r == runs - 1 && runs % 3 == 1 ? static_cast<uint8_t>(kMagenta) : kColors[r % 3];
            int begin = corners[r], end = r + 1 < runs ? corners[r + 1] : corners[0] + m;
            for (int e = begin; e < end; ++e) color[first[k] + e % m] = c;
        }
    }
    for (int pass = 0; pass < 8; ++pass) {
        bool changed = false;
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            uint8_t c = bestColor(nodes, color, static_cast<int>(n), color[n]);
            if (c != color[n]) {
                color[n] = c;
                changed = true;
            }
        }
        if (!changed) break;
    }
    for (std::size_t n = 0; n < nodes.size(); ++n) out[nodes[n].contour].edges[nodes[n].index].channels = color[n];
    return out;
}

}  // namespace gs
