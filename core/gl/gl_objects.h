// Thin RAII owners of GL objects, programs built from the embedded shaders/ files (with
// `#include "file"` resolved), and an offscreen RGBA8 or RGBA32F + depth-stencil framebuffer.
// Needs a current context; it does not create one.
#pragma once
#include <epoxy/gl.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "result.h"

namespace gs {

/// The shaders/ files embedded at build time, by file name.
const std::map<std::string, std::string>& embeddedShaders();

/// Owns one GL name; `Deleter` is called with it on destruction.
template <void (*Deleter)(GLuint)>
class GlName {
public:
    GlName() = default;
    explicit GlName(GLuint n) : name_(n) {}
    ~GlName() { reset(); }
    GlName(GlName&& o) noexcept : name_(std::exchange(o.name_, 0)) {}
    GlName& operator=(GlName&& o) noexcept {
        if (this != &o) {
            reset();
            name_ = std::exchange(o.name_, 0);
        }
        return *this;
    }
    GlName(const GlName&) = delete;
    GlName& operator=(const GlName&) = delete;
    GLuint get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    void reset() {
        if (name_) Deleter(name_);
        name_ = 0;
    }

private:
    GLuint name_ = 0;
};

void deleteTexture(GLuint n);
void deleteBuffer(GLuint n);
void deleteVertexArray(GLuint n);
void deleteFramebuffer(GLuint n);
void deleteRenderbuffer(GLuint n);
void deleteProgram(GLuint n);
void deleteQuery(GLuint n);

using Texture = GlName<deleteTexture>;
using Buffer = GlName<deleteBuffer>;
using VertexArray = GlName<deleteVertexArray>;
using Framebuffer = GlName<deleteFramebuffer>;
using Renderbuffer = GlName<deleteRenderbuffer>;
using Program = GlName<deleteProgram>;
using Query = GlName<deleteQuery>;

Texture makeTexture(GLenum target);
Buffer makeBuffer();
VertexArray makeVertexArray();

/// Compiles and links a vertex + fragment shader pair from embedded files; `defines` are
/// inserted after the #version line. The error carries the driver's log.
Result<Program> buildProgram(const std::string& vertFile, const std::string& fragFile,
                             const std::vector<std::string>& defines = {});

/// An offscreen target's colour buffer: RGBA8 (what methods are measured in) or RGBA32F (keeps
/// what a shader wrote, NaNs and values outside 0–1 included).
enum class ColorFormat { Rgba8, Rgba32F };

/// Offscreen colour target with a 24/8 depth-stencil buffer (stencil methods need it).
class OffscreenTarget {
public:
    explicit OffscreenTarget(ColorFormat format = ColorFormat::Rgba8) : format_(format) {}
    Result<void> resize(int width, int height);
    void bind() const;
    int width() const { return width_; }
    int height() const { return height_; }
    ColorFormat format() const { return format_; }
    /// Reads the colour buffer as RGBA8, top row first (image convention: y down); an RGBA32F
    /// buffer is converted by GL (clamped, rounded).
    std::vector<uint8_t> readRgba() const;
    /// Reads the red channel as floats, top row first: as drawn for RGBA32F, k/255 for RGBA8.
    std::vector<float> readRedFloat() const;

private:
    ColorFormat format_;
    Framebuffer fbo_;
    Texture color_;
    Renderbuffer depthStencil_;
    int width_ = 0, height_ = 0;
};

/// The first GL error since the last call, as text, or empty.
std::string glErrorText();

}  // namespace gs
