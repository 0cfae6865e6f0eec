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

void HybridEmTriangles::addTriangle(Vec2 a, Vec2 b, Vec2 c) { vertices.insert(vertices.end(), {{a, 0}, {b, 0}, {c, 0}}); }

void HybridEmTriangles::addBox(Vec2 lo, Vec2 hi, bool dilate) {
    // 1 + the corner (bit 0 right, bit 1 top); 0: not dilated.
    HybridEmVertex a{lo, dilate ? 1 : 0}, b{{hi.x, lo.y}, dilate ? 2 : 0}, c{hi, dilate ? 4 : 0}, d{{lo.x, hi.y}, dilate ? 3 : 0};
    vertices.insert(vertices.end(), {a, b, c, a, c, d});
}

void HybridBatch::add(const HybridPlacement& p, const HybridEmTriangles& triangles) {
    for (const HybridEmVertex& e : triangles.vertices) vertices_.push_back(p.vertex(e.em, e.dilate - 1));
}

void HybridBatch::upload() {
    std::vector<VertexAttrib> format = slugVertexFormat(offsetof(HybridVertex, slug));
    format.push_back({kSlugVertexLocations, 2, offsetof(HybridVertex, u)});
    buffer_.upload(vertices_.data(), vertices_.size(), sizeof(HybridVertex), format);
}

}  // namespace gs
