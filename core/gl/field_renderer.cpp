#include "field_renderer.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "build_cache.h"
#include "glyph_atlas.h"
#include "msdf_generator.h"
#include "stopwatch.h"

namespace gs {

Result<std::unique_ptr<MethodRenderer>> FieldRenderer::create(FieldMethod method, BuildCache* cache) {
    std::unique_ptr<FieldRenderer> r(new FieldRenderer());
    r->cache_ = cache;
    auto prog = cachedProgram(cache, method.boxQuads ? "field_dilate.vert" : "sdf.vert", method.fragShader,
                              method.defines, r->createLog_);
    if (!prog.ok()) return makeError(prog.error());
    r->program_ = std::move(prog.value());
    r->method_ = std::move(method);
    return std::unique_ptr<MethodRenderer>(std::move(r));
}

FieldTexels FieldRenderer::fieldTexels(uint32_t glyph) const {
    FieldTexels t;
    const DistanceField* f = field(glyph);
    if (!f || f->grid.width == 0) return t;
    t.grid = &f->grid;
    t.value = [f](int u, int v, int c) { return f->value(u, v, c); };
    t.distanceTexels = [f](Vec2 p) { return reconstructTexels(*f, p); };
    return t;
}

const DistanceField* FieldRenderer::field(uint32_t glyph) const { return fields_.find(glyph); }

double FieldRenderer::msPerGlyph() const {
    if (fields_.all().empty()) return 0;
    double total = 0;
    for (const auto& [g, f] : fields_.all()) total += f->buildMs;
    return total / static_cast<double>(fields_.all().size());
}

Result<std::shared_ptr<PreparedScene>> FieldRenderer::prepare(const Scene& scene, BuildProgress* progress) const {
    auto start = std::chrono::steady_clock::now();
    const std::set<uint32_t> wanted = distinctGlyphs(scene);
    // Fields the cache has (same generator inputs, font and glyph) are shared, not made again.
    GlyphBuild how{id(), "fields", progress, method_.fieldKey.empty() ? nullptr : cache_,
                   method_.fieldKey + "|" + fontKey(scene.font.get())};
    auto generate = [&](uint32_t g) -> Result<DistanceField> {
        auto glyph = scene.font->glyph(g);
        if (!glyph.ok()) return makeError(glyph.error());
        const Outline& outline = glyph.value()->outline;
        return outline.empty() ? DistanceField{} : method_.generate(outline);
    };
    auto made = fields_.makeMissing(wanted, scene.font, /*sizePx=*/0, how, generate,
                                    [](const DistanceField& f) { return f.texels.size() + 64; });
    if (!made.ok()) return makeError(made.error());
    auto out = std::make_shared<Prepared>();
    out->made = std::move(made.value());
    noteStage(out->stages, "fields", out->made.built, static_cast<int>(wanted.size()) - out->made.built,
              msSince(start));
    out->cpuMs = msSince(start);
    return std::shared_ptr<PreparedScene>(std::move(out));
}

Result<void> FieldRenderer::uploadPrepared(const Scene& scene, Prepared& p) {
    auto start = std::chrono::steady_clock::now();
    // The fields changed since prepare() counted on them: build the scene again, whole.
    if (!fields_.merge(std::move(p.made), scene.font)) return setScene(scene);
    const auto uploadStart = std::chrono::steady_clock::now();
    const std::set<uint32_t> wanted = distinctGlyphs(scene);

    std::vector<uint32_t> order;
    std::vector<AtlasRect> sizes;
    int channels = 1;
    bool wide = false;  // 16-bit codes (every field of a renderer has the same bits)
    for (uint32_t g : wanted) {
        const DistanceField* found = fields_.find(g);
        if (!found)
            return makeError(id() + ": glyph " + std::to_string(g) +
                             " has no field; the scene changed between prepare() and upload().");
        const DistanceField& f = *found;
        if (f.grid.width == 0) continue;
        order.push_back(g);
        sizes.push_back({0, 0, f.grid.width, f.grid.height});
        channels = f.grid.channels;
        wide = f.is16Bit();
        spread_ = static_cast<float>(f.grid.spreadTexels);
        fieldRes_ = static_cast<float>(f.grid.res);
    }
    GLint maxTex = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    AtlasPacking pack = packAtlas(sizes, 1, 1024, maxTex);
    if (pack.width > maxTex || pack.height > maxTex)
        return makeError(method_.id + ": the field atlas needs " + std::to_string(pack.width) + "×" +
                         std::to_string(pack.height) + " texels, past this GPU's limit of " + std::to_string(maxTex) +
                         "; lower the resolution or the text.");
    // One or four channels a texel: MSDF's three travel in RGBA (alpha = MTSDF or unused), of 8
    // or 16 bits. Texels between fields read 0 ("far outside").
    const int texelChannels = channels == 1 ? 1 : 4;
    const std::size_t count = static_cast<std::size_t>(pack.width) * pack.height * texelChannels;
    std::vector<uint8_t> pixels(wide ? 0 : count, 0);
    std::vector<uint16_t> pixels16(wide ? count : 0, 0);
    std::map<uint32_t, AtlasRect>& where = rects_;
    where.clear();
    for (std::size_t i = 0; i < order.size(); ++i) {
        const DistanceField& f = *fields_.find(order[i]);
        const AtlasRect& r = pack.rects[i];
        where[order[i]] = r;
        for (int v = 0; v < f.grid.height; ++v)
            for (int u = 0; u < f.grid.width; ++u)
                for (int c = 0; c < texelChannels; ++c) {
                    std::size_t at = (static_cast<std::size_t>(r.y + v) * pack.width + r.x + u) * texelChannels + c;
                    std::size_t from = (static_cast<std::size_t>(v) * f.grid.width + u) * f.grid.channels + c;
                    if (wide) pixels16[at] = c < f.grid.channels ? f.texels16[from] : 65535;
                    else pixels[at] = c < f.grid.channels ? f.texels[from] : 255;
                }
    }
    atlasW_ = pack.width;
    atlasH_ = pack.height;
    channels_ = channels;
    wide_ = wide;
    texture_ = makeTexture(GL_TEXTURE_2D);
    const GLenum internal = texelChannels == 1 ? (wide ? GL_R16 : GL_R8) : (wide ? GL_RGBA16 : GL_RGBA8);
    glTextureStorage2D(texture_.get(), 1, internal, pack.width, pack.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture_.get(), 0, 0, 0, pack.width, pack.height, texelChannels == 1 ? GL_RED : GL_RGBA,
                        wide ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE,
                        wide ? static_cast<const void*>(pixels16.data()) : static_cast<const void*>(pixels.data()));
    glTextureParameteri(texture_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    quads_.clear();
    int drawn = 0;
    for (const auto& inst : scene.glyphs) {
        auto it = where.find(inst.glyph);
        if (it == where.end()) continue;
        const FieldGrid& g = fields_.find(inst.glyph)->grid;
        const AtlasRect& r = it->second;
        const double s = scene.sizePx;
        if (method_.boxQuads) {
            addBoxQuad(g, r, inst.penPx, s);
            ++drawn;
            continue;
        }
        // The quad covers the whole field; field v grows upwards, layout y downwards.
        Vec2 lo = g.originEm, hi = g.originEm + Vec2(g.width, g.height) / g.res;
        quads_.addQuad(static_cast<float>(inst.penPx.x + lo.x * s), static_cast<float>(inst.penPx.y - hi.y * s),
                       static_cast<float>(inst.penPx.x + hi.x * s), static_cast<float>(inst.penPx.y - lo.y * s),
                       static_cast<float>(r.x), static_cast<float>(r.y + r.h), static_cast<float>(r.x + r.w),
                       static_cast<float>(r.y));
        ++drawn;
    }
    quads_.upload();
    sizePx_ = static_cast<float>(scene.sizePx);
    stats_.glyphCount = drawn;
    stats_.gpuBytes = pixels.size() + pixels16.size() * sizeof(uint16_t) + quads_.gpuBytes();
    // The build's CPU and GL stages, not the time the result waited between them.
    stats_.buildMs = p.cpuMs + msSince(start);
    stats_.stages = createLog_;
    for (const auto& st : p.stages) noteStage(stats_.stages, st.name, st.built, st.reused, st.ms);
    noteStage(stats_.stages, "upload", 1, 0, msSince(uploadStart));
    return {};
}

void FieldRenderer::addBoxQuad(const FieldGrid& g, const AtlasRect& r, Vec2 penPx, double sizePx) {
    const Box& b = g.boundsEm;
    const Vec2 fieldHi = g.originEm + Vec2(g.width, g.height) / g.res;
    // How far a corner may move out and keep its bilinear taps on the field's own texels.
    const double paddingEm = std::min({b.lo.x - g.originEm.x, b.lo.y - g.originEm.y, fieldHi.x - b.hi.x,
                                       fieldHi.y - b.hi.y}) - 0.5 / g.res;
    auto corner = [&](double ex, double ey, float outX, float outY) {
        Vec2 em(ex, ey);
        Vec2 uv = Vec2(r.x, r.y) + (em - g.originEm) * g.res;
        return QuadVertex{static_cast<float>(penPx.x + ex * sizePx), static_cast<float>(penPx.y - ey * sizePx),
                          static_cast<float>(uv.x), static_cast<float>(uv.y), outX, outY,
                          static_cast<float>(std::max(paddingEm, 0.0)), 0.0f};
    };
    QuadVertex a = corner(b.lo.x, b.lo.y, -1, -1), c = corner(b.hi.x, b.lo.y, 1, -1);
    QuadVertex d = corner(b.hi.x, b.hi.y, 1, 1), e = corner(b.lo.x, b.hi.y, -1, 1);
    quads_.addTriangle(a, c, d);
    quads_.addTriangle(a, d, e);
}

void FieldRenderer::draw(const DrawParams& p) {
    GLuint prog = program_->get();
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "uTransform"), 1, GL_FALSE, &p.transform[0][0]);
    glUniform4fv(glGetUniformLocation(prog, "uColor"), 1, &p.color[0]);
    glUniform2f(glGetUniformLocation(prog, "uAtlasSize"), static_cast<float>(atlasW_), static_cast<float>(atlasH_));
    glUniform1f(glGetUniformLocation(prog, "uSpread"), spread_);
    if (method_.boxQuads) {
        glUniform2f(glGetUniformLocation(prog, "uViewport"), p.viewportPx.x, p.viewportPx.y);
        glUniform1f(glGetUniformLocation(prog, "uSizePx"), sizePx_);
        glUniform1f(glGetUniformLocation(prog, "uFieldRes"), fieldRes_);
    }
    for (const auto& [name, value] : method_.uniforms) glUniform1f(glGetUniformLocation(prog, name.c_str()), value);
    glBindTextureUnit(0, texture_.get());
    glUniform1i(glGetUniformLocation(prog, "uField"), 0);
    quads_.draw();
}

}  // namespace gs
