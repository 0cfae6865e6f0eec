#include "quad_batch.h"

#include <cstddef>

namespace gs {

void QuadBatch::addQuad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
                        const float extra[4]) {
    float e[4] = {0, 0, 0, 0};
    if (extra)
        for (int i = 0; i < 4; ++i) e[i] = extra[i];
    QuadVertex a{x0, y0, u0, v0, e[0], e[1], e[2], e[3]};
    QuadVertex b{x1, y0, u1, v0, e[0], e[1], e[2], e[3]};
    QuadVertex c{x1, y1, u1, v1, e[0], e[1], e[2], e[3]};
    QuadVertex d{x0, y1, u0, v1, e[0], e[1], e[2], e[3]};
    vertices_.insert(vertices_.end(), {a, b, c, a, c, d});
}

void QuadBatch::addTriangle(const QuadVertex& a, const QuadVertex& b, const QuadVertex& c) {
    vertices_.insert(vertices_.end(), {a, b, c});
}

void QuadBatch::upload() {
    if (!vao_) {
        vao_ = makeVertexArray();
        vbo_ = makeBuffer();
        GLuint vao = vao_.get();
        glVertexArrayVertexBuffer(vao, 0, vbo_.get(), 0, sizeof(QuadVertex));
        glEnableVertexArrayAttrib(vao, 0);
        glEnableVertexArrayAttrib(vao, 1);
        glEnableVertexArrayAttrib(vao, 2);
        glVertexArrayAttribFormat(vao, 0, 2, GL_FLOAT, GL_FALSE, offsetof(QuadVertex, x));
        glVertexArrayAttribFormat(vao, 1, 2, GL_FLOAT, GL_FALSE, offsetof(QuadVertex, u));
        glVertexArrayAttribFormat(vao, 2, 4, GL_FLOAT, GL_FALSE, offsetof(QuadVertex, a0));
        for (int i = 0; i < 3; ++i) glVertexArrayAttribBinding(vao, i, 0);
    }
    // A fresh store each time: the scene changed, sizes may differ.
    glNamedBufferData(vbo_.get(), static_cast<GLsizeiptr>(vertices_.size() * sizeof(QuadVertex)),
                      vertices_.empty() ? nullptr : vertices_.data(), GL_STATIC_DRAW);
    uploaded_ = static_cast<int>(vertices_.size());
}

void QuadBatch::draw() const {
    if (uploaded_ == 0) return;
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, uploaded_);
}

}  // namespace gs
