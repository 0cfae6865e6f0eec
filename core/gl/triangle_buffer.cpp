#include "triangle_buffer.h"

namespace gs {

void TriangleBuffer::upload(const void* vertices, std::size_t count, std::size_t stride,
                            const std::vector<VertexAttrib>& format) {
    if (!vao_) {
        vao_ = makeVertexArray();
        vbo_ = makeBuffer();
        GLuint vao = vao_.get();
        glVertexArrayVertexBuffer(vao, 0, vbo_.get(), 0, static_cast<GLsizei>(stride));
        for (const VertexAttrib& a : format) {
            glEnableVertexArrayAttrib(vao, a.location);
            glVertexArrayAttribFormat(vao, a.location, a.floats, GL_FLOAT, GL_FALSE, static_cast<GLuint>(a.offset));
            glVertexArrayAttribBinding(vao, a.location, 0);
        }
    }
    glNamedBufferData(vbo_.get(), static_cast<GLsizeiptr>(count * stride), count ? vertices : nullptr, GL_STATIC_DRAW);
    count_ = static_cast<int>(count);
    stride_ = stride;
}

void TriangleBuffer::draw() const {
    if (count_ == 0) return;
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, count_);
}

}  // namespace gs
