#include "offscreen_render.h"

namespace gs {

Result<std::vector<uint8_t>> renderRgba(MethodRenderer& renderer, OffscreenTarget& target, const RenderRequest& r) {
    auto ok = target.resize(r.width, r.height);
    if (!ok.ok()) return makeError(ok.error());
    target.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    glClearColor(r.bg.r, r.bg.g, r.bg.b, r.bg.a);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    DrawParams p;
    p.transform = r.transform;
    p.viewportPx = glm::vec2(r.width, r.height);
    p.color = r.fg;
    p.debug = r.debug;
    renderer.draw(p);
    glDisable(GL_BLEND);
    glFinish();
    if (glGetGraphicsResetStatus() != GL_NO_ERROR)
        return makeError("The GPU context was reset while drawing " + renderer.id() + ".");
    std::string err = glErrorText();
    if (!err.empty()) return makeError(renderer.id() + ": " + err + " while drawing.");
    return target.readRgba();
}

GreyImage greyFromRgba(const std::vector<uint8_t>& rgba, int width, int height) {
    GreyImage g(width, height);
    for (std::size_t i = 0; i < g.pixels.size(); ++i) g.pixels[i] = rgba[i * 4];
    return g;
}

}  // namespace gs
