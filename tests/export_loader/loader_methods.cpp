// How the loader draws each family of exports, following the shaders' header comments and the
// layout JSON: one vertex buffer per pass, the uniforms named there, blending premultiplied.
#include <cstring>

#include "loader.h"

namespace loader {

namespace {

using nlohmann::json;

void setCommon(GLuint p, const Job& job) {
    glUseProgram(p);
    glUniformMatrix4fv(glGetUniformLocation(p, "uTransform"), 1, GL_FALSE, job.transform);
    glUniform4f(glGetUniformLocation(p, "uColor"), 0, 0, 0, 1);
    glUniform2f(glGetUniformLocation(p, "uViewport"), static_cast<float>(job.width), static_cast<float>(job.height));
    glUniform1f(glGetUniformLocation(p, "uSizePx"), static_cast<float>(job.sizePx));
}

/// An atlas PNG as the texture the JSON's yOrigin describes: bottom means row 0 is the image's
/// bottom row, so the rows are uploaded last first. Three channels become RGBA with alpha 1.
GLuint atlasTexture(const Image& img, const std::string& yOrigin, GLenum internalFormat, bool mipmaps) {
    const int outChannels = img.channels == 3 ? 4 : img.channels;
    const std::size_t texel = static_cast<std::size_t>(outChannels) * img.bytesPerChannel;
    const std::size_t inTexel = static_cast<std::size_t>(img.channels) * img.bytesPerChannel;
    std::vector<uint8_t> rows(static_cast<std::size_t>(img.width) * img.height * texel, 0xFF);
    for (int y = 0; y < img.height; ++y) {
        int from = yOrigin == "bottom" ? img.height - 1 - y : y;
        for (int x = 0; x < img.width; ++x)
            std::memcpy(&rows[(static_cast<std::size_t>(y) * img.width + x) * texel],
                        &img.data[(static_cast<std::size_t>(from) * img.width + x) * inTexel], inTexel);
    }
    static const GLenum formats[] = {0, GL_RED, GL_RG, GL_RGB, GL_RGBA};
    return texture(internalFormat, img.width, img.height, formats[outChannels],
                   img.bytesPerChannel == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE, rows.data(), true, mipmaps);
}

double b(const json& bounds, const char* side) { return bounds.at(side).get<double>(); }

/// A glyph's quad of boxBounds for field_dilate.vert (the shader header's vertex layout): the
/// corners bottom-left, bottom-right, top-right, bottom-left, top-right, top-left.
void addBoxQuad(std::vector<float>& v, const Placed& p, double res, double size) {
    const json &pb = p.glyph->at("planeBounds"), &ab = p.glyph->at("atlasBounds"), &box = p.glyph->at("boxBounds");
    const float pad = p.glyph->at("boxPadding").get<float>();
    auto corner = [&](const char* xs, const char* ys, float dx, float dy) {
        const double x = b(box, xs), y = b(box, ys);
        const double u = b(ab, "left") + (x - b(pb, "left")) * res, w = b(ab, "bottom") + (y - b(pb, "bottom")) * res;
        v.insert(v.end(), {static_cast<float>(p.penX + x * size), static_cast<float>(p.penY - y * size),
                           static_cast<float>(u), static_cast<float>(w), dx, dy, pad, 0});
    };
    corner("left", "bottom", -1, -1), corner("right", "bottom", 1, -1), corner("right", "top", 1, 1);
    corner("left", "bottom", -1, -1), corner("right", "top", 1, 1), corner("left", "top", -1, 1);
}

}  // namespace

GLuint programOf(const Job& job, const std::string& role) {
    for (const auto& p : job.manifest.at("method_data").at("programs"))
        if (p.at("role").get<std::string>() == role)
            return program(job.file(p.at("vertex").get<std::string>()), job.file(p.at("fragment").get<std::string>()));
    throw Failure("the manifest has no '" + role + "' program");
}

// [SECTION] atlas, sdf, msdf: msdf-atlas-gen's layout

void drawAtlas(const Job& job) {
    json layout = readJson(job.file("atlas.json"));
    const json& atlas = layout.at("atlas");
    const std::string type = atlas.at("type").get<std::string>();
    const bool coverage = type == "softmask";
    const float W = atlas.at("width").get<float>(), H = atlas.at("height").get<float>();
    Image img = readPng(job.file("atlas.png"));
    const bool mipmaps = job.manifest.at("params").value("atlas.mipmaps", "off") == "on";
    const bool wide = img.bytesPerChannel == 2;  // a 16-bit field
    GLuint tex = atlasTexture(img, atlas.at("yOrigin").get<std::string>(),
                              img.channels == 1 ? (wide ? GL_R16 : GL_R8) : (wide ? GL_RGBA16 : GL_RGBA8), mipmaps);
    const bool boxQuads = job.manifest.at("method_data").value("quads", "field") == "box";
    std::vector<float> v;
    for (const Placed& p : job.text) {
        if (!p.glyph->contains("planeBounds")) continue;
        if (boxQuads) {
            addBoxQuad(v, p, atlas.at("size").get<double>(), job.sizePx);
            continue;
        }
        const json &pb = p.glyph->at("planeBounds"), &ab = p.glyph->at("atlasBounds");
        const double s = job.sizePx;
        // yOrigin top: every y of the file grows downwards, planeBounds' too.
        const double up = atlas.at("yOrigin").get<std::string>() == "top" ? -1 : 1;
        float x0 = static_cast<float>(p.penX + b(pb, "left") * s), x1 = static_cast<float>(p.penX + b(pb, "right") * s);
        float y0 = static_cast<float>(p.penY - up * b(pb, "top") * s);
        float y1 = static_cast<float>(p.penY - up * b(pb, "bottom") * s);
        float u0 = static_cast<float>(b(ab, "left")), u1 = static_cast<float>(b(ab, "right"));
        float v0 = static_cast<float>(b(ab, "top")), v1 = static_cast<float>(b(ab, "bottom"));
        if (coverage) u0 /= W, u1 /= W, v0 /= H, v1 /= H;
        const float quad[6][4] = {{x0, y0, u0, v0}, {x1, y0, u1, v0}, {x1, y1, u1, v1},
                                  {x0, y0, u0, v0}, {x1, y1, u1, v1}, {x0, y1, u0, v1}};
        for (const auto& q : quad) v.insert(v.end(), {q[0], q[1], q[2], q[3], 0, 0, 0, 0});
    }
    Vertices quads({2, 2, 4}, v);
    GLuint prog = programOf(job, "main");
    setCommon(prog, job);
    glUniform2f(glGetUniformLocation(prog, "uAtlasSize"), W, H);
    if (!coverage) glUniform1f(glGetUniformLocation(prog, "uSpread"), atlas.at("distanceRange").get<float>() / 2);
    if (boxQuads) glUniform1f(glGetUniformLocation(prog, "uFieldRes"), atlas.at("size").get<float>());
    const json fixed = job.manifest.at("method_data").value("uniforms", json::object());
    for (const auto& [name, value] : fixed.items()) glUniform1f(glGetUniformLocation(prog, name.c_str()), value.get<float>());
    glBindTextureUnit(0, tex);
    glUniform1i(glGetUniformLocation(prog, coverage ? "uAtlas" : "uField"), 0);
    quads.draw();
}

// [SECTION] Slug: curve, band and inline-list textures

SlugTextures loadSlugTextures(const Job& job, const json& textures) {
    SlugTextures t;
    auto load = [&](const char* name, GLenum internal, GLenum format, GLenum type) {
        const json& d = textures.at(name);
        std::vector<uint8_t> bytes = readFile(job.file(d.at("file").get<std::string>()));
        const int w = d.at("width").get<int>(), h = d.at("height").get<int>();
        if (bytes.size() != d.at("bytes").get<std::size_t>()) throw Failure(std::string(name) + ": the file's size is not the JSON's");
        return texture(internal, w, h, format, type, bytes.data(), false);
    };
    const bool half = textures.at("curves").at("format").get<std::string>() == "RGBA16F";
    t.curves = load("curves", half ? GL_RGBA16F : GL_RGBA32F, GL_RGBA, half ? GL_HALF_FLOAT : GL_FLOAT);
    t.bands = load("bands", GL_RG16UI, GL_RG_INTEGER, GL_UNSIGNED_SHORT);
    t.inlineList = load("inline", GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT);
    t.stride = textures.at("inlineStride").get<int>();
    t.growEm = textures.at("growEm").get<float>();
    return t;
}

void bindSlugTextures(GLuint p, const SlugTextures& t, int first) {
    glBindTextureUnit(static_cast<GLuint>(first), t.curves);
    glBindTextureUnit(static_cast<GLuint>(first + 1), t.bands);
    glBindTextureUnit(static_cast<GLuint>(first + 2), t.inlineList);
    glUniform1i(glGetUniformLocation(p, "uSlugCurves"), first);
    glUniform1i(glGetUniformLocation(p, "uSlugBands"), first + 1);
    glUniform1i(glGetUniformLocation(p, "uSlugInline"), first + 2);
    glUniform1i(glGetUniformLocation(p, "uSlugInlineStride"), t.stride);
    glUniform1f(glGetUniformLocation(p, "uSlugGrowEm"), t.growEm);
}

void drawSlug(const Job& job) {
    json layout = readJson(job.file("slug.json"));
    SlugTextures tex = loadSlugTextures(job, layout.at("textures"));
    std::vector<float> v;
    for (const Placed& p : job.text) {
        const json& g = *p.glyph;
        if (g.at("empty").get<bool>()) continue;
        const json &box = g.at("emBox"), &band = g.at("bandTransform"), &origin = g.at("origin");
        const double ox = origin.at("x").get<double>(), oy = origin.at("y").get<double>();
        const float glyphAttr[3] = {g.at("bandStart").get<float>(), g.at("hBands").get<float>(), g.at("vBands").get<float>()};
        const float bandAttr[4] = {band.at("scaleX").get<float>(), band.at("scaleY").get<float>(),
                                   band.at("offsetX").get<float>(), band.at("offsetY").get<float>()};
        auto corner = [&](const char* xs, const char* ys, int c) {
            double ex = b(box, xs), ey = b(box, ys);
            v.insert(v.end(), {static_cast<float>(p.penX + ex * job.sizePx), static_cast<float>(p.penY - ey * job.sizePx),
                               static_cast<float>(ex - ox), static_cast<float>(ey - oy), glyphAttr[0], glyphAttr[1], glyphAttr[2],
                               static_cast<float>(1 + c), bandAttr[0], bandAttr[1], bandAttr[2], bandAttr[3]});
        };
        // Corners: 0 bottom-left, 1 bottom-right, 2 top-left, 3 top-right, dilated (1 + corner);
        // triangles tl tr br, tl br bl.
        corner("left", "top", 2), corner("right", "top", 3), corner("right", "bottom", 1);
        corner("left", "top", 2), corner("right", "bottom", 1), corner("left", "bottom", 0);
    }
    Vertices quads({2, 2, 4, 4}, v);
    GLuint prog = programOf(job, "main");
    setCommon(prog, job);
    bindSlugTextures(prog, tex, 0);
    quads.draw();
}

}  // namespace loader
