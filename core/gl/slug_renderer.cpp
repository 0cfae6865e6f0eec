#include "slug_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <map>
#include <set>

#include "build_cache.h"
#include "glyph_store.h"
#include "stopwatch.h"

namespace gs {

// [SECTION] textures

Result<void> SlugTextures::upload(const SlugData& d) {
    GLint maxTex = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    if (maxTex < kSlugTextureWidth || d.curveRows > maxTex || d.inlineRows > maxTex)
        return makeError("slug: the curve or band texture needs " + std::to_string(kSlugTextureWidth) + " × " +
                         std::to_string(std::max(d.curveRows, d.inlineRows)) + " texels, past this GPU's limit of " +
                         std::to_string(maxTex) + "; draw fewer glyphs.");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    curves_ = makeTexture(GL_TEXTURE_2D);
    if (d.precision == 32) {
        glTextureStorage2D(curves_.get(), 1, GL_RGBA32F, kSlugTextureWidth, d.curveRows);
        glTextureSubImage2D(curves_.get(), 0, 0, 0, kSlugTextureWidth, d.curveRows, GL_RGBA, GL_FLOAT,
                            d.curveFloat.data());
    } else {
        glTextureStorage2D(curves_.get(), 1, GL_RGBA16F, kSlugTextureWidth, d.curveRows);
        glTextureSubImage2D(curves_.get(), 0, 0, 0, kSlugTextureWidth, d.curveRows, GL_RGBA, GL_HALF_FLOAT,
                            d.curveHalf.data());
    }
    bands_ = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(bands_.get(), 1, GL_RG16UI, kSlugTextureWidth, d.bandRows);
    glTextureSubImage2D(bands_.get(), 0, 0, 0, kSlugTextureWidth, d.bandRows, GL_RG_INTEGER, GL_UNSIGNED_SHORT,
                        d.bandTexels.data());
    inline_ = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(inline_.get(), 1, GL_RGBA32UI, kSlugTextureWidth, d.inlineRows);
    glTextureSubImage2D(inline_.get(), 0, 0, 0, kSlugTextureWidth, d.inlineRows, GL_RGBA_INTEGER, GL_UNSIGNED_INT,
                        d.inlineTexels.data());
    stride_ = d.precision == 32 ? 2 : 1;
    growEm_ = d.expandEm;
    for (GLuint t : {curves_.get(), bands_.get(), inline_.get()}) {
        glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    bytes_ = d.gpuBytes();
    std::string err = glErrorText();
    if (!err.empty()) return makeError("slug: uploading the curve and band textures failed: " + err + ".");
    return {};
}

void SlugTextures::bind(GLuint program, int curveUnit, int bandUnit) const {
    glBindTextureUnit(static_cast<GLuint>(curveUnit), curves_.get());
    glBindTextureUnit(static_cast<GLuint>(bandUnit), bands_.get());
    glBindTextureUnit(static_cast<GLuint>(bandUnit + 1), inline_.get());
    glUniform1i(glGetUniformLocation(program, "uSlugCurves"), curveUnit);
    glUniform1i(glGetUniformLocation(program, "uSlugBands"), bandUnit);
    glUniform1i(glGetUniformLocation(program, "uSlugInline"), bandUnit + 1);
    glUniform1i(glGetUniformLocation(program, "uSlugInlineStride"), stride_);
    glUniform1f(glGetUniformLocation(program, "uSlugGrowEm"), growEm_);
}

double slugAutoBudget() {
    // Developer experiment: the auto band count's entry budget (kSlugAutoBudget, 4); read once per
    // process (builds run on worker threads, where getenv must not race setenv).
    static const double budget = [] {
        const char* b = std::getenv("GS_SLUG_AUTO_BUDGET");
        return b ? std::max(1.0, std::atof(b)) : kSlugAutoBudget;
    }();
    return budget;
}

std::vector<std::string> slugDefines(SlugAa aa, bool evenOdd) {
    std::vector<std::string> d;
    if (aa == SlugAa::Ss) d.push_back("SLUG_AA_SS");
    if (aa == SlugAa::Wa) d.push_back("SLUG_AA_WA");
    if (aa == SlugAa::Exact) d.push_back("SLUG_AA_EXACT");
    if (evenOdd) d.push_back("SLUG_EVEN_ODD");
    return d;
}

// [SECTION] renderer

Result<std::unique_ptr<MethodRenderer>> SlugRenderer::create(const Settings& s, bool plain, BuildCache* cache) {
    std::unique_ptr<SlugRenderer> r(new SlugRenderer());
    r->cache_ = cache;
    r->settings_ = s.slug;
    r->fontSettings_ = s.font;
    std::vector<std::string> defines = slugDefines(s.slug.aa, s.slug.evenOdd);
    if (plain) defines.push_back("SLUG_PLAIN");
    // Developer A/B timing of shader variants on a GPU (shaders/slug_common.glsl lists them):
    // GS_SLUG_DEFINES=SLUG_HEADERS,... adds preprocessor defines. Not a setting: results differ
    // only in speed, or (SLUG_FLOOR) are deliberately wrong.
    if (const char* xp = std::getenv("GS_SLUG_DEFINES")) {
        std::string all = xp;
        for (std::size_t a = 0; a < all.size();) {
            std::size_t b = all.find(',', a);
            if (b == std::string::npos) b = all.size();
            if (b > a) defines.push_back(all.substr(a, b - a));
            a = b + 1;
        }
    }
    auto prog = cachedProgram(cache, "slug.vert", "slug.frag", defines, r->createLog_);
    if (!prog.ok()) return makeError(prog.error());
    r->program_ = std::move(prog.value());
    r->defines_ = defines;
    defines.push_back("SLUG_DEBUG");
    auto debug = cachedProgram(cache, "slug.vert", "slug.frag", defines, r->createLog_);
    if (!debug.ok()) return makeError(debug.error());
    r->debugProgram_ = std::move(debug.value());
    return std::unique_ptr<MethodRenderer>(std::move(r));
}

Result<std::shared_ptr<PreparedScene>> SlugRenderer::prepare(const Scene& scene, BuildProgress* progress) const {
    auto start = std::chrono::steady_clock::now();
    auto out = std::make_shared<Prepared>();
    const std::set<uint32_t> wanted = distinctGlyphs(scene);
    std::vector<uint32_t> order(wanted.begin(), wanted.end());
    if (progress) progress->report("Slug bands", 0);
    bool reused = false;
    auto curves = slugCurvesFont(scene.font, fontSettings_, settings_);
    if (!curves.ok()) return makeError(curves.error());
    auto built = cachedSlugData(cache_, curves.value(), order, settings_, slugAutoBudget(), reused);
    if (curves.value() != scene.font) out->curveToleranceEm = curves.value()->cubicToleranceEm();
    if (!built.ok()) return makeError(built.error());
    if (progress && progress->cancelled()) return makeError(id() + ": the build was cancelled.");
    out->data = std::move(built.value());
    noteStage(out->stages, "bands", reused ? 0 : 1, reused ? 1 : 0, msSince(start));
    if (progress) progress->report("Slug bands", 1);
    std::map<uint32_t, const SlugGlyphInfo*> info;
    for (const auto& g : out->data->glyphs) info[g.glyph] = &g;

    std::vector<SlugVertex>& verts = out->verts;
    const double s = scene.sizePx;
    for (const auto& inst : scene.glyphs) {
        const SlugGlyphInfo* g = info[inst.glyph];
        if (!g || g->empty) continue;
        const Box& b = g->emBox;
        // Corners: bit 0 right, bit 1 top; each is dilated by half a pixel on screen.
        auto vertex = [&](double ex, double ey, int corner) { return slugVertex(inst.penPx, s, {ex, ey}, g, corner); };
        SlugVertex bl = vertex(b.lo.x, b.lo.y, 0), br = vertex(b.hi.x, b.lo.y, 1);
        SlugVertex tl = vertex(b.lo.x, b.hi.y, 2), tr = vertex(b.hi.x, b.hi.y, 3);
        verts.insert(verts.end(), {tl, tr, br, tl, br, bl});
        ++out->drawn;
    }
    out->cpuMs = msSince(start);
    return std::shared_ptr<PreparedScene>(std::move(out));
}

Result<void> SlugRenderer::uploadPrepared(const Scene& scene, Prepared& p) {
    auto start = std::chrono::steady_clock::now();
    data_ = std::move(p.data);
    auto up = textures_.upload(*data_);
    if (!up.ok()) return up;
    const std::vector<SlugVertex>& verts = p.verts;
    const double s = scene.sizePx;
    const int drawn = p.drawn;
    buffer_.upload(verts.data(), verts.size(), sizeof(SlugVertex), slugVertexFormat());
    sizePx_ = static_cast<float>(s);
    stats_.glyphCount = drawn;
    stats_.curveToleranceEm = p.curveToleranceEm;
    stats_.drawCalls = 1;
    stats_.gpuBytes = textures_.gpuBytes() + buffer_.gpuBytes();
    // The build's CPU and GL stages, not the time the result waited between them.
    stats_.buildMs = p.cpuMs + msSince(start);
    stats_.stages = createLog_;
    for (const auto& st : p.stages) noteStage(stats_.stages, st.name, st.built, st.reused, st.ms);
    noteStage(stats_.stages, "upload", 1, 0, msSince(start));
    return {};
}

void SlugRenderer::draw(const DrawParams& p) {
    if (buffer_.vertexCount() == 0) return;
    bool debug = probe_ || p.debug == DebugView::Cost || p.debug == DebugView::Bands;
    GLuint prog = debug ? debugProgram_->get() : program_->get();
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "uTransform"), 1, GL_FALSE, &p.transform[0][0]);
    glUniform2f(glGetUniformLocation(prog, "uViewport"), p.viewportPx.x, p.viewportPx.y);
    glUniform1f(glGetUniformLocation(prog, "uSizePx"), sizePx_);
    glUniform4fv(glGetUniformLocation(prog, "uColor"), 1, &p.color[0]);
    if (debug)
        glUniform1i(glGetUniformLocation(prog, "uDebug"), probe_ ? 3 : p.debug == DebugView::Cost ? 1 : 2);
    textures_.bind(prog);
    buffer_.draw();
}

}  // namespace gs
