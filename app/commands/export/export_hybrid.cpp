// The export of the hybrids (`hybrid-stencil`, `hybrid-tiles`, `hybrid-combined`,
// `hybrid-error`): the 16-bit field atlas (SDF and selectors) as PNG, the Slug textures as raw
// files, and hybrid.json with each glyph's field, corners, Slug bands and primitives per pass,
// in em, as the renderer made them at the export's size.
#include "export_parts.h"
#include "hybrid_renderer.h"
#include "image_io.h"

namespace gs::cli {

namespace {

Json triangles(const HybridEmTriangles& t) {
    Json out = Json::array();
    for (const HybridEmVertex& v : t.vertices) out.push_back({v.em.x, v.em.y, v.dilate});
    return out;
}

std::string drawingOf(HybridMode mode) {
    switch (mode) {
        case HybridMode::Stencil:
            return "clear the stencil to 0; draw pass 'slug' with program 'slug', glEnable(GL_STENCIL_TEST), "
                   "glStencilFunc(GL_ALWAYS, 1, 0xFF), glStencilOp(GL_KEEP, GL_REPLACE, GL_REPLACE); then pass 'sdf' "
                   "with program 'sdf', glStencilFunc(GL_NOTEQUAL, 1, 0xFF), glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP). "
                   "Blending glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA) throughout.";
        case HybridMode::Tiles:
            return "pass 'slug' with program 'slug', then pass 'sdf' with program 'sdf'; blending "
                   "glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).";
        case HybridMode::Combined:
        case HybridMode::Error:
            return "pass 'slug' with program 'slug' (the selecting shader); where \"tiled\" is true, pass 'sdf' follows "
                   "with program 'sdf', in views that keep the layout's axes on the screen's axes and (spread + 1) "
                   "field texels at least one pixel; other views draw pass 'quad' with program 'slug' instead. "
                   "Blending glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).";
    }
    return "";
}

ShaderNotes hybridNotes(HybridMode mode, const std::string& fieldFormat) {
    ShaderNotes n = baseShaderNotes(true);
    n.vertexLayout =
        "14 floats a vertex, interleaved (56 bytes), GL_TRIANGLES: a pass's primitives of every glyph in text order "
        "(hybrid.json glyphs[].primitives.<pass>, three vertices a triangle, each [x, y, dilate] in em; dilate is "
        "0, or 1 + the corner of the glyph's box, bit 0 right, bit 1 top, which the vertex shader moves out by half a "
        "pixel on screen). In buffer order: aPos = (pen.x + x · size, pen.y − y · size) in layout px (y down; size = "
        "px per em the text is laid out at), aEm = (x − slug.origin.x, y − slug.origin.y) (the "
        "glyph's curves and band transform are relative to it; (x, y) for a glyph whose slug is null), aGlyph = (slug.bandStart, slug.hBands, slug.vBands, "
        "dilate), aBand = slug.bandTransform (scaleX, scaleY, offsetX, offsetY), with zeros for the band data of a "
        "glyph whose slug is null, then aUv = (atlasBounds.left, atlasBounds.bottom) + ((x, y) − (planeBounds.left, "
        "planeBounds.bottom)) · atlas.size in field texels. The primitives are those made for the export's size "
        "(manifest.json size_px): the stencil's margins, the tiles' cells and which glyphs are tiled depend on it.";
    n.uniforms["uViewport"] = "the target's size in px (glyph quads are dilated by half a pixel on screen).";
    n.uniforms["uField"] = "unit 0: field.png (16 bits a channel) as " + fieldFormat +
                           ", its rows uploaded bottom row first (yOrigin bottom), GL_LINEAR, GL_CLAMP_TO_EDGE.";
    n.uniforms["uSlugCurves"] = "unit 1: curves.bin as slug.curves.format (GL_RGBA16F from half floats), 4096 wide, GL_NEAREST.";
    n.uniforms["uSlugBands"] = "unit 2: bands.bin as GL_RG16UI (GL_RG_INTEGER, GL_UNSIGNED_SHORT), 4096 wide, GL_NEAREST.";
    n.uniforms["uSlugInline"] = "unit 3: inline.bin as GL_RGBA32UI (GL_RGBA_INTEGER, GL_UNSIGNED_INT), 4096 wide, GL_NEAREST.";
    n.uniforms["uSlugInlineStride"] = "slug.inlineStride.";
    n.uniforms["uSlugGrowEm"] =
        "slug.growEm: how far past its band each list reaches, em (hybrid.slug_aa=exact reads it to walk one band's "
        "list for a pixel within that reach; the other modes do not read it).";
    n.drawing = drawingOf(mode);
    return n;
}

}  // namespace

Result<void> exportHybridMethod(ExportContext& c) {
    const auto* h = dynamic_cast<const HybridRenderer*>(&c.renderer);
    if (!h) return makeError("export: the " + c.request.method + " renderer is not the one this export reads.");
    const HybridMode mode = h->mode();
    const AtlasTexture tex = h->atlasTexture();
    auto texels = readTexture(tex);
    if (!texels.ok()) return makeError(texels.error());
    const int channels = tex.internalFormat == GL_R16 ? 1 : tex.internalFormat == GL_RG16 ? 2 : 4;
    // Upright for the PNG: the texture's rows go up (a field's row 0 is its bottom).
    std::vector<uint16_t> png(static_cast<std::size_t>(tex.width) * tex.height * channels);
    const std::vector<uint8_t>& b = texels.value();
    for (int y = 0; y < tex.height; ++y)
        for (std::size_t i = 0; i < static_cast<std::size_t>(tex.width) * channels; ++i) {
            std::size_t from = (static_cast<std::size_t>(tex.height - 1 - y) * tex.width * channels + i) * 2;
            png[static_cast<std::size_t>(y) * tex.width * channels + i] = static_cast<uint16_t>(b[from] | (b[from + 1] << 8));
        }
    auto wp = writePng16(c.folder.path("field.png"), tex.width, tex.height, channels, png);
    if (!wp.ok()) return makeError("export: " + wp.error());
    auto slugTextures = writeSlugTextures(c, h->slugData(), "");
    if (!slugTextures.ok()) return makeError(slugTextures.error());

    std::map<uint32_t, const SlugGlyphInfo*> slugInfo;
    for (const auto& g : h->slugData().glyphs) slugInfo[g.glyph] = &g;
    const bool selecting = mode == HybridMode::Combined || mode == HybridMode::Error;
    bool tiled = false;
    for (uint32_t g : c.glyphs)
        if (const HybridPrimitives* p = h->primitives(g); selecting && p && !p->sdf.empty()) tiled = true;

    const std::string format = channels == 1 ? "GL_R16" : channels == 2 ? "GL_RG16" : "GL_RGBA16";
    Json j;
    j["atlas"] = {{"type", "sdf"},
                  {"distanceRange", number(2 * kHybridSpreadTexels)},
                  {"distanceRangeMiddle", 0},
                  {"size", c.request.settings.hybrid.sdfRes},
                  {"width", tex.width},
                  {"height", tex.height},
                  {"yOrigin", "bottom"}};
    Json names = mode == HybridMode::Combined ? Json{"sdf", "corner selector"}
                           : mode == HybridMode::Error
                               ? Json{"sdf", "error selector 1x", "error selector 2x", "error selector 4x"}
                               : Json{"sdf"};
    j["field"] = {{"file", "field.png"}, {"format", format}, {"bitsPerChannel", 16}, {"channels", names}};
    j["slug"] = slugTextures.value();
    j["tiled"] = tiled;
    j["drawing"] = drawingOf(mode);
    j["name"] = c.font.familyName();
    j["metrics"] = metricsJson(c.font);
    j["glyphs"] = Json::array();
    for (const ExportChar& ch : c.chars) {
        Json g = glyphEntry(c.font, ch);
        const HybridRenderer::GlyphData* d = h->glyph(ch.glyph);
        const HybridPrimitives* prims = h->primitives(ch.glyph);
        auto rect = tex.rects.find(ch.glyph);
        if (d && prims && rect != tex.rects.end()) {
            const FieldGrid& fg = d->field.grid;
            Vec2 lo = fg.originEm, hi = fg.originEm + Vec2(fg.width, fg.height) / fg.res;
            const AtlasRect& r = rect->second;
            g["planeBounds"] = {{"left", lo.x}, {"bottom", lo.y}, {"right", hi.x}, {"top", hi.y}};
            g["atlasBounds"] = {{"left", r.x}, {"bottom", r.y}, {"right", r.x + r.w}, {"top", r.y + r.h}};
            g["emBox"] = {{"left", d->emBox.lo.x}, {"bottom", d->emBox.lo.y}, {"right", d->emBox.hi.x}, {"top", d->emBox.hi.y}};
            Json corners = Json::array();
            for (const Corner& k : d->corners) corners.push_back({k.position.x, k.position.y});
            g["corners"] = corners;
            auto si = slugInfo.find(ch.glyph);
            g["slug"] = si == slugInfo.end() || si->second->empty ? Json(nullptr) : slugGlyphJson(*si->second);
            g["primitives"] = {{"sdf", triangles(prims->sdf)},
                               {"slug", triangles(prims->slug)},
                               {"quad", tiled ? triangles(prims->quad) : Json::array()}};
        }
        j["glyphs"].push_back(g);
    }
    j["kerning"] = kerningJson(c);
    auto w = c.folder.writeText("hybrid.json", j.dump(2) + "\n");
    if (!w.ok()) return w;
    c.manifestExtra["textures"] = {"field.png", "curves.bin", "bands.bin", "inline.bin"};
    return writeShaders(c, hybridNotes(mode, format));
}

}  // namespace gs::cli
