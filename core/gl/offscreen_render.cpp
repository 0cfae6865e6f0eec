#include "offscreen_render.h"

namespace gs {

namespace {

// What glGetGraphicsResetStatus says, for the message (GL 4.5, KHR_robustness).
const char* resetStatusName(GLenum status) {
    switch (status) {
        case GL_GUILTY_CONTEXT_RESET: return "GL_GUILTY_CONTEXT_RESET: this context caused it";
        case GL_INNOCENT_CONTEXT_RESET: return "GL_INNOCENT_CONTEXT_RESET: another context caused it";
        default: return "GL_UNKNOWN_CONTEXT_RESET";
    }
}

}  // namespace

Result<void> drawToTarget(MethodRenderer& renderer, OffscreenTarget& target, const RenderRequest& r) {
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
    if (GLenum reset = glGetGraphicsResetStatus(); reset != GL_NO_ERROR)
        return makeError("The GPU context was reset while drawing " + renderer.id() + " (" + resetStatusName(reset) +
                         "); nothing drawn since is valid.");
    std::string err = glErrorText();
    if (!err.empty())
        return makeError(renderer.id() + ": " + err + " while drawing" +
                         (target.format() == ColorFormat::Rgba32F ? " into the float target." : "."));
    return {};
}

Result<std::vector<uint8_t>> renderRgba(MethodRenderer& renderer, OffscreenTarget& target, const RenderRequest& r) {
    auto drawn = drawToTarget(renderer, target, r);
    if (!drawn.ok()) return makeError(drawn.error());
    return target.readRgba();
}

GreyImage greyFromRgba(const std::vector<uint8_t>& rgba, int width, int height) {
    GreyImage g(width, height);
    for (std::size_t i = 0; i < g.pixels.size(); ++i) g.pixels[i] = rgba[i * 4];
    return g;
}

}  // namespace gs
