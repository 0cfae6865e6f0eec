#include "stability_render.h"

#include <algorithm>
#include <cmath>

#include "offscreen_render.h"

namespace gs::cli {

const char* const kHoleDefinition =
    "a pixel whose 3x3 neighbourhood is entirely inside the outline (reference coverage 1, so the pixel lies "
    "more than 1 px inside in the max norm) and whose rendered coverage is below 0.5";

Result<void> FloatTarget::resize(int width, int height) {
    if (width == width_ && height == height_ && fbo_) return {};
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (width <= 0 || height <= 0 || width > maxSize || height > maxSize)
        return makeError("A " + std::to_string(width) + "×" + std::to_string(height) +
                         " float render target exceeds this GPU's limit of " + std::to_string(maxSize) + " px.");
    color_ = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(color_.get(), 1, GL_RGBA32F, width, height);
    GLuint rb = 0;
    glCreateRenderbuffers(1, &rb);
    depthStencil_ = Renderbuffer(rb);
    glNamedRenderbufferStorage(rb, GL_DEPTH24_STENCIL8, width, height);
    GLuint fb = 0;
    glCreateFramebuffers(1, &fb);
    fbo_ = Framebuffer(fb);
    glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT0, color_.get(), 0);
    glNamedFramebufferRenderbuffer(fb, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb);
    if (glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return makeError("The RGBA32F offscreen framebuffer is incomplete on this GPU (try --target rgba8).");
    width_ = width;
    height_ = height;
    return {};
}

void FloatTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glViewport(0, 0, width_, height_);
}

std::vector<float> FloatTarget::readRed() const {
    std::vector<float> raw(static_cast<std::size_t>(width_) * height_), out(raw.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, raw.data());
    std::size_t row = static_cast<std::size_t>(width_);
    for (int y = 0; y < height_; ++y)
        std::copy_n(&raw[static_cast<std::size_t>(height_ - 1 - y) * row], row, &out[static_cast<std::size_t>(y) * row]);
    return out;
}

namespace {

Result<RenderedImage> renderFloat(MethodRenderer& renderer, FloatTarget& target, int width, int height,
                                  const glm::mat4& transform) {
    auto ok = target.resize(width, height);
    if (!ok.ok()) return makeError(ok.error());
    target.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    glClearColor(1, 1, 1, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    DrawParams p;
    p.transform = transform;
    p.viewportPx = glm::vec2(width, height);
    renderer.draw(p);
    glDisable(GL_BLEND);
    glFinish();
    if (glGetGraphicsResetStatus() != GL_NO_ERROR)
        return makeError("The GPU context was reset while drawing " + renderer.id() + ".");
    std::string err = glErrorText();
    if (!err.empty()) return makeError(renderer.id() + ": " + err + " while drawing into the float target.");
    std::vector<float> red = target.readRed();
    RenderedImage out;
    out.grey = GreyImage(width, height);
    for (std::size_t i = 0; i < red.size(); ++i) {
        float v = red[i];
        // A NaN reaches an RGBA8 target as an undefined byte (0 on the drivers we have seen): black here.
        if (std::isnan(v)) {
            ++out.nans;
            out.grey.pixels[i] = 0;
            continue;
        }
        // The same quantisation an RGBA8 target applies (clamp, round to nearest).
        out.grey.pixels[i] = static_cast<uint8_t>(std::lround(255.0 * std::clamp(static_cast<double>(v), 0.0, 1.0)));
    }
    return out;
}

}  // namespace

Result<RenderedImage> renderStable(MethodRenderer& renderer, StabilityTargets& targets, int width, int height,
                                   const glm::mat4& transform) {
    if (targets.format == TargetFormat::Float) return renderFloat(renderer, targets.floatTarget, width, height, transform);
    RenderRequest req;
    req.width = width;
    req.height = height;
    req.transform = transform;
    auto rgba = renderRgba(renderer, targets.rgba8, req);
    if (!rgba.ok()) return makeError(rgba.error());
    return RenderedImage{greyFromRgba(rgba.value(), width, height), 0};
}

PixelError compareStable(const RenderedImage& image, const CoverageImage& ref) {
    PixelError e;
    const int W = ref.width, H = ref.height;
    double sum2 = 0;
    auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < W && y < H && ref.at(x, y) >= 1.0 - 1e-9; };
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            double refCov = ref.at(x, y);
            double grey = image.grey.at(x, y);
            double cov = 1.0 - grey / 255.0;
            double d = grey - 255.0 * (1.0 - refCov);
            sum2 += d * d;
            e.maxAbs = std::max(e.maxAbs, std::abs(d));
            if (std::abs(d) > 127.5) ++e.speckles;
            e.ink += cov;
            e.inkRef += refCov;
            if (cov < 0.5 && refCov >= 1.0 - 1e-9) {
                bool deep = true;
                for (int dy = -1; dy <= 1 && deep; ++dy)
                    for (int dx = -1; dx <= 1 && deep; ++dx) deep = inside(x + dx, y + dy);
                if (deep) ++e.holes;
            }
        }
    e.pixels = W * H;
    e.nans = image.nans;
    if (e.pixels > 0) e.rmse = std::sqrt(sum2 / e.pixels);
    return e;
}

}  // namespace gs::cli
