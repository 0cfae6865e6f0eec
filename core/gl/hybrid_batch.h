// The hybrids' vertex buffer: one layout for their SDF and Slug primitives — the Slug vertex
// (core/gl/slug_vertex.h: layout px, em, the glyph's band header and transform) plus the field
// atlas texel — read by shaders/hybrid.vert. It decides nothing about regions (core/hybrid_regions does).
#pragma once
#include <vector>

#include "slug_vertex.h"
#include "triangle_buffer.h"

namespace gs {

struct HybridVertex {
    SlugVertex slug;  // locations 0–3
    float u, v;       // field atlas texels (location kSlugVertexLocations)
};

/// A vertex of a glyph's primitive in em, before an instance places it: `dilate` is 0, or 1 +
/// the corner (bit 0 right, bit 1 top) of a box whose edges hybrid.vert moves out by half a pixel
/// on screen (shaders/slug_dilate.glsl), for a box that is the glyph's exact bounds.
struct HybridEmVertex {
    Vec2 em{0.0};
    int dilate = 0;
};

/// Triangles of em vertices, three a triangle.
struct HybridEmTriangles {
    std::vector<HybridEmVertex> vertices;
    void addTriangle(Vec2 a, Vec2 b, Vec2 c);
    /// An em box as two triangles (lo, (hi.x, lo.y), hi and lo, hi, (lo.x, hi.y)); see `dilate` above.
    void addBox(Vec2 lo, Vec2 hi, bool dilate = false);
    bool empty() const { return vertices.empty(); }
};

/// One glyph's primitives per pass, in em (the same for every instance of the glyph at a size).
struct HybridPrimitives {
    HybridEmTriangles sdf;   // drawn with the SDF shader: stencil's quads, tiles' SDF tiles, SDF-only selector tiles
    HybridEmTriangles slug;  // the Slug or selecting pass: corner triangles, corner tiles, selector tiles or the one quad
    HybridEmTriangles quad;  // combined, error with selector tiles: the one quad, for views tiles cannot draw
};

/// Where a glyph instance sits: em → layout px and em → atlas texels, plus its Slug bands.
struct HybridPlacement {
    Vec2 penPx{0.0};
    double sizePx = 1;
    Vec2 fieldOriginEm{0.0};  // em of the field's texel (0, 0) corner
    double fieldRes = 64;     // texels per em
    Vec2 atlasTexel{0.0};     // atlas position of that corner
    const SlugGlyphInfo* slug = nullptr;  // null: no Slug data (the shader must not pick Slug)

    /// `dilateCorner`: as slugVertex's (0–3 the em-box corner to dilate, −1 none).
    HybridVertex vertex(Vec2 em, int dilateCorner = -1) const;
};

class HybridBatch {
public:
    /// Appends the triangles placed as `p` says.
    void add(const HybridPlacement& p, const HybridEmTriangles& triangles);
    void clear() { vertices_.clear(); }
    /// Replaces the vertices to upload by those added to `other` (built off the GL thread).
    void takeVertices(HybridBatch& other) { vertices_ = std::move(other.vertices_); }
    void upload();
    void draw() const { buffer_.draw(); }
    int vertexCount() const { return buffer_.vertexCount(); }
    std::size_t gpuBytes() const { return buffer_.gpuBytes(); }

private:
    std::vector<HybridVertex> vertices_;
    TriangleBuffer buffer_;
};

}  // namespace gs
