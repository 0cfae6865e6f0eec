// The standalone loader's GL side: its own EGL context, programs from the exported GLSL files,
// textures from PNG and raw files, a vertex buffer of floats and an RGBA8 + depth-stencil
// target read back as grey. It uses EGL, libepoxy and stb_image only — no Glyphscope code —
// so that it reads an export the way an engine would.
#pragma once
#include <epoxy/gl.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace loader {

/// Every failure of the loader: the message ends the process with exit code 1.
struct Failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A surfaceless OpenGL 4.5 core context, current while the object lives.
class Context {
public:
    Context();
    ~Context();
    std::string renderer() const;

private:
    void* display_ = nullptr;
    void* context_ = nullptr;
};

/// Compiles and links two exported shader files; throws with the driver's log.
GLuint program(const std::string& vertPath, const std::string& fragPath);

struct Image {
    int width = 0, height = 0, channels = 0, bytesPerChannel = 1;
    std::vector<uint8_t> data;  // rows top-down as in the file; 16-bit channels in host order
};
/// Reads an 8- or 16-bit PNG as stored (no conversion of channels).
Image readPng(const std::string& path);
/// Writes an 8-bit grey PNG, rows top-down.
void writeGreyPng(const std::string& path, int width, int height, const std::vector<uint8_t>& grey);
/// The bytes of a file.
std::vector<uint8_t> readFile(const std::string& path);

/// A 2D texture of one level (or a full mipmap chain) from tightly packed rows, row 0 first.
GLuint texture(GLenum internalFormat, int width, int height, GLenum format, GLenum type, const void* rows,
               bool linear, bool mipmaps = false);

/// An interleaved float vertex buffer: `sizes` floats per attribute, attribute i at location i.
class Vertices {
public:
    Vertices(const std::vector<int>& sizes, const std::vector<float>& data);
    ~Vertices();
    void draw() const;
    bool empty() const { return count_ == 0; }

private:
    GLuint vao_ = 0, vbo_ = 0;
    int count_ = 0;
};

/// An RGBA8 colour + 24/8 depth-stencil framebuffer, bound, cleared to white.
class Target {
public:
    Target(int width, int height);
    ~Target();
    /// The red channel, rows top-down.
    std::vector<uint8_t> readGrey() const;

private:
    int width_, height_;
    GLuint fbo_ = 0, colour_ = 0, depthStencil_ = 0;
};

}  // namespace loader
