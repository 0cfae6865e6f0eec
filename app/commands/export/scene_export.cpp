#include "scene_export.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cli_args.h"
#include "export_parts.h"
#include "font_variations.h"
#include "gl_objects.h"
#include "report.h"
#include "text_layout.h"

namespace gs::cli {

namespace fs = std::filesystem;

// [SECTION] request

Result<std::vector<char32_t>> exportCharset(const std::string& charset, const std::string& text) {
    std::u32string chars;
    if (charset.empty()) {
        chars = decodeUtf8(text);
    } else if (charset == "ascii" || charset == "latin1") {
        for (char32_t c = 0x20; c <= 0x7E; ++c) chars.push_back(c);
        if (charset == "latin1")
            for (char32_t c = 0xA0; c <= 0xFF; ++c) chars.push_back(c);
    } else if (std::error_code ec; fs::is_regular_file(charset, ec)) {
        std::ifstream in(charset, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        if (!in) return makeError("--charset: " + charset + " cannot be read.");
        chars = decodeUtf8(ss.str());
    } else {
        chars = decodeUtf8(charset);
    }
    std::set<char32_t> set;
    for (char32_t c : chars)
        if (c >= 0x20 && c != 0x7F && !(c >= 0x80 && c < 0xA0)) set.insert(c);
    if (set.empty())
        return makeError(charset.empty() ? std::string("--text has no character to export.")
                                         : "--charset '" + charset + "' has no character to export.");
    return std::vector<char32_t>(set.begin(), set.end());
}

Settings exportSettings(const std::string& method, const Settings& settings) {
    Settings out;
    for (const auto& key : paramsOf(method)) {
        const ParamSpec* p = findParam(key);
        (void)p->set(out, p->get(settings));  // the registry reads back what it writes
    }
    return out;
}

// [SECTION] shared pieces

Json number(double v) {
    if (v == std::floor(v) && std::abs(v) < 9007199254740992.0) return static_cast<int64_t>(v);
    return v;
}

Json metricsJson(const Font& font, bool yDown) {
    const double s = yDown ? -1 : 1;
    return {{"emSize", 1},
            {"lineHeight", font.lineHeightEm()},
            {"ascender", s * font.ascenderEm()},
            {"descender", s * font.descenderEm()},
            {"underlineY", s * font.underlineYEm()},
            {"underlineThickness", font.underlineThicknessEm()}};
}

double advanceEm(const Font& font, uint32_t glyph) {
    auto g = font.glyph(glyph);
    return g.ok() ? g.value()->advanceEm : 0.0;
}

Json glyphEntry(const Font& font, const ExportChar& ch) {
    Json g = Json::object();
    if (ch.codepoint != 0) g["unicode"] = static_cast<uint32_t>(ch.codepoint);
    g["index"] = ch.glyph;
    g["advance"] = advanceEm(font, ch.glyph);
    return g;
}

Json kerningJson(const ExportContext& c) {
    Json out = Json::array();
    for (const ExportChar& a : c.chars) {
        if (a.glyph == 0 || a.codepoint == 0) continue;  // text_layout kerns only after a glyph the font has
        for (const ExportChar& b : c.chars) {
            if (b.codepoint == 0) continue;
            double k = c.font.kerningEm(a.glyph, b.glyph);
            if (k != 0.0)
                out.push_back({{"unicode1", static_cast<uint32_t>(a.codepoint)},
                               {"unicode2", static_cast<uint32_t>(b.codepoint)},
                               {"advance", k}});
        }
    }
    return out;
}

Result<std::vector<uint8_t>> readTexture(const AtlasTexture& t) {
    GLenum format = 0, type = GL_UNSIGNED_BYTE;
    int channels = 0, bytes = 1;
    switch (t.internalFormat) {
        case GL_R8: format = GL_RED, channels = 1; break;
        case GL_RGBA8: format = GL_RGBA, channels = 4; break;
        case GL_R16: format = GL_RED, channels = 1, type = GL_UNSIGNED_SHORT, bytes = 2; break;
        case GL_RG16: format = GL_RG, channels = 2, type = GL_UNSIGNED_SHORT, bytes = 2; break;
        case GL_RGBA16: format = GL_RGBA, channels = 4, type = GL_UNSIGNED_SHORT, bytes = 2; break;
        default: return makeError("export: the atlas texture has a format the export does not know.");
    }
    if (t.texture == 0 || t.width <= 0 || t.height <= 0) return makeError("export: the renderer has no atlas texture.");
    std::vector<uint8_t> out(static_cast<std::size_t>(t.width) * t.height * channels * bytes);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(t.texture, 0, format, type, static_cast<GLsizei>(out.size()), out.data());
    std::string err = glErrorText();
    if (!err.empty()) return makeError("export: reading the atlas texture back failed (" + err + ").");
    return out;
}

// [SECTION] the export

namespace {

/// Environment experiments that change what a method draws: recorded; the Slug shader variants
/// of GS_SLUG_DEFINES are timing experiments (one of them deliberately wrong) and refused.
Json environmentJson() {
    Json env = Json::object();
    for (const char* k : {"GS_HYBRID_SELECTOR_TILES", "GS_HYBRID_SELECTOR_TILE_PX", "GS_SLUG_AUTO_BUDGET", "GS_FIELD_QUADS"})
        if (const char* v = std::getenv(k); v && *v) env[k] = v;
    return env;
}

bool usesSlug(const std::string& method) { return method == "slug" || method.rfind("hybrid-", 0) == 0; }

}  // namespace

Result<ExportSummary> exportMethod(const ExportRequest& r, const std::shared_ptr<const Font>& font) {
    if (!isMethod(r.method)) return makeError("export: unknown method '" + r.method + "'.");
    if (const char* x = std::getenv("GS_SLUG_DEFINES"); x && *x && usesSlug(r.method))
        return makeError("export: GS_SLUG_DEFINES=" + std::string(x) +
                         " selects a Slug shader experiment, not the method; unset it to export " + r.method + ".");
    // The folder first: an unwritable --out fails before the build, and a failed build leaves nothing.
    auto folder = ExportFolder::open(r.outDir);
    if (!folder.ok()) return makeError(folder.error());
    ExportFolder& dir = *folder.value();

    ExportSummary summary;
    std::vector<ExportChar> chars;
    std::set<uint32_t> distinct;
    for (char32_t cp : r.codepoints) {
        uint32_t g = font->glyphIndex(cp);
        if (g == 0) summary.missing.push_back(cp);
        auto loaded = font->glyph(g);
        if (!loaded.ok()) return makeError(loaded.error());
        chars.push_back({cp, g});
        distinct.insert(g);
    }
    // A text's export holds the glyphs its shaping draws too (ligatures, contextual forms).
    if (r.charset.empty()) {
        auto laid = layoutText(*font, decodeUtf8(r.text), r.sizePx, Vec2(0.0), 0, r.shaping);
        if (!laid.ok()) return makeError(laid.error());
        std::set<uint32_t> shaped;
        for (const PlacedGlyph& p : laid.value().glyphs)
            if (!distinct.count(p.glyph)) shaped.insert(p.glyph);
        for (uint32_t g : shaped) {
            auto loaded = font->glyph(g);
            if (!loaded.ok()) return makeError(loaded.error());
            chars.push_back({0, g});
            distinct.insert(g);
        }
    }
    std::vector<uint32_t> glyphs(distinct.begin(), distinct.end());
    summary.glyphs = static_cast<int>(glyphs.size());

    auto fits = checkAtlasLimit(r.method, r.settings, *font, glyphs, r.sizePx);
    if (!fits.ok()) return makeError(fits.error());
    auto renderer = createRenderer(r.method, r.settings);
    if (!renderer.ok()) return makeError(renderer.error());
    // Each glyph once, all at the origin: the textures depend on the set of glyphs and the size only.
    Scene scene{font, {}, r.sizePx};
    for (uint32_t g : glyphs) scene.glyphs.push_back({g, Vec2(0.0)});
    auto built = renderer.value()->setScene(scene);
    if (!built.ok()) return makeError(built.error());

    ExportContext c{r, *font, chars, glyphs, *renderer.value(), dir};
    Result<void> wrote = r.method == "slug"                  ? exportSlugMethod(c)
                         : r.method.rfind("hybrid-", 0) == 0 ? exportHybridMethod(c)
                                                             : exportFieldMethod(c);
    if (!wrote.ok()) return makeError(wrote.error());

    Json m;
    m["kind"] = "glyphscope-export";
    m["tool_version"] = GLYPHSCOPE_VERSION;
    m["command"] = r.commandLine;
    m["date"] = isoDate();
    m["font"] = font->fileName();
    std::error_code ec;
    fs::path abs = fs::absolute(r.fontPath, ec);
    m["font_path"] = ec ? r.fontPath : abs.lexically_normal().string();
    m["face"] = r.face;
    m["variations"] = formatVariations(font->variations());  // "" for the default instance
    m["method"] = r.method;
    m["label"] = methodLabel(r.method, r.settings);
    m["params"] = Json::object();
    const nlohmann::json params = paramsJson(r.method, r.settings);
    for (const auto& key : paramsOf(r.method)) {
        const nlohmann::json& value = params.at(key);
        m["params"][key] = value.is_number() ? number(value.get<double>()) : Json(value.get<std::string>());
    }
    m["size_px"] = number(r.sizePx);
    m["charset"] = r.charset;
    m["text"] = r.charset.empty() ? r.text : "";
    const ShapingOptions& sh = r.shaping;
    m["shaping"] = {{"features", sh.features}, {"script", sh.script}, {"language", sh.language},
                    {"direction", directionName(sh.direction)}};
    Json cps = Json::array();
    for (char32_t cp : r.codepoints) cps.push_back(static_cast<uint32_t>(cp));
    m["codepoints"] = cps;
    Json missing = Json::array();
    for (char32_t cp : summary.missing) missing.push_back(static_cast<uint32_t>(cp));
    m["missing"] = missing;
    m["glyph_count"] = summary.glyphs;
    m["environment"] = environmentJson();
    m["method_data"] = c.manifestExtra;
    Json files = Json::array();
    for (const auto& f : dir.files()) files.push_back(f);
    files.push_back("manifest.json");
    m["files"] = files;
    auto wm = dir.writeText("manifest.json", m.dump(2) + "\n");
    if (!wm.ok()) return makeError(wm.error());
    summary.files = dir.files();
    auto done = dir.commit();
    if (!done.ok()) return makeError(done.error());
    return summary;
}

}  // namespace gs::cli
