#include "hybrid_batch.h"

#include <cstddef>

namespace gs {

HybridVertex HybridPlacement::vertex(Vec2 em) const {
    HybridVertex v{};
    v.x = static_cast<float>(penPx.x + em.x * sizePx);
    v.y = static_cast<float>(penPx.y - em.y * sizePx);
    Vec2 t = atlasTexel + (em - fieldOriginEm) * fieldRes;
    v.u = static_cast<float>(t.x);
    v.v = static_cast<float>(t.y);
    v.ex = static_cast<float>(em.x);
    v.ey = static_cast<float>(em.y);
    if (slug && !slug->empty) {
        v.glyph[0] = static_cast<float>(slug->bandStart);
        v.glyph[1] = static_cast<float>(slug->hbands);
        v.glyph[2] = static_cast<float>(slug->vbands);
        v.band[0] = slug->bandScaleX;
        v.band[1] = slug->bandScaleY;
        v.band[2] = slug->bandOffsetX;
        v.band[3] = slug->bandOffsetY;
    }
    return v;
}

void HybridBatch::addTriangle(const HybridPlacement& p, Vec2 a, Vec2 b, Vec2 c) {
    vertices_.insert(vertices_.end(), {p.vertex(a), p.vertex(b), p.vertex(c)});
}

void HybridBatch::addBox(const HybridPlacement& p, Vec2 lo, Vec2 hi, bool dilate) {
    HybridVertex a = p.vertex(lo), b = p.vertex({hi.x, lo.y}), c = p.vertex(hi), d = p.vertex({lo.x, hi.y});
    if (dilate) {
        // 1 + the corner (bit 0 right, bit 1 top); 0 means no dilation.
        a.glyph[3] = 1, b.glyph[3] = 2, c.glyph[3] = 4, d.glyph[3] = 3;
    }
    vertices_.insert(vertices_.end(), {a, b, c, a, c, d});
}

void HybridBatch::upload() {
    if (!vao_) {
        vao_ = makeVertexArray();
        vbo_ = makeBuffer();
        GLuint vao = vao_.get();
        glVertexArrayVertexBuffer(vao, 0, vbo_.get(), 0, sizeof(HybridVertex));
        const GLuint offsets[5] = {offsetof(HybridVertex, x), offsetof(HybridVertex, u), offsetof(HybridVertex, ex),
                                   offsetof(HybridVertex, glyph), offsetof(HybridVertex, band)};
        const GLint sizes[5] = {2, 2, 2, 4, 4};
        for (GLuint i = 0; i < 5; ++i) {
            glEnableVertexArrayAttrib(vao, i);
            glVertexArrayAttribFormat(vao, i, sizes[i], GL_FLOAT, GL_FALSE, offsets[i]);
            glVertexArrayAttribBinding(vao, i, 0);
        }
    }
    glNamedBufferData(vbo_.get(), static_cast<GLsizeiptr>(vertices_.size() * sizeof(HybridVertex)),
                      vertices_.empty() ? nullptr : vertices_.data(), GL_STATIC_DRAW);
    uploaded_ = static_cast<int>(vertices_.size());
}

void HybridBatch::draw() const {
    if (uploaded_ == 0) return;
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, uploaded_);
}

}  // namespace gs
