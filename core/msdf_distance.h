// Per-channel signed pseudo-distance to coloured edges (Chlumský 2015, ch. 3–4): for each
// channel the nearest edge carrying it, and the distance to that edge extended along its end
// tangents. Edges are binned on the field's grid so a query visits only those within reach.
// It knows no texel encoding and no winding; msdf_generator combines them.
#pragma once
#include <vector>

#include "distance_field.h"
#include "edge_coloring.h"

namespace gs {

struct ChannelDistances {
    double channel[3];   // signed pseudo-distance per channel, em, left of the edge positive
    bool found[3];       // false: no edge of this channel within the radius
    double trueDistance; // unsigned distance to the nearest edge, em, at most the radius
};

class MsdfEdgeSet {
public:
    /// Edges oriented with the filled side on their left; `radiusEm`: farther edges are ignored.
    MsdfEdgeSet(const std::vector<ColoredEdge>& edges, const FieldGrid& grid, double radiusEm);
    /// Distances at em point p (inside the grid's extent).
    ChannelDistances query(Vec2 p) const;
    /// Only the median of the channels at p (em, left positive) and the true distance, much
    /// faster; false when no edge is within the radius.
    bool median(Vec2 p, double& median, double& trueDistance) const;
    std::size_t size() const { return edges_.size(); }

private:
    struct Edge {
        QuadCurve c;
        uint8_t channels;
        Box box;
        Vec2 dir0, dir1;  // unit tangents at the start and the end
        bool line;        // control point on the chord, between the ends
    };
    struct Hit {
        double d = 1e300;   // distance, em
        double dot = -1.0;  // orthogonality for the tie rule, computed when a tie needs it
        int edge = -1;
        double t = 0.0;
    };
    static double orthogonality(const Edge& e, double t, Vec2 p);
    template <bool kMedianOnly>
    double search(Vec2 p, Hit best[3]) const;
    double pseudoDistance(const Hit& hit, Vec2 p) const;
    void visit(int edge, Vec2 p, Hit best[3], double& nearest) const;
    bool tiedMedian(const Hit best[3], double trueDistance, Vec2 p, double& median) const;
    std::vector<Edge> edges_;
    FieldGrid grid_;
    double radius_;
    int binTexels_ = 2, binsX_ = 0, binsY_ = 0;
    // Compressed rows: the edges of bin b are binEdges_[binStart_[b] .. binStart_[b+1]), nearest
    // first, binDist_ their box distance from the bin's centre.
    std::vector<int> binStart_, binEdges_;
    std::vector<double> binDist_;
};

}  // namespace gs
