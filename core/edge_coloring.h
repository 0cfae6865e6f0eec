// Edge colouring for multi-channel distance fields (Chlumský 2015, ch. 4; thesis 3.2): corners
// by angle, and every edge given two of the three channels so that the two sides of each
// corner differ (any two such colours share exactly one channel). Among the colourings that
// do, it picks one where edges lying close together (both sides of a thin stroke, the two
// sides of an ink trap) also differ, so each keeps a channel of its own and bilinear
// filtering does not thin the stroke. It computes no distances (msdf_generator) and
// resolves no overlaps (overlap_removal).
#pragma once
#include <cstdint>
#include <vector>

#include "outline.h"

namespace gs {

/// Channel bits of an edge: it contributes to the red, green and/or blue distance.
enum EdgeChannels : uint8_t {
    kRed = 1,
    kGreen = 2,
    kBlue = 4,
    kYellow = kRed | kGreen,
    kMagenta = kRed | kBlue,
    kCyan = kGreen | kBlue,
    kWhite = kRed | kGreen | kBlue,
};

struct ColoredEdge {
    QuadCurve curve;
    uint8_t channels = kWhite;
};

/// A closed contour: edge i ends where edge i+1 starts.
struct ColoredContour {
    std::vector<ColoredEdge> edges;
    std::vector<int> corners;  // indices i of the edges that start at a corner
};

/// Unit tangent where the curve starts, along the curve; falls back to the chord when p1 = p0.
Vec2 startDirection(const QuadCurve& c);
/// Unit tangent where the curve ends, along the curve; falls back to the chord when p1 = p2.
Vec2 endDirection(const QuadCurve& c);

/// Eq. 5.1 (docs/errata.md), the convention of hybrid.theta_max: the joint of an edge ending along
/// `inDir` and one starting along `outDir` is a corner when the angle between inDir and
/// −outDir (eq. 5.1's two vectors, both pointing into the joint) is below `angleDeg`, so a
/// smooth joint is 180°. Both are unit vectors. 171.9° is msdfgen's 3 rad.
bool isCorner(Vec2 inDir, Vec2 outDir, double angleDeg);

/// Colours closed contours (each a list of curves, each ending where the next starts).
/// A contour of fewer than three edges (a teardrop, a circle of one or two arcs) is split
/// until it has three. Edges on either
/// side of a corner always differ; edges of any contours closer than `proximityEm` to each
/// other differ where the corners allow it (0 turns that off).
std::vector<ColoredContour> colorEdges(const std::vector<std::vector<QuadCurve>>& contours, double angleDeg,
                                       double proximityEm);

}  // namespace gs
