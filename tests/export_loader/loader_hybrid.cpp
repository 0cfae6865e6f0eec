// The loader's hybrids: the 16-bit field atlas, the Slug textures and each glyph's primitives
// in em, drawn in the passes hybrid.json's "drawing" text gives for the method.
#include <algorithm>

#include "loader.h"

namespace loader {

namespace {

using nlohmann::json;

struct Passes {
    std::vector<float> sdf, slug;  // 14 floats a vertex (hybrid.vert's five attributes, in location order)
};

void addPrimitives(std::vector<float>& out, const json& prims, const json& g, const Placed& p, double size, double res) {
    const json &pb = g.at("planeBounds"), &ab = g.at("atlasBounds");
    const double fx = pb.at("left").get<double>(), fy = pb.at("bottom").get<double>();
    const double ax = ab.at("left").get<double>(), ay = ab.at("bottom").get<double>();
    float slugGlyph[3] = {0, 0, 0}, band[4] = {0, 0, 0, 0};
    double ox = 0, oy = 0;  // the curve origin aEm is relative to
    if (!g.at("slug").is_null()) {
        const json &s = g.at("slug"), &t = s.at("bandTransform");
        slugGlyph[0] = s.at("bandStart").get<float>(), slugGlyph[1] = s.at("hBands").get<float>(),
        slugGlyph[2] = s.at("vBands").get<float>();
        band[0] = t.at("scaleX").get<float>(), band[1] = t.at("scaleY").get<float>(), band[2] = t.at("offsetX").get<float>(),
        band[3] = t.at("offsetY").get<float>();
        ox = s.at("origin").at("x").get<double>(), oy = s.at("origin").at("y").get<double>();
    }
    for (const json& vtx : prims) {
        const double ex = vtx.at(0).get<double>(), ey = vtx.at(1).get<double>();
        const float dilate = vtx.at(2).get<float>();
        out.insert(out.end(), {static_cast<float>(p.penX + ex * size), static_cast<float>(p.penY - ey * size),
                               static_cast<float>(ex - ox), static_cast<float>(ey - oy), slugGlyph[0], slugGlyph[1], slugGlyph[2],
                               dilate, band[0], band[1], band[2], band[3], static_cast<float>(ax + (ex - fx) * res),
                               static_cast<float>(ay + (ey - fy) * res)});
    }
}

}  // namespace

void drawHybrid(const Job& job) {
    json layout = readJson(job.file("hybrid.json"));
    const json& atlas = layout.at("atlas");
    const std::string method = job.manifest.at("method").get<std::string>();
    const double res = atlas.at("size").get<double>();
    Image img = readPng(job.file(layout.at("field").at("file").get<std::string>()));
    static const GLenum internal[] = {0, GL_R16, GL_RG16, 0, GL_RGBA16};
    GLuint field = 0;
    {
        // Rows bottom-up (yOrigin bottom), 16 bits a channel.
        const std::size_t row = static_cast<std::size_t>(img.width) * img.channels * 2;
        std::vector<uint8_t> rows(img.data.size());
        for (int y = 0; y < img.height; ++y)
            std::copy_n(&img.data[static_cast<std::size_t>(img.height - 1 - y) * row], row, &rows[static_cast<std::size_t>(y) * row]);
        static const GLenum formats[] = {0, GL_RED, GL_RG, GL_RGB, GL_RGBA};
        field = texture(internal[img.channels], img.width, img.height, formats[img.channels], GL_UNSIGNED_SHORT,
                        rows.data(), true);
    }
    SlugTextures slug;
    const bool haveSlug = !layout.at("slug").is_null();
    if (haveSlug) slug = loadSlugTextures(job, layout.at("slug"));

    Passes passes;
    for (const Placed& p : job.text) {
        const json& g = *p.glyph;
        if (!g.contains("primitives")) continue;
        const json& prims = g.at("primitives");
        addPrimitives(passes.sdf, prims.at("sdf"), g, p, job.sizePx, res);
        addPrimitives(passes.slug, prims.at("slug"), g, p, job.sizePx, res);
    }
    const std::vector<int> attrs = {2, 2, 4, 4, 2};  // aPos, aEm, aGlyph, aBand, aUv
    Vertices sdf(attrs, passes.sdf), slugPass(attrs, passes.slug);

    GLuint slugProg = programOf(job, "slug");
    GLuint sdfProg = sdf.empty() ? 0 : programOf(job, "sdf");
    auto use = [&](GLuint prog, bool withSlug) {
        glUseProgram(prog);
        glUniformMatrix4fv(glGetUniformLocation(prog, "uTransform"), 1, GL_FALSE, job.transform);
        glUniform4f(glGetUniformLocation(prog, "uColor"), 0, 0, 0, 1);
        glUniform2f(glGetUniformLocation(prog, "uViewport"), static_cast<float>(job.width), static_cast<float>(job.height));
        glUniform1f(glGetUniformLocation(prog, "uSizePx"), static_cast<float>(job.sizePx));
        glUniform1f(glGetUniformLocation(prog, "uFieldRes"), static_cast<float>(res));
        glUniform2f(glGetUniformLocation(prog, "uAtlasSize"), atlas.at("width").get<float>(), atlas.at("height").get<float>());
        glUniform1f(glGetUniformLocation(prog, "uSpread"), atlas.at("distanceRange").get<float>() / 2);
        glBindTextureUnit(0, field);
        glUniform1i(glGetUniformLocation(prog, "uField"), 0);
        if (withSlug && haveSlug) bindSlugTextures(prog, slug, 1);
    };
    if (method == "hybrid-stencil") {
        // The corner triangles (Slug) mark the stencil; the SDF quads skip those pixels.
        glEnable(GL_STENCIL_TEST);
        glStencilMask(0xFF);
        glStencilFunc(GL_ALWAYS, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_REPLACE, GL_REPLACE);
        use(slugProg, true);
        slugPass.draw();
        glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        use(sdfProg, false);
        sdf.draw();
        glDisable(GL_STENCIL_TEST);
    } else if (method == "hybrid-tiles") {
        use(slugProg, true);
        slugPass.draw();
        use(sdfProg, false);
        sdf.draw();
    } else {
        // Combined shading, hybrid-error: in this upright view at scale 1 the selector tiles (when
        // the export has any) draw the same pixels as the quads, so the tiles are drawn.
        use(slugProg, true);
        slugPass.draw();
        if (!sdf.empty()) {
            use(sdfProg, false);
            sdf.draw();
        }
    }
}

}  // namespace loader
