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
    buffer_.upload(vertices_.data(), vertices_.size(), sizeof(QuadVertex),
                   {{0, 2, offsetof(QuadVertex, x)}, {1, 2, offsetof(QuadVertex, u)}, {2, 4, offsetof(QuadVertex, a0)}});
}

}  // namespace gs
