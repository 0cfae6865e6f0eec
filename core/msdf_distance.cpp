#include "msdf_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "curve_math.h"

namespace gs {

namespace {

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

inline double boxDistanceSq(const Box& b, Vec2 p) {
    double dx = b.lo.x - p.x > 0.0 ? b.lo.x - p.x : (p.x - b.hi.x > 0.0 ? p.x - b.hi.x : 0.0);
    double dy = b.lo.y - p.y > 0.0 ? b.lo.y - p.y : (p.y - b.hi.y > 0.0 ? p.y - b.hi.y : 0.0);
    return dx * dx + dy * dy;
}

// Two edges at the same distance meet at a shared end point; the one seen more nearly
// along its normal owns the point (Chlumský's tie rule), so each channel keeps the edge
// whose extension describes the corner's side.
constexpr double kTieEm = 1e-12;

}  // namespace

// |cos| of the angle between the edge's direction at t and the way to p: 0 when p lies on the
// edge's normal.
double MsdfEdgeSet::orthogonality(const Edge& e, double t, Vec2 p) {
    Vec2 q = p - e.c.eval(t);
    Vec2 dir = t <= 0.0 ? e.dir0 : (t >= 1.0 ? e.dir1 : e.c.derivative(t));
    double ql = glm::length(q), dl = glm::length(dir);
    return ql > 0.0 && dl > 0.0 ? std::abs(glm::dot(q, dir)) / (ql * dl) : 0.0;
}

MsdfEdgeSet::MsdfEdgeSet(const std::vector<ColoredEdge>& edges, const FieldGrid& grid, double radiusEm)
    : grid_(grid), radius_(radiusEm) {
    for (const auto& e : edges) {
        const QuadCurve& c = e.curve;
        bool line = std::abs(cross(c.p1 - c.p0, c.p2 - c.p0)) <= 1e-12 && glm::dot(c.p1 - c.p0, c.p2 - c.p1) >= 0.0;
        // A straight edge is measured by projection; with its control point at the middle
        // its parameter is the projection's, so eval() and derivative() still agree.
        QuadCurve k = line ? QuadCurve{c.p0, 0.5 * (c.p0 + c.p2), c.p2} : c;
        edges_.push_back({k, e.channels, curveBounds(k), startDirection(k), endDirection(k), line});
    }
    binsX_ = std::max(1, (grid.width + binTexels_ - 1) / binTexels_);
    binsY_ = std::max(1, (grid.height + binTexels_ - 1) / binTexels_);
    const double binEm = binTexels_ / grid.res;
    const double halfDiagonal = 0.7072 * binEm;
    // Two passes over the (edge, bin) pairs: count, then fill; a bin takes the edges whose
    // box comes within the radius of some point of the bin.
    auto forEachBin = [&](auto&& f) {
        for (std::size_t i = 0; i < edges_.size(); ++i) {
            const Box& b = edges_[i].box;
            int x0 = std::max(0, static_cast<int>(std::floor((b.lo.x - radiusEm - grid.originEm.x) / binEm)));
            int x1 = std::min(binsX_ - 1, static_cast<int>(std::floor((b.hi.x + radiusEm - grid.originEm.x) / binEm)));
            int y0 = std::max(0, static_cast<int>(std::floor((b.lo.y - radiusEm - grid.originEm.y) / binEm)));
            int y1 = std::min(binsY_ - 1, static_cast<int>(std::floor((b.hi.y + radiusEm - grid.originEm.y) / binEm)));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    Vec2 centre = grid.originEm + (Vec2(x, y) + 0.5) * binEm;
                    double d = std::sqrt(boxDistanceSq(b, centre));
                    if (d - halfDiagonal <= radiusEm) f(y * binsX_ + x, static_cast<int>(i), d);
                }
        }
    };
    binStart_.assign(static_cast<std::size_t>(binsX_) * binsY_ + 1, 0);
    forEachBin([&](int bin, int, double) { ++binStart_[bin + 1]; });
    for (std::size_t b = 1; b < binStart_.size(); ++b) binStart_[b] += binStart_[b - 1];
    std::vector<int> fill(binStart_.begin(), binStart_.end() - 1);
    std::vector<std::pair<double, int>> entries(binStart_.back());
    forEachBin([&](int bin, int edge, double d) { entries[fill[bin]++] = {d, edge}; });
    binEdges_.resize(entries.size());
    binDist_.resize(entries.size());
    for (std::size_t b = 0; b + 1 < binStart_.size(); ++b) {
        std::sort(entries.begin() + binStart_[b], entries.begin() + binStart_[b + 1]);
        for (int k = binStart_[b]; k < binStart_[b + 1]; ++k) {
            binDist_[k] = entries[k].first;
            binEdges_[k] = entries[k].second;
        }
    }
}

