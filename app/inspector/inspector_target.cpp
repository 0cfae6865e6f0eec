#include "inspector_target.h"

#include <algorithm>

namespace gs::inspector {

bool ViewTarget::resize(int width, int height) {
    width = std::max(1, width), height = std::max(1, height);
    if (width == width_ && height == height_ && fbo_) return true;
    GLuint n = 0;
    glCreateFramebuffers(1, &n);
    fbo_ = Framebuffer(n);
    colour_ = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(colour_.get(), 1, GL_RGBA8, width, height);
    glTextureParameteri(colour_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(colour_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCreateRenderbuffers(1, &n);
    depthStencil_ = Renderbuffer(n);
    glNamedRenderbufferStorage(depthStencil_.get(), GL_DEPTH24_STENCIL8, width, height);
    glNamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, colour_.get(), 0);
    glNamedFramebufferRenderbuffer(fbo_.get(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthStencil_.get());
    width_ = width, height_ = height;
    return glCheckNamedFramebufferStatus(fbo_.get(), GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void ViewTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glViewport(0, 0, width_, height_);
}

void ViewTarget::upload(const std::vector<uint8_t>& pixels, int channels) {
    // GL rows go upwards: flip while converting to RGBA.
    std::vector<uint8_t> rgba(static_cast<std::size_t>(width_) * height_ * 4, 255);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const uint8_t* s = &pixels[(static_cast<std::size_t>(height_ - 1 - y) * width_ + x) * channels];
            uint8_t* d = &rgba[(static_cast<std::size_t>(y) * width_ + x) * 4];
            for (int k = 0; k < 3; ++k) d[k] = s[channels == 1 ? 0 : k];
            d[3] = channels == 4 ? s[3] : 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(colour_.get(), 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
}

std::vector<uint8_t> ViewTarget::read(int x, int y, int w, int h) const {
    std::vector<uint8_t> flipped(static_cast<std::size_t>(w) * h * 4, 0), out(flipped.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, height_ - y - h, w, h, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    for (int r = 0; r < h; ++r)
        std::copy_n(&flipped[static_cast<std::size_t>(h - 1 - r) * w * 4], w * 4, &out[static_cast<std::size_t>(r) * w * 4]);
    return out;
}

void ViewTarget::blitToWindow(int x, int y, int windowFbHeight) const {
    glBlitNamedFramebuffer(fbo_.get(), 0, 0, 0, width_, height_, x, windowFbHeight - y - height_, x + width_,
                           windowFbHeight - y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

}  // namespace gs::inspector
