// A vertex buffer of glyph quads (two triangles each) in the one layout every method's
// vertex shader reads: position (layout px), texture coordinate, four method-specific floats.
#pragma once
#include <vector>

#include "gl_objects.h"

namespace gs {

struct QuadVertex {
    float x, y;            // layout px, y down (attribute 0)
    float u, v;            // texture coordinate, the method's units (attribute 1)
    float a0, a1, a2, a3;  // per-glyph data, e.g. Slug band offsets (attribute 2)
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
    void draw() const;
    int vertexCount() const { return uploaded_; }
    std::size_t gpuBytes() const { return static_cast<std::size_t>(uploaded_) * sizeof(QuadVertex); }
    const std::vector<QuadVertex>& vertices() const { return vertices_; }

private:
    std::vector<QuadVertex> vertices_;
    Buffer vbo_;
    VertexArray vao_;
    int uploaded_ = 0;
};

}  // namespace gs