void MsdfEdgeSet::visit(int ei, Vec2 p, Hit best[3], double& nearest) const {
    const Edge& e = edges_[ei];
    double d, t;
    if (e.line) {
        Vec2 q = p - e.c.p0, s = e.c.p2 - e.c.p0;
        t = std::clamp(glm::dot(q, s) / glm::dot(s, s), 0.0, 1.0);
        d = t <= 0.0 ? glm::length(q) : (t >= 1.0 ? glm::length(p - e.c.p2) : std::abs(cross(s, q)) / glm::length(s));
    } else {
        CurveDistance cd = distanceToCurve(e.c, p);
        d = cd.distance;
        t = cd.t;
    }
    nearest = std::min(nearest, d);
    if (d > radius_) return;
    double dot = -1.0;
    for (int ch = 0; ch < 3; ++ch) {
        if (!(e.channels & (1 << ch))) continue;
        Hit& b = best[ch];
        if (d < b.d - kTieEm) {
            b = {d, -1.0, ei, t};
        } else if (d <= b.d + kTieEm) {
            if (dot < 0.0) dot = orthogonality(e, t, p);
            if (b.dot < 0.0) b.dot = orthogonality(edges_[b.edge], b.t, p);
            if (dot < b.dot) b = {d, dot, ei, t};
        }
    }
}

template <bool kMedianOnly>
double MsdfEdgeSet::search(Vec2 p, Hit best[3]) const {
    double nearest = radius_;
    const double binEm = binTexels_ / grid_.res;
    int bx = std::clamp(static_cast<int>(std::floor((p.x - grid_.originEm.x) / binEm)), 0, binsX_ - 1);
    int by = std::clamp(static_cast<int>(std::floor((p.y - grid_.originEm.y) / binEm)), 0, binsY_ - 1);
    int bin = by * binsX_ + bx;
    // No point of the bin is farther than this from its centre.
    const double halfDiagonal = 0.7072 * binEm;
    const double radiusSq = radius_ * radius_;
    // Farther edges can change nothing: for all three channels, past the farthest channel's
    // edge; for the median, past the nearest edge, since the median is the pseudo-distance
    // of the nearest edge (two of its channels agree) or, at a tie, of the tied edges.
    double reach = kMedianOnly ? radius_ + kTieEm : std::numeric_limits<double>::infinity();
    for (int k = binStart_[bin]; k < binStart_[bin + 1]; ++k) {
        // Edges come nearest the bin's centre first: past `reach` none can matter.
        if (binDist_[k] - halfDiagonal > reach) break;
        const int ei = binEdges_[k];
        const Edge& e = edges_[ei];
        double bdSq = boxDistanceSq(e.box, p);
        if (bdSq > radiusSq) continue;
        double useful = nearest;
        if (!kMedianOnly)
            for (int ch = 0; ch < 3; ++ch)
                if (e.channels & (1 << ch)) useful = std::max(useful, best[ch].d);
        useful += kTieEm;
        if (bdSq > useful * useful) continue;
        visit(ei, p, best, nearest);
        reach = (kMedianOnly ? nearest : std::max({nearest, best[0].d, best[1].d, best[2].d})) + kTieEm;
    }
    return nearest;
}

double MsdfEdgeSet::pseudoDistance(const Hit& b, Vec2 p) const {
    const Edge& e = edges_[b.edge];
    // Past an end, the distance to the end's tangent line (the pseudo-distance): it keeps the
    // edge's straight continuation, so two channels meet in a sharp corner.
    if (b.t <= 0.0 && glm::dot(p - e.c.p0, e.dir0) < 0.0) return cross(e.dir0, p - e.c.p0);
    if (b.t >= 1.0 && glm::dot(p - e.c.p2, e.dir1) > 0.0) return cross(e.dir1, p - e.c.p2);
    Vec2 at = e.c.eval(b.t);
    Vec2 dir = b.t <= 0.0 ? e.dir0 : (b.t >= 1.0 ? e.dir1 : e.c.derivative(b.t));
    return cross(dir, p - at) >= 0.0 ? b.d : -b.d;
}

ChannelDistances MsdfEdgeSet::query(Vec2 p) const {
    Hit best[3];
    ChannelDistances out{};
    out.trueDistance = search<false>(p, best);
    for (int ch = 0; ch < 3; ++ch) {
        out.found[ch] = best[ch].edge >= 0;
        out.channel[ch] = out.found[ch] ? pseudoDistance(best[ch], p) : 0.0;
    }
    return out;
}

bool MsdfEdgeSet::tiedMedian(const Hit best[3], double trueDistance, Vec2 p, double& median) const {
    double v[3];
    int n = 0;
    for (int ch = 0; ch < 3; ++ch)
        if (best[ch].edge >= 0 && best[ch].d <= trueDistance + kTieEm) v[n++] = pseudoDistance(best[ch], p);
    if (n == 0) return false;
    // Two channels: one edge (or a tie of one colour) carries both, and they agree.
    median = n == 3 ? std::max(std::min(v[0], v[1]), std::min(std::max(v[0], v[1]), v[2])) : v[0];
    return true;
}

bool MsdfEdgeSet::median(Vec2 p, double& median, double& trueDistance) const {
    Hit best[3];
    trueDistance = search<true>(p, best);
    return tiedMedian(best, trueDistance, p, median);
}

}  // namespace gs
