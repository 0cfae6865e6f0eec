// The export of `slug`: the curve, band and inline-list textures exactly as uploaded, as raw
// little-endian files, and slug.json with each glyph's band data, em box and advance, the
// metrics and kerning (core/slug_bands.h states the textures' data rules).
#include <cstring>

#include "export_parts.h"
#include "slug_renderer.h"

namespace gs::cli {

namespace {

/// The values as little-endian bytes, whatever the host's order.
template <class T>
std::vector<uint8_t> littleEndian(const std::vector<T>& values) {
    std::vector<uint8_t> out(values.size() * sizeof(T));
    for (std::size_t i = 0; i < values.size(); ++i) {
        uint64_t bits = 0;
        std::memcpy(&bits, &values[i], sizeof(T));
        for (std::size_t b = 0; b < sizeof(T); ++b) out[i * sizeof(T) + b] = static_cast<uint8_t>(bits >> (8 * b));
    }
    return out;
}

ShaderNotes slugNotes() {
    ShaderNotes n = baseShaderNotes(false);
    n.vertexLayout =
        "12 floats a vertex, interleaved (48 bytes), GL_TRIANGLES, six vertices a glyph that is not empty: the corners "
        "of its emBox top-left, top-right, bottom-right, top-left, bottom-right, bottom-left. aPos = (pen.x + x · size, "
        "pen.y − y · size) in layout px (y down; size = px per em the text is laid out at), aEm = (x − origin.x, y − origin.y) "
        "(the glyph's curves and band transform are relative to its origin), aGlyph = (bandStart, hBands, vBands, 1 + corner) where corner is 0 bottom-left, 1 bottom-right, 2 top-left, 3 "
        "top-right (the vertex shader moves each corner out by half a pixel on screen), aBand = bandTransform "
        "(scaleX, scaleY, offsetX, offsetY).";
    n.uniforms["uViewport"] = "the target's size in px (the quad is dilated by half a pixel on screen).";
    n.uniforms["uSlugCurves"] =
        "unit 0: curves.bin as textures.curves.format (GL_RGBA16F from half floats or GL_RGBA32F), 4096 wide, GL_NEAREST.";
    n.uniforms["uSlugBands"] = "unit 1: bands.bin as GL_RG16UI (GL_RG_INTEGER, GL_UNSIGNED_SHORT), 4096 wide, GL_NEAREST.";
    n.uniforms["uSlugInline"] =
        "unit 2: inline.bin as GL_RGBA32UI (GL_RGBA_INTEGER, GL_UNSIGNED_INT), 4096 wide, GL_NEAREST.";
    n.uniforms["uSlugInlineStride"] = "textures.inlineStride: 1 for 16-bit curves, 2 for 32-bit.";
    n.uniforms["uSlugGrowEm"] =
        "textures.growEm: how far past its band each list reaches, em (slug.aa=exact reads it to walk one band's list "
        "for a pixel within that reach; the other modes do not read it).";
    n.drawing = "glEnable(GL_BLEND), glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA), every glyph's quad in one "
                "glDrawArrays(GL_TRIANGLES), in text order.";
    return n;
}

}  // namespace

Result<Json> writeSlugTextures(ExportContext& c, const SlugData& d, const std::string& prefix) {
    auto file = [&](const std::string& name, const std::string& format, int rows, const std::vector<uint8_t>& bytes)
        -> Result<Json> {
        auto w = c.folder.writeBytes(prefix + name, bytes.data(), bytes.size());
        if (!w.ok()) return makeError(w.error());
        return Json{{"file", prefix + name}, {"format", format}, {"width", kSlugTextureWidth}, {"height", rows},
                              {"bytes", bytes.size()}};
    };
    Json t;
    auto curves = d.precision == 32 ? file("curves.bin", "RGBA32F", d.curveRows, littleEndian(d.curveFloat))
                                    : file("curves.bin", "RGBA16F", d.curveRows, littleEndian(d.curveHalf));
    if (!curves.ok()) return curves;
    auto bands = file("bands.bin", "RG16UI", d.bandRows, littleEndian(d.bandTexels));
    if (!bands.ok()) return bands;
    auto inl = file("inline.bin", "RGBA32UI", d.inlineRows, littleEndian(d.inlineTexels));
    if (!inl.ok()) return inl;
    t["curves"] = curves.value();
    t["bands"] = bands.value();
    t["inline"] = inl.value();
    t["inlineStride"] = d.precision == 32 ? 2 : 1;
    t["growEm"] = d.expandEm;
    t["byteOrder"] = "little-endian";
    return t;
}

Json slugGlyphJson(const SlugGlyphInfo& g) {
    return {{"bandStart", g.bandStart},
            {"hBands", g.hbands},
            {"vBands", g.vbands},
            {"bandTransform", {{"scaleX", g.bandScaleX}, {"scaleY", g.bandScaleY}, {"offsetX", g.bandOffsetX}, {"offsetY", g.bandOffsetY}}},
            {"origin", {{"x", g.originEm.x}, {"y", g.originEm.y}}},
            {"curves", g.curves}};
}

Result<void> exportSlugMethod(ExportContext& c) {
    const auto* slug = dynamic_cast<const SlugRenderer*>(&c.renderer);
    if (!slug) return makeError("export: the slug renderer is not the one this export reads.");
    const SlugData& d = slug->data();
    auto textures = writeSlugTextures(c, d, "");
    if (!textures.ok()) return makeError(textures.error());
    std::map<uint32_t, const SlugGlyphInfo*> info;
    for (const auto& g : d.glyphs) info[g.glyph] = &g;
    Json j;
    j["textures"] = textures.value();
    j["name"] = c.font.familyName();
    j["metrics"] = metricsJson(c.font);
    j["glyphs"] = Json::array();
    for (const ExportChar& ch : c.chars) {
        Json g = glyphEntry(c.font, ch);
        auto it = info.find(ch.glyph);
        const bool empty = it == info.end() || it->second->empty;
        g["empty"] = empty;
        if (!empty) {
            const SlugGlyphInfo& s = *it->second;
            g.update(slugGlyphJson(s));
            g["emBox"] = {{"left", s.emBox.lo.x}, {"bottom", s.emBox.lo.y}, {"right", s.emBox.hi.x}, {"top", s.emBox.hi.y}};
        }
        j["glyphs"].push_back(g);
    }
    j["kerning"] = kerningJson(c);
    auto w = c.folder.writeText("slug.json", j.dump(2) + "\n");
    if (!w.ok()) return w;
    c.manifestExtra["textures"] = {"curves.bin", "bands.bin", "inline.bin"};
    return writeShaders(c, slugNotes());
}

}  // namespace gs::cli
