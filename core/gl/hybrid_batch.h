// The hybrids' vertex buffer: one layout for their SDF and Slug primitives (layout px, field
// atlas texels, em, the glyph's Slug band header), read by shaders/hybrid.vert.
// It decides nothing about regions (core/hybrid_regions does).
#pragma once
#include <vector>

#include "gl_objects.h"
#include "slug_bands.h"

namespace gs {

struct HybridVertex {
    float x, y;      // layout px, y down (attribute 0)
    float u, v;      // field atlas texels (attribute 1)
    float ex, ey;    // em, y up (attribute 2)
    float glyph[4];  // Slug band start, horizontal bands, vertical bands, dilation corner (attribute 3)
    float band[4];   // Slug band transform (attribute 4)
};

/// Where a glyph instance sits: em → layout px and em → atlas texels, plus its Slug bands.
struct HybridPlacement {
    Vec2 penPx{0.0};
    double sizePx = 1;
    Vec2 fieldOriginEm{0.0};  // em of the field's texel (0, 0) corner
    double fieldRes = 64;     // texels per em
    Vec2 atlasTexel{0.0};     // atlas position of that corner
    const SlugGlyphInfo* slug = nullptr;  // null: no Slug data (the shader must not pick Slug)

    HybridVertex vertex(Vec2 em) const;
};

class HybridBatch {
public:
    void addTriangle(const HybridPlacement& p, Vec2 a, Vec2 b, Vec2 c);
    /// An em box as two triangles; `dilate`: hybrid.vert moves its edges out by half a pixel on
    /// screen (shaders/slug_dilate.glsl), for a box that is the glyph's exact bounds.
    void addBox(const HybridPlacement& p, Vec2 lo, Vec2 hi, bool dilate = false);
    void clear() { vertices_.clear(); }
    /// Replaces the vertices to upload by those added to `other` (built off the GL thread).
    void takeVertices(HybridBatch& other) { vertices_ = std::move(other.vertices_); }
    void upload();
    void draw() const;
    int vertexCount() const { return uploaded_; }
    std::size_t gpuBytes() const { return static_cast<std::size_t>(uploaded_) * sizeof(HybridVertex); }

private:
    std::vector<HybridVertex> vertices_;
    Buffer vbo_;
    VertexArray vao_;
    int uploaded_ = 0;
};

}  // namespace gs
