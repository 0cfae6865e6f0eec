// The export of the atlas methods — `atlas` (coverage bitmaps), `sdf`, `msdf` (MSDF, MTSDF) and
// `mtsdf`: the atlas as PNG (16 bits a channel where the texture has them), its layout in
// msdf-atlas-gen's JSON (atlas.json) and as a BMFont text file (atlas.fnt), and the shaders.
// README "Export" says where the layout differs from msdf-atlas-gen's.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "atlas_renderer.h"
#include "export_parts.h"
#include "field_renderer.h"
#include "image_io.h"

namespace gs::cli {

namespace {

/// One glyph's quad: em bounds (y up) and atlas bounds (texels, y as the JSON's yOrigin says).
struct Placed {
    bool drawn = false;
    double left = 0, bottom = 0, right = 0, top = 0;        // planeBounds, em
    int atlasLeft = 0, atlasBottom = 0, atlasRight = 0, atlasTop = 0;
    // Box quads (field_dilate.vert): the outline's box, em, and how far its corners may move out.
    bool box = false;
    double boxLeft = 0, boxBottom = 0, boxRight = 0, boxTop = 0, boxPadding = 0;
};

Json bounds(double l, double b, double r, double t) {
    return {{"left", l}, {"bottom", b}, {"right", r}, {"top", t}};
}

Json texelBounds(int l, int b, int r, int t) { return {{"left", l}, {"bottom", b}, {"right", r}, {"top", t}}; }

std::string fmtNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// The BMFont text format (AngelCode): integer pixels of the atlas at its size, y down from the
// image's top; `distanceField` is the line msdf-bmfont-xml added for distance fields.
std::string bmfont(const ExportContext& c, const std::map<uint32_t, Placed>& placed, double size, int width,
                   int height, bool topOrigin, const std::string& fieldType, double distanceRange) {
    const Font& f = c.font;
    const long base = std::lround(f.ascenderEm() * size);
    std::string s;
    s += "info face=\"" + f.familyName() + "\" size=" + std::to_string(std::lround(size)) +
         " bold=0 italic=0 charset=\"\" unicode=1 stretchH=100 smooth=1 aa=1 padding=0,0,0,0 spacing=1,1\n";
    s += "common lineHeight=" + std::to_string(std::lround(f.lineHeightEm() * size)) + " base=" + std::to_string(base) +
         " scaleW=" + std::to_string(width) + " scaleH=" + std::to_string(height) +
         " pages=1 packed=0 alphaChnl=0 redChnl=0 greenChnl=0 blueChnl=0\n";
    s += "page id=0 file=\"atlas.png\"\n";
    if (!fieldType.empty()) s += "distanceField fieldType=" + fieldType + " distanceRange=" + fmtNumber(distanceRange) + "\n";
    // Characters only: BMFont has no entry for a glyph without a code point.
    const auto characters = std::count_if(c.chars.begin(), c.chars.end(), [](const ExportChar& ch) { return ch.codepoint != 0; });
    s += "chars count=" + std::to_string(characters) + "\n";
    for (const ExportChar& ch : c.chars) {
        if (ch.codepoint == 0) continue;
        const Placed& p = placed.at(ch.glyph);
        long x = 0, y = 0, w = 0, h = 0, xoff = 0, yoff = 0;
        if (p.drawn) {
            x = p.atlasLeft;
            w = p.atlasRight - p.atlasLeft;
            h = std::abs(p.atlasTop - p.atlasBottom);
            y = topOrigin ? p.atlasTop : height - p.atlasTop;
            // The box's corners lie on whole atlas pixels from the pen (fields are snapped to their texel lattice).
            xoff = std::lround(p.left * size);
            yoff = base - std::lround(p.top * size);
        }
        s += "char id=" + std::to_string(static_cast<uint32_t>(ch.codepoint)) + " x=" + std::to_string(x) +
             " y=" + std::to_string(y) + " width=" + std::to_string(w) + " height=" + std::to_string(h) +
             " xoffset=" + std::to_string(xoff) + " yoffset=" + std::to_string(yoff) +
             " xadvance=" + std::to_string(std::lround(advanceEm(f, ch.glyph) * size)) + " page=0 chnl=15\n";
    }
    Json kerning = kerningJson(c);
    s += "kernings count=" + std::to_string(kerning.size()) + "\n";
    for (const auto& k : kerning)
        s += "kerning first=" + std::to_string(k["unicode1"].get<uint32_t>()) +
             " second=" + std::to_string(k["unicode2"].get<uint32_t>()) +
             " amount=" + std::to_string(std::lround(k["advance"].get<double>() * size)) + "\n";
    return s;
}

std::string quadLayout(bool coverageAtlas) {
    return "8 floats a vertex, interleaved (32 bytes), GL_TRIANGLES, six vertices a glyph that has planeBounds: the "
           "quad's corners top-left, top-right, bottom-right, top-left, bottom-right, bottom-left. aPos = (pen.x + left "
           "· size, pen.y − top · size) and so on, in layout px with y down, where size is the px per em the text is "
           "laid out at and pen the glyph's pen position (advance and kerning in atlas.json, both em). " +
           std::string(coverageAtlas
                           ? "aUv = atlasBounds ÷ (atlas.width, atlas.height): normalised, y from the top (yOrigin top), "
                             "so the PNG's rows go up in their order, top row first."
                           : "aUv = atlasBounds in texels, y from the bottom (yOrigin bottom): upload the PNG's rows "
                             "bottom row first, as glTexImage2D expects.") +
           " aExtra = 0.";
}

// field_dilate.vert's quads of the outline's box (FieldRenderer::addBoxQuad).
const char* kBoxQuadLayout =
    "8 floats a vertex, interleaved (32 bytes), GL_TRIANGLES, six vertices a glyph that has boxBounds (the outline's "
    "box, em): its corners bottom-left, bottom-right, top-right, bottom-left, top-right, top-left. For a corner (x, y): "
    "aPos = (pen.x + x · size, pen.y − y · size) in layout px with y down, where size is the px per em the text is "
    "laid out at and pen the glyph's pen position (advance and kerning in atlas.json, both em); aUv = "
    "(atlasBounds.left, atlasBounds.bottom) + ((x, y) − (planeBounds.left, planeBounds.bottom)) · atlas.size, field "
    "texels from the bottom (yOrigin bottom: upload the PNG's rows bottom row first); aExtra = (dx, dy, boxPadding, 0) "
    "with (dx, dy) the em directions away from the box (−1 left or bottom, +1 right or top). The vertex shader moves "
    "each corner out by half a pixel on screen, never more than boxPadding em, so the quad covers the anti-aliased "
    "fringe and its bilinear taps stay on the glyph's own texels.";

ShaderNotes fieldNotes(bool coverageAtlas, bool mipmaps, bool boxQuads, bool wide) {
    ShaderNotes n = baseShaderNotes(true);
    n.vertexLayout = boxQuads ? kBoxQuadLayout : quadLayout(coverageAtlas);
    n.uniforms["uViewport"] = "the target's size in px (the box quads are dilated by half a pixel on screen).";
    n.uniforms["uAtlas"] = std::string("unit 0: atlas.png as GL_R8, GL_CLAMP_TO_EDGE, ") +
                           (mipmaps ? "mipmapped (glGenerateMipmap), GL_LINEAR_MIPMAP_LINEAR minification, GL_LINEAR "
                                      "magnification."
                                    : "GL_LINEAR filtering, no mipmaps.");
    n.uniforms["uField"] = wide ? "unit 0: atlas.png, 16 bits a channel, as GL_R16 (one channel) or GL_RGBA16 (MSDF: "
                                  "alpha 65535; MTSDF: the true distance in alpha) from GL_UNSIGNED_SHORT texels, "
                                  "GL_LINEAR, GL_CLAMP_TO_EDGE, no mipmaps."
                                : "unit 0: atlas.png as GL_R8 (one channel) or GL_RGBA8 (MSDF: alpha 255; MTSDF: the "
                                  "true distance in alpha), GL_LINEAR, GL_CLAMP_TO_EDGE, no mipmaps.";
    n.drawing = "glEnable(GL_BLEND), glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA), every glyph's quad in one "
                "glDrawArrays(GL_TRIANGLES), in text order.";
    return n;
}

}  // namespace

Result<void> exportFieldMethod(ExportContext& c) {
    const std::string& method = c.request.method;
    const bool coverage = method == "atlas";
    AtlasTexture tex;
    double size = 0;
    const FieldRenderer* field = nullptr;
    const AtlasRenderer* atlas = nullptr;
    if (coverage) {
        atlas = dynamic_cast<const AtlasRenderer*>(&c.renderer);
        if (!atlas) return makeError("export: the atlas renderer is not the one this export reads.");
        tex = atlas->atlasTexture();
        size = atlas->bitmapSizePx();
    } else {
        field = dynamic_cast<const FieldRenderer*>(&c.renderer);
        if (!field) return makeError("export: the " + method + " renderer is not the one this export reads.");
        tex = field->atlasTexture();
    }
    const Settings& set = c.request.settings;
    if (!coverage) size = method == "sdf" ? set.sdf.res : method == "msdf" ? set.msdf.res : set.mtsdf.res;
    const bool mtsdf = method == "mtsdf" || (method == "msdf" && set.msdf.mtsdf);
    const double spread = method == "sdf"    ? set.sdf.spreadTexels
                          : method == "msdf" ? set.msdf.spreadTexels
                                             : set.mtsdf.spreadTexels;
    const bool boxQuads = field && field->drawsBoxQuads();

    // The image, upright: a coverage atlas holds rows top-down already, a field atlas bottom-up.
    // 16-bit fields keep their 16 bits (a 16-bit PNG; the texels read back little-endian).
    auto texels = readTexture(tex);
    if (!texels.ok()) return makeError(texels.error());
    const bool wide = tex.internalFormat == GL_R16 || tex.internalFormat == GL_RGBA16;
    const int inChannels = tex.internalFormat == GL_R8 || tex.internalFormat == GL_R16 ? 1 : 4;
    const int outChannels = inChannels == 1 ? 1 : (mtsdf ? 4 : 3);
    const std::vector<uint8_t>& t = texels.value();
    const std::size_t count = static_cast<std::size_t>(tex.width) * tex.height * outChannels;
    std::vector<uint8_t> png(wide ? 0 : count);
    std::vector<uint16_t> png16(wide ? count : 0);
    for (int y = 0; y < tex.height; ++y) {
        const int row = coverage ? y : tex.height - 1 - y;
        for (int x = 0; x < tex.width; ++x)
            for (int ch = 0; ch < outChannels; ++ch) {
                const std::size_t to = (static_cast<std::size_t>(y) * tex.width + x) * outChannels + ch;
                const std::size_t from = (static_cast<std::size_t>(row) * tex.width + x) * inChannels + ch;
                if (wide) png16[to] = static_cast<uint16_t>(t[2 * from] | (t[2 * from + 1] << 8));
                else png[to] = t[from];
            }
    }
    auto w = wide ? writePng16(c.folder.path("atlas.png"), tex.width, tex.height, outChannels, png16)
                  : writePng(c.folder.path("atlas.png"), tex.width, tex.height, outChannels, png);
    if (!w.ok()) return makeError("export: " + w.error());

    std::map<uint32_t, Placed> placed;
    for (uint32_t g : c.glyphs) {
        Placed p;
        auto r = tex.rects.find(g);
        if (coverage) {
            auto box = atlas->bitmapBox(g);
            if (box && r != tex.rects.end()) {
                // The bitmap's pixel box, y down from the pen at `size` px per em → em, y up.
                p = {true, box->x / size, -(box->y + box->h) / size, (box->x + box->w) / size, -box->y / size,
                     r->second.x, r->second.y + r->second.h, r->second.x + r->second.w, r->second.y};
            }
        } else if (const DistanceField* f = field->field(g); f && f->grid.width > 0 && r != tex.rects.end()) {
            const FieldGrid& fg = f->grid;
            Vec2 lo = fg.originEm, hi = fg.originEm + Vec2(fg.width, fg.height) / fg.res;
            p = {true, lo.x, lo.y, hi.x, hi.y, r->second.x, r->second.y, r->second.x + r->second.w, r->second.y + r->second.h};
            if (boxQuads) {
                // As FieldRenderer::addBoxQuad: a corner's bilinear taps stay on the field's own texels.
                const Box& b = fg.boundsEm;
                const double pad = std::min({b.lo.x - lo.x, b.lo.y - lo.y, hi.x - b.hi.x, hi.y - b.hi.y}) - 0.5 / fg.res;
                p.box = true;
                p.boxLeft = b.lo.x, p.boxBottom = b.lo.y, p.boxRight = b.hi.x, p.boxTop = b.hi.y;
                p.boxPadding = std::max(pad, 0.0);
            }
        }
        placed[g] = p;
    }

    Json j;
    j["atlas"] = {{"type", coverage ? "softmask" : method == "sdf" ? "sdf" : mtsdf ? "mtsdf" : "msdf"}};
    if (!coverage) j["atlas"]["distanceRange"] = number(2 * spread), j["atlas"]["distanceRangeMiddle"] = 0;
    j["atlas"]["size"] = number(size);
    j["atlas"]["width"] = tex.width;
    j["atlas"]["height"] = tex.height;
    j["atlas"]["yOrigin"] = coverage ? "top" : "bottom";
    j["name"] = c.font.familyName();
    // yOrigin top (the coverage atlas, whose rows are stored top-down) holds for every y of the
    // file, as msdf-atlas-gen -yorigin top writes them: planeBounds and the metrics' heights too.
    j["metrics"] = metricsJson(c.font, coverage);
    j["glyphs"] = Json::array();
    for (const ExportChar& ch : c.chars) {
        Json g = glyphEntry(c.font, ch);
        const Placed& p = placed[ch.glyph];
        if (p.drawn) {
            const double up = coverage ? -1 : 1;  // yOrigin top: y downwards
            g["planeBounds"] = bounds(p.left, up * p.bottom, p.right, up * p.top);
            g["atlasBounds"] = texelBounds(p.atlasLeft, p.atlasBottom, p.atlasRight, p.atlasTop);
        }
        if (p.box) {
            g["boxBounds"] = bounds(p.boxLeft, p.boxBottom, p.boxRight, p.boxTop);
            g["boxPadding"] = p.boxPadding;
        }
        j["glyphs"].push_back(g);
    }
    j["kerning"] = kerningJson(c);
    auto wj = c.folder.writeText("atlas.json", j.dump(2) + "\n");
    if (!wj.ok()) return wj;
    std::string fieldType = coverage ? "" : j["atlas"]["type"].get<std::string>();
    auto wf = c.folder.writeText("atlas.fnt", bmfont(c, placed, size, tex.width, tex.height, coverage, fieldType, 2 * spread));
    if (!wf.ok()) return wf;
    const bool mipmaps = coverage && c.request.settings.atlas.mipmaps;
    c.manifestExtra["texture"] = {{"file", "atlas.png"},
                                  {"format", inChannels == 1 ? (wide ? "GL_R16" : "GL_R8") : (wide ? "GL_RGBA16" : "GL_RGBA8")},
                                  {"bits", wide ? 16 : 8},
                                  {"filter", "GL_LINEAR"},
                                  {"mipmaps", mipmaps},
                                  {"upload_rows", coverage ? "the PNG's top row first" : "the PNG's bottom row first"}};
    c.manifestExtra["quads"] = boxQuads ? "box" : "field";
    ShaderNotes notes = fieldNotes(coverage, mipmaps, boxQuads, wide);
    // The uniforms the method's settings fix: their values travel in the manifest.
    c.manifestExtra["uniforms"] = Json::object();
    if (field)
        for (const auto& [name, value] : field->fixedUniforms()) {
            c.manifestExtra["uniforms"][name] = value;
            notes.uniforms[name] = "a constant of the exported settings: " + number(value).dump() +
                                   " (manifest.json, method_data.uniforms).";
        }
    return writeShaders(c, notes);
}

}  // namespace gs::cli
