#include "distance_field.h"

#include <cmath>

namespace gs {

FieldGrid fieldGridFor(const Outline& outline, double res, double spreadTexels, int channels) {
    FieldGrid g;
    g.res = res;
    g.spreadTexels = spreadTexels;
    g.channels = channels;
    Box b = outline.bounds();
    if (b.empty()) b = Box{Vec2(0.0), Vec2(0.0)};
    g.boundsEm = b;
    double pad = std::ceil(spreadTexels) + 1.0;
    // Snap the origin to the texel lattice of the em square so fields of different glyphs
    // sample the same way.
    double u0 = std::floor(b.lo.x * res) - pad, v0 = std::floor(b.lo.y * res) - pad;
    double u1 = std::ceil(b.hi.x * res) + pad, v1 = std::ceil(b.hi.y * res) + pad;
    g.originEm = Vec2(u0, v0) / res;
    g.width = static_cast<int>(u1 - u0);
    g.height = static_cast<int>(v1 - v0);
    return g;
}

}  // namespace gs
