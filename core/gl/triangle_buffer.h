// One vertex buffer of triangles with its vertex array, shared by every renderer's batches: the
// attribute format is set on the first upload, the data replaced on each upload, the whole buffer
// drawn with one glDrawArrays. Attribute 0 is always the layout-px position, which the
// inspector's wireframe capture reads back. It knows no vertex type; the batches do.
#pragma once
#include <cstddef>
#include <vector>

#include "gl_objects.h"

namespace gs {

/// One float attribute of a vertex: shader location, component count, byte offset in the vertex.
struct VertexAttrib {
    GLuint location;
    GLint floats;
    std::size_t offset;
};

class TriangleBuffer {
public:
    /// Replaces the buffer by `count` vertices of `stride` bytes each (a new store: sizes change
    /// with the scene); the first call also sets `format` on the vertex array.
    void upload(const void* vertices, std::size_t count, std::size_t stride, const std::vector<VertexAttrib>& format);
    /// Draws every uploaded vertex as triangles with the bound program; nothing when empty.
    void draw() const;
    int vertexCount() const { return count_; }
    std::size_t gpuBytes() const { return static_cast<std::size_t>(count_) * stride_; }

private:
    Buffer vbo_;
    VertexArray vao_;
    int count_ = 0;
    std::size_t stride_ = 0;
};

}  // namespace gs
