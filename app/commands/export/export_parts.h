// The pieces of an export (app/commands/export/scene_export.h) shared by the method writers: the glyph list,
// metrics and kerning in msdf-atlas-gen's units, texture read-back and the standalone shaders.
// Each writer puts its files into the export folder; none of them builds glyph data itself.
#pragma once
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "atlas_texture.h"
#include "export_folder.h"
#include "method_renderer.h"
#include "scene_export.h"
#include "slug_bands.h"

namespace gs::cli {

/// The export's JSON keeps its keys in the order written (msdf-atlas-gen's order, for readers).
using Json = nlohmann::ordered_json;
/// `v` as a JSON integer when it is whole (8, not 8.0: some msdf-atlas-gen readers take ints), else a double.
Json number(double v);

/// One exported character: its code point and the glyph drawn for it (0 = .notdef). Code point
/// 0: a glyph the shaped text draws that no exported character maps to (a ligature, a contextual
/// form), written by its index alone, as msdf-atlas-gen writes glyphs in its glyph-index mode.
struct ExportChar {
    char32_t codepoint = 0;
    uint32_t glyph = 0;
};

struct ExportContext {
    const ExportRequest& request;
    const Font& font;
    std::vector<ExportChar> chars;      // ascending code points, then the shaped text's other glyphs (code point 0)
    std::vector<uint32_t> glyphs;       // the distinct glyphs of `chars`, ascending
    MethodRenderer& renderer;           // set to the scene of `glyphs`
    ExportFolder& folder;
    Json manifestExtra = Json::object();  // method facts for the manifest
};

/// msdf-atlas-gen's "metrics" object: emSize 1, the rest in em; `yDown` (yOrigin top) negates
/// the heights (ascender, descender, underlineY) as msdf-atlas-gen -yorigin top does.
Json metricsJson(const Font& font, bool yDown = false);
/// msdf-atlas-gen's "kerning": every pair of exported characters whose glyphs kern, in em, as
/// text_layout applies it (left glyph not .notdef).
Json kerningJson(const ExportContext& c);
/// The glyph's advance in em.
double advanceEm(const Font& font, uint32_t glyph);
/// The start of a glyph's JSON entry: unicode (for a character), index and advance (em).
Json glyphEntry(const Font& font, const ExportChar& ch);

/// Level 0 of the texture, as GL holds it: rows as uploaded (row 0 first), tightly packed, 1 or
/// 2 bytes a channel (little-endian).
Result<std::vector<uint8_t>> readTexture(const AtlasTexture& t);

/// What a shader header says about a method's vertices and uniforms (the texts for the
/// standalone files; the names come from the shader source itself).
struct ShaderNotes {
    std::string vertexLayout;                    // the buffer: stride, attributes, primitive
    std::map<std::string, std::string> uniforms; // uniform name → what to set it to
    std::string drawing;                         // state and draw calls
};

/// The notes every export's shaders share (uTransform, uColor, uSizePx) and, with `field`, those of
/// a distance-field atlas (uAtlasSize, uSpread, uFieldRes); each method adds its own.
ShaderNotes baseShaderNotes(bool field);

/// Writes each program of the renderer as standalone GLSL (shaders/ names: e.g. sdf.vert,
/// sdf.frag) with a header comment from `notes`; fails on a uniform `notes` does not explain.
Result<void> writeShaders(ExportContext& c, const ShaderNotes& notes);

/// Writes the Slug textures of `d` as raw little-endian files (`prefix` + curves.bin, bands.bin,
/// inline.bin: 4096 texels a row); the JSON object naming each file, format and size, the
/// inline stride and the lists' reach past their bands (growEm, uSlugGrowEm).
Result<Json> writeSlugTextures(ExportContext& c, const SlugData& d, const std::string& prefix);
/// A glyph's place in the band texture: bandStart, hBands, vBands, bandTransform, curves.
Json slugGlyphJson(const SlugGlyphInfo& g);

/// The method writers (app/commands/export/export_fields.cpp, export_slug.cpp, export_hybrid.cpp).
Result<void> exportFieldMethod(ExportContext& c);
Result<void> exportSlugMethod(ExportContext& c);
Result<void> exportHybridMethod(ExportContext& c);

}  // namespace gs::cli
