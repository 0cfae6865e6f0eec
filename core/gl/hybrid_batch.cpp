#include "hybrid_batch.h"

#include <cstddef>

namespace gs {

HybridVertex HybridPlacement::vertex(Vec2 em, int dilateCorner) const {
    HybridVertex v{};
    v.slug = slugVertex(penPx, sizePx, em, slug, dilateCorner);
    Vec2 t = atlasTexel + (em - fieldOriginEm) * fieldRes;
    v.u = static_cast<float>(t.x);
    v.v = static_cast<float>(t.y);
    return v;
}

void HybridBatch::addTriangle(const HybridPlacement& p, Vec2 a, Vec2 b, Vec2 c) {
    vertices_.insert(vertices_.end(), {p.vertex(a), p.vertex(b), p.vertex(c)});
}

void HybridBatch::addBox(const HybridPlacement& p, Vec2 lo, Vec2 hi, bool dilate) {
    // Corners: bit 0 right, bit 1 top.
    HybridVertex a = p.vertex(lo, dilate ? 0 : -1), b = p.vertex({hi.x, lo.y}, dilate ? 1 : -1);
    HybridVertex c = p.vertex(hi, dilate ? 3 : -1), d = p.vertex({lo.x, hi.y}, dilate ? 2 : -1);
    vertices_.insert(vertices_.end(), {a, b, c, a, c, d});
}

void HybridBatch::upload() {
    std::vector<VertexAttrib> format = slugVertexFormat(offsetof(HybridVertex, slug));
    format.push_back({kSlugVertexLocations, 2, offsetof(HybridVertex, u)});
    buffer_.upload(vertices_.data(), vertices_.size(), sizeof(HybridVertex), format);
}

}  // namespace gs
