#include "gl_objects.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "shader_source.h"

namespace gs {

void deleteTexture(GLuint n) { glDeleteTextures(1, &n); }
void deleteBuffer(GLuint n) { glDeleteBuffers(1, &n); }
void deleteVertexArray(GLuint n) { glDeleteVertexArrays(1, &n); }
void deleteFramebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
void deleteRenderbuffer(GLuint n) { glDeleteRenderbuffers(1, &n); }
void deleteProgram(GLuint n) { glDeleteProgram(n); }
void deleteQuery(GLuint n) { glDeleteQueries(1, &n); }

Texture makeTexture(GLenum target) {
    GLuint n = 0;
    glCreateTextures(target, 1, &n);
    return Texture(n);
}
Buffer makeBuffer() {
    GLuint n = 0;
    glCreateBuffers(1, &n);
    return Buffer(n);
}
VertexArray makeVertexArray() {
    GLuint n = 0;
    glCreateVertexArrays(1, &n);
    return VertexArray(n);
}

namespace {

Result<GLuint> compile(GLenum stage, const std::string& file, const std::vector<std::string>& defines) {
    auto src = shaderWithIncludes(file);
    if (!src.ok()) return makeError(src.error());
    std::string text = "#version 450 core\n";
    for (const auto& d : defines) text += "#define " + d + "\n";
    text += "#line 1\n" + src.value();
    GLuint s = glCreateShader(stage);
    const char* p = text.c_str();
    glShaderSource(s, 1, &p, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
        std::string log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
        glGetShaderInfoLog(s, len, nullptr, log.data());
        glDeleteShader(s);
        while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
        for (auto& c : log)
            if (c == '\n') c = ' ';
        return makeError("Shader " + file + " does not compile: " + log);
    }
    return s;
}

}  // namespace

Result<Program> buildProgram(const std::string& vertFile, const std::string& fragFile,
                             const std::vector<std::string>& defines) {
    auto vs = compile(GL_VERTEX_SHADER, vertFile, defines);
    if (!vs.ok()) return makeError(vs.error());
    auto fs = compile(GL_FRAGMENT_SHADER, fragFile, defines);
    if (!fs.ok()) {
        glDeleteShader(vs.value());
        return makeError(fs.error());
    }
    Program prog(glCreateProgram());
    glAttachShader(prog.get(), vs.value());
    glAttachShader(prog.get(), fs.value());
    glLinkProgram(prog.get());
    glDeleteShader(vs.value());
    glDeleteShader(fs.value());
    GLint ok = 0;
    glGetProgramiv(prog.get(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(prog.get(), GL_INFO_LOG_LENGTH, &len);
        std::string log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
        glGetProgramInfoLog(prog.get(), len, nullptr, log.data());
        return makeError("Program " + vertFile + " + " + fragFile + " does not link: " + log);
    }
    return prog;
}

Result<void> OffscreenTarget::resize(int width, int height) {
    if (width == width_ && height == height_ && fbo_) return {};
    const bool isFloat = format_ == ColorFormat::Rgba32F;
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (width <= 0 || height <= 0 || width > maxSize || height > maxSize)
        return makeError("A " + std::to_string(width) + "×" + std::to_string(height) + (isFloat ? " float" : "") +
                         " render target exceeds this GPU's limit of " + std::to_string(maxSize) + " px.");
    color_ = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(color_.get(), 1, isFloat ? GL_RGBA32F : GL_RGBA8, width, height);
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
        return makeError(std::string("The ") + (isFloat ? "RGBA32F" : "RGBA8") +
                         " offscreen framebuffer is incomplete on this GPU.");
    width_ = width;
    height_ = height;
    return {};
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glViewport(0, 0, width_, height_);
}

namespace {

// GL rows run bottom to top; images top to bottom.
template <class T>
std::vector<T> flipRows(const std::vector<T>& raw, int height, std::size_t row) {
    std::vector<T> out(raw.size());
    for (int y = 0; y < height; ++y)
        std::copy_n(&raw[static_cast<std::size_t>(height - 1 - y) * row], row, &out[static_cast<std::size_t>(y) * row]);
    return out;
}

}  // namespace

std::vector<uint8_t> OffscreenTarget::readRgba() const {
    std::vector<uint8_t> raw(static_cast<std::size_t>(width_) * height_ * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    return flipRows(raw, height_, static_cast<std::size_t>(width_) * 4);
}

std::vector<float> OffscreenTarget::readRedFloat() const {
    std::vector<float> raw(static_cast<std::size_t>(width_) * height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, raw.data());
    return flipRows(raw, height_, static_cast<std::size_t>(width_));
}

std::string glErrorText() {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) return {};
    char buf[32];
    std::snprintf(buf, sizeof buf, "GL error 0x%04X", e);
    return buf;
}

}  // namespace gs
