#include "loader_gl.h"

#include <epoxy/egl.h>

#include <cstring>
#include <fstream>
#include <iterator>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace loader {

// [SECTION] context

Context::Context() {
    EGLDisplay dpy = EGL_NO_DISPLAY;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client && std::strstr(client, "EGL_MESA_platform_surfaceless"))
        dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY) dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) throw Failure("no EGL display");
    if (!eglBindAPI(EGL_OPENGL_API)) throw Failure("EGL has no desktop OpenGL");
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) throw Failure("cannot create an OpenGL 4.5 core context");
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) throw Failure("eglMakeCurrent failed");
    display_ = dpy;
    context_ = ctx;
}

Context::~Context() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

std::string Context::renderer() const { return reinterpret_cast<const char*>(glGetString(GL_RENDERER)); }

// [SECTION] files

std::vector<uint8_t> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Failure(path + ": cannot be read");
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

Image readPng(const std::string& path) {
    Image img;
    if (stbi_is_16_bit(path.c_str())) {
        stbi_us* p = stbi_load_16(path.c_str(), &img.width, &img.height, &img.channels, 0);
        if (!p) throw Failure(path + ": not a readable PNG");
        img.bytesPerChannel = 2;
        const std::size_t n = static_cast<std::size_t>(img.width) * img.height * img.channels * 2;
        img.data.assign(reinterpret_cast<uint8_t*>(p), reinterpret_cast<uint8_t*>(p) + n);
        stbi_image_free(p);
    } else {
        stbi_uc* p = stbi_load(path.c_str(), &img.width, &img.height, &img.channels, 0);
        if (!p) throw Failure(path + ": not a readable PNG");
        img.data.assign(p, p + static_cast<std::size_t>(img.width) * img.height * img.channels);
        stbi_image_free(p);
    }
    return img;
}

void writeGreyPng(const std::string& path, int width, int height, const std::vector<uint8_t>& grey) {
    if (!stbi_write_png(path.c_str(), width, height, 1, grey.data(), width)) throw Failure(path + ": cannot be written");
}

// [SECTION] programs, textures, vertices

namespace {

// Throws `failure` and the object's info log where its `status` (a shader's or a program's,
// through the query GL has for each) is false.
template <class GetIv, class GetLog>
void checkStatus(GLuint object, GLenum status, GetIv getIv, GetLog getLog, const std::string& failure) {
    GLint ok = 0;
    getIv(object, status, &ok);
    if (!ok) {
        char log[4096] = {};
        getLog(object, sizeof log, nullptr, log);
        throw Failure(failure + log);
    }
}

GLuint compile(GLenum stage, const std::string& path) {
    std::vector<uint8_t> bytes = readFile(path);
    std::string text(bytes.begin(), bytes.end());
    GLuint s = glCreateShader(stage);
    const char* p = text.c_str();
    glShaderSource(s, 1, &p, nullptr);
    glCompileShader(s);
    checkStatus(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, path + " does not compile: ");
    return s;
}

}  // namespace

GLuint program(const std::string& vertPath, const std::string& fragPath) {
    GLuint vs = compile(GL_VERTEX_SHADER, vertPath), fs = compile(GL_FRAGMENT_SHADER, fragPath);
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    checkStatus(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, vertPath + " + " + fragPath + " do not link: ");
    return p;
}

GLuint texture(GLenum internalFormat, int width, int height, GLenum format, GLenum type, const void* rows, bool linear,
               bool mipmaps) {
    int levels = 1;
    if (mipmaps)
        while (((width > height ? width : height) >> levels) > 0) ++levels;
    GLuint t = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    glTextureStorage2D(t, levels, internalFormat, width, height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (width > 0 && height > 0) glTextureSubImage2D(t, 0, 0, 0, width, height, format, type, rows);
    if (mipmaps) glGenerateTextureMipmap(t);
    GLenum filter = linear ? GL_LINEAR : GL_NEAREST;
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, mipmaps ? GL_LINEAR_MIPMAP_LINEAR : filter);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, filter);
    glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    if (GLenum e = glGetError(); e != GL_NO_ERROR) throw Failure("texture upload failed (GL error " + std::to_string(e) + ")");
    return t;
}

Vertices::Vertices(const std::vector<int>& sizes, const std::vector<float>& data) {
    int stride = 0;
    for (int s : sizes) stride += s;
    count_ = static_cast<int>(data.size()) / stride;
    glCreateVertexArrays(1, &vao_);
    glCreateBuffers(1, &vbo_);
    glNamedBufferData(vbo_, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.empty() ? nullptr : data.data(),
                      GL_STATIC_DRAW);
    glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, stride * static_cast<int>(sizeof(float)));
    int offset = 0;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        GLuint at = static_cast<GLuint>(i);
        glEnableVertexArrayAttrib(vao_, at);
        glVertexArrayAttribFormat(vao_, at, sizes[i], GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset * sizeof(float)));
        glVertexArrayAttribBinding(vao_, at, 0);
        offset += sizes[i];
    }
}

Vertices::~Vertices() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void Vertices::draw() const {
    if (count_ == 0) return;
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, count_);
}

// [SECTION] target

Target::Target(int width, int height) : width_(width), height_(height) {
    glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
    glTextureStorage2D(colour_, 1, GL_RGBA8, width, height);
    glCreateRenderbuffers(1, &depthStencil_);
    glNamedRenderbufferStorage(depthStencil_, GL_DEPTH24_STENCIL8, width, height);
    glCreateFramebuffers(1, &fbo_);
    glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, colour_, 0);
    glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthStencil_);
    if (glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw Failure("incomplete framebuffer");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width, height);
    glClearColor(1, 1, 1, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

Target::~Target() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &depthStencil_);
    glDeleteTextures(1, &colour_);
}

std::vector<uint8_t> Target::readGrey() const {
    std::vector<uint8_t> rgba(static_cast<std::size_t>(width_) * height_ * 4), grey(static_cast<std::size_t>(width_) * height_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    // GL's rows go up; an image's go down.
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x)
            grey[static_cast<std::size_t>(y) * width_ + x] = rgba[(static_cast<std::size_t>(height_ - 1 - y) * width_ + x) * 4];
    return grey;
}

}  // namespace loader
