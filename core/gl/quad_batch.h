// A vertex buffer of glyph quads (two triangles each) in the layout of shaders/quad.vert, which
// the texture methods (atlas, SDF, MSDF) read: position (layout px), texture coordinate, four
// method-specific floats. Slug and the hybrids use the Slug vertex (core/gl/slug_vertex.h).
#pragma once
#include <vector>

#include "triangle_buffer.h"

namespace gs {

struct QuadVertex {
    float x, y;            // layout px, y down (attribute 0)
    float u, v;            // texture coordinate, the method's units (attribute 1)
    float a0, a1, a2, a3;  // per-glyph data, the method's own (attribute 2)
};

class QuadBatch {
public:
    /// Appends a quad from (x0, y0) to (x1, y1) with texture coordinates (u0, v0) to (u1, v1).
    void addQuad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
                 const float extra[4] = nullptr);
    /// Appends an arbitrary triangle (stencil corner triangles, hulls).
    void addTriangle(const QuadVertex& a, const QuadVertex& b, const QuadVertex& c);
    void clear() { vertices_.clear(); }
    /// Uploads the vertices; call after adding.
    void upload();
    /// Draws every uploaded vertex as triangles with the bound program.
    void draw() const { buffer_.draw(); }
    int vertexCount() const { return buffer_.vertexCount(); }
    std::size_t gpuBytes() const { return buffer_.gpuBytes(); }
    const std::vector<QuadVertex>& vertices() const { return vertices_; }

private:
    std::vector<QuadVertex> vertices_;
    TriangleBuffer buffer_;
};

}  // namespace gs
