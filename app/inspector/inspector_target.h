// The inspector's view target: an RGBA8 colour texture with a depth-stencil buffer that a
// pane draws into, blits into the window, uploads CPU-composited overlay images into and
// reads back for screenshots and the loupe. Needs the window's current context.
#pragma once
#include <cstdint>
#include <vector>

#include "gl_objects.h"

namespace gs::inspector {

class ViewTarget {
public:
    /// (Re)allocates at width × height px; false when GL refused.
    bool resize(int width, int height);
    /// Binds it as the draw framebuffer with a full viewport.
    void bind() const;
    /// Replaces the contents by RGB or RGBA pixels, top row first.
    void upload(const std::vector<uint8_t>& pixels, int channels);
    /// RGBA8, top row first, of the rectangle (x, y, w, h) in image px (y down).
    std::vector<uint8_t> read(int x, int y, int w, int h) const;
    /// Copies into the window framebuffer at (x, y) window-framebuffer px from the top.
    void blitToWindow(int x, int y, int windowFbHeight) const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    Framebuffer fbo_;
    Texture colour_;
    Renderbuffer depthStencil_;
    int width_ = 0, height_ = 0;
};

}  // namespace gs::inspector
