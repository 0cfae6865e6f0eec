// The standalone loader of `glyphscope export` folders (tests/test_export.cpp runs it): it lays
// out a text from the exported metrics and kerning and draws it with the exported textures and
// shaders, as an engine would, reading nothing but the export's files.
#pragma once
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "loader_gl.h"

namespace loader {

/// A glyph of the laid-out text: its JSON entry (per code point) and baseline pen position
/// in layout px, y down.
struct Placed {
    const nlohmann::json* glyph;
    double penX, penY;
};

struct Job {
    std::string dir;                 // the export folder
    nlohmann::json manifest;
    double sizePx = 48;              // px per em the text is laid out at
    int width = 0, height = 0;       // the image
    std::vector<Placed> text;        // laid out by layoutText
    float transform[16] = {};        // layout px → clip, column-major
    std::string file(const std::string& name) const { return dir + "/" + name; }
};

nlohmann::json readJson(const std::string& path);

/// Pen positions from the JSON's glyphs (by "unicode"), advances and kerning (em), as the
/// export's README rule says: kerning before a glyph when the previous one is not .notdef.
std::vector<Placed> layoutText(const nlohmann::json& layout, const std::u32string& text, double sizePx, double originX,
                               double originY);

/// The program of the manifest's "method_data.programs" entry with this role, compiled.
GLuint programOf(const Job& job, const std::string& role);

/// The three families of exported methods; each draws `job.text` into the bound target.
void drawAtlas(const Job& job);   // atlas, sdf, msdf: atlas.json + atlas.png
void drawSlug(const Job& job);    // slug: slug.json + curves/bands/inline textures
void drawHybrid(const Job& job);  // hybrid-*: hybrid.json + field.png + the Slug textures

/// The texture of a Slug "textures" object ({curves, bands, inline}) bound to units first, first + 1, first + 2.
struct SlugTextures {
    GLuint curves = 0, bands = 0, inlineList = 0;
    int stride = 1;
    float growEm = 0;  // textures.growEm: uSlugGrowEm
};
SlugTextures loadSlugTextures(const Job& job, const nlohmann::json& textures);
void bindSlugTextures(GLuint program, const SlugTextures& t, int firstUnit);

}  // namespace loader
