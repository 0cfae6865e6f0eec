// `glyphscope export` end to end: for every method, the standalone loader (tests/export_loader,
// no Glyphscope code) draws "Hamburgefonstiv 0123" from the exported files alone and must match
// `glyphscope render` of the same text and parameters within 1 grey level per pixel (llvmpipe);
// the msdf-atlas-gen JSON against FreeType's metrics and the atlas image; the BMFont file; the
// manifest's replay; bad input. Needs the full glyphscope binary (skipped without it).
#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_BBOX_H

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_test_helpers.h"
#include "method_table.h"
#include "png_test_helpers.h"
#include "settings.h"
#include "test_helpers.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The loader and `render` draw the same texels with the same shaders on the same rasterizer;
// only float rounding of positions computed in a different order may differ.
constexpr int kMaxGreyDiff = 1;
const char* kFont = "OpenSans-Regular.ttf";
// One frame for both: explicit, so the loader need not know how `render` fits its image.
const char* kFrame = "--size 48 --origin 8,60 --width 500 --height 84";

using gs::test::lineCount;
using gs::test::loadJson;
using gs::test::readFile;

class Export : public gs::test::GlyphscopeFolderTest {
protected:
    Export() : GlyphscopeFolderTest("gs_export_") {}

    struct Run {
        int code = -1;
        std::string out, err;
    };
    /// A shell line with stdout and stderr kept in files named after `tag`.
    std::string line(const std::string& binary, const std::string& args, const std::string& tag) const {
        return std::string(GS_BINARY_DIR) + "/" + binary + " " + args + " > " + path(tag + ".out") + " 2> " +
               path(tag + ".err");
    }
    /// The exit code `code` of the line of `tag`, with what it printed.
    Run result(int code, const std::string& tag) const {
        return {code, readFile(path(tag + ".out")), readFile(path(tag + ".err"))};
    }
    Run run(const std::string& binary, const std::string& args, const std::string& tag = "cmd") const {
        return result(gs::test::runLine(line(binary, args, tag)), tag);
    }
    std::string font(const std::string& name = kFont) const { return gs::test::fontPath(name); }
};

// [SECTION] round trips

struct Case {
    std::string name, method, sets;
    double growEm = 0;  // slug.json textures.growEm or hybrid.json slug.growEm, em (ss and exact: half a pixel at slug.ss_min_px)
};

TEST_F(Export, EveryMethodsLoaderImageMatchesRender) {
    const std::vector<Case> cases = {
        {"atlas", "atlas", ""},
        {"atlas_freetype", "atlas", "--set atlas.source=freetype --set atlas.px=40"},
        {"sdf", "sdf", ""},
        {"sdf_smooth", "sdf", "--set sdf.step=smooth --set sdf.res=32 --set sdf.spread=3"},
        {"msdf", "msdf", ""},
        {"mtsdf", "msdf", "--set msdf.mode=mtsdf --set msdf.res=40"},
        // 16-bit fields (16-bit PNG, GL_R16 / GL_RGBA16); the mtsdf method draws box quads (field_dilate.vert).
        {"sdf16", "sdf", "--set sdf.bits=16"},
        {"msdf16", "msdf", "--set msdf.bits=16"},
        {"mtsdf_method", "mtsdf", ""},
        {"slug", "slug", ""},
        {"slug_wa32", "slug", "--set slug.aa=wa --set slug.precision=32"},
        {"slug_ss_auto", "slug", "--set slug.aa=ss --set slug.hbands=auto --set slug.vbands=5 --set slug.fill=evenodd",
         0.5 / 12},
        // exact: its own shader, the overlaps removed in the textures, and the lists' reach
        // (uSlugGrowEm). Grown for 200 px, the lists reach 0.12 px past their bands at 48 px, so
        // pixels near a boundary integrate each band's own heights; a growEm read too large there
        // walks one list and misses curves (0.05 em: 87 grey levels off, llvmpipe 2026-12-17).
        {"slug_exact", "slug", "--set slug.aa=exact", 0.5 / 12},
        {"slug_exact32_evenodd", "slug",
         "--set slug.aa=exact --set slug.precision=32 --set slug.fill=evenodd --set slug.ss_min_px=200", 0.5 / 200},
        {"stencil", "hybrid-stencil", ""},
        {"tiles", "hybrid-tiles", "--set hybrid.min_tile_px=3"},
        {"combined", "hybrid-combined", "--set hybrid.slug_aa=avg"},
        // Tiled: at 32 texels per em a texel is 1.5 px at 48 px, where hybrid-error draws selector tiles.
        {"error", "hybrid-error", "--set hybrid.sdf_res=32"},
        {"error_exact", "hybrid-error", "--set hybrid.slug_aa=exact", 0.5 / 12},
    };
    // Every case in parallel: most of the time is starting the binaries and building.
    std::vector<std::string> chains;
    for (const Case& c : cases) {
        std::string out = path(c.name);
        std::string chain = line("glyphscope", "export --font " + font() + " --method " + c.method + " " + c.sets +
                                                   " --size 48 --out " + out,
                                 c.name + "_export") +
                            " && " + line("gs_export_loader", out + " " + kFrame + " --out " + out + "_loader.png", c.name + "_loader") +
                            " && " + line("glyphscope", "render --font " + font() + " --method " + c.method + " " + c.sets + " " +
                                                            kFrame + " --out " + out + "_render.png",
                                          c.name + "_render");
        chains.push_back(chain);
    }
    std::vector<int> codes = gs::test::runAll(chains);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        SCOPED_TRACE(c.name);
        ASSERT_EQ(codes[i], 0)
            << readFile(path(c.name + "_export.err")) << readFile(path(c.name + "_loader.err")) << readFile(path(c.name + "_render.err"));
        gs::test::PngImage a = gs::test::loadPng(path(c.name) + "_loader.png", 1),
                           b = gs::test::loadPng(path(c.name) + "_render.png", 1);
        ASSERT_EQ(a.width, 500);
        ASSERT_EQ(a.height, 84);
        ASSERT_EQ(b.width, a.width);
        ASSERT_EQ(b.height, a.height);
        int worst = 0, ink = 0;
        for (std::size_t k = 0; k < a.px.size(); ++k) {
            worst = std::max(worst, std::abs(a.px[k] - b.px[k]));
            ink += b.px[k] < 128;
        }
        EXPECT_LE(worst, kMaxGreyDiff) << "loader vs render, worst pixel";
        EXPECT_GT(ink, 2000) << "the text is drawn";
        if (c.method == "slug") {
            EXPECT_FLOAT_EQ(loadJson(path(c.name) + "/slug.json")["textures"]["growEm"].get<float>(),
                            static_cast<float>(c.growEm));
        }
        if (c.name == "sdf16" || c.name == "msdf16" || c.name == "mtsdf_method") {
            // The PNG's IHDR bit depth (byte 24), and the layout of the method's own settings.
            const std::string png = readFile(path(c.name) + "/atlas.png");
            ASSERT_GT(png.size(), 25u);
            EXPECT_EQ(static_cast<int>(png[24]), 16);
            json atlas = loadJson(path(c.name) + "/atlas.json")["atlas"];
            json m = loadJson(path(c.name) + "/manifest.json")["method_data"];
            EXPECT_EQ(m["texture"]["format"], c.name == "sdf16" ? "GL_R16" : "GL_RGBA16");
            EXPECT_EQ(m["quads"], c.method == "mtsdf" ? "box" : "field");
            if (c.method == "mtsdf") {
                gs::Settings d;
                EXPECT_EQ(atlas["type"], "mtsdf");
                EXPECT_EQ(atlas["size"].get<double>(), d.mtsdf.res);
                EXPECT_EQ(atlas["distanceRange"].get<double>(), 2 * d.mtsdf.spreadTexels);
                for (const char* u : {"uBlendFrom", "uBlendWidth", "uFootprintFrom"}) EXPECT_TRUE(m["uniforms"].contains(u)) << u;
                // Box quads: the outline's box inside the field's, with room to dilate.
                int boxes = 0;
                const json glyphs = loadJson(path(c.name) + "/atlas.json")["glyphs"];
                for (const auto& g : glyphs) {
                    if (!g.contains("boxBounds")) continue;
                    const json &box = g["boxBounds"], &pb = g["planeBounds"];
                    EXPECT_GE(box["left"].get<double>(), pb["left"].get<double>());
                    EXPECT_GE(box["bottom"].get<double>(), pb["bottom"].get<double>());
                    EXPECT_LE(box["right"].get<double>(), pb["right"].get<double>());
                    EXPECT_LE(box["top"].get<double>(), pb["top"].get<double>());
                    EXPECT_GT(g["boxPadding"].get<double>(), 0.0);
                    ++boxes;
                }
                EXPECT_EQ(boxes, 19) << "every inked glyph of the default text, Hamburgefonstiv 0123";
            }
        }
        if (c.method.rfind("hybrid-", 0) == 0) {
            json h = loadJson(path(c.name) + "/hybrid.json");
            EXPECT_FLOAT_EQ(h["slug"]["growEm"].get<float>(), static_cast<float>(c.growEm));
            // The field's channels: the SDF, and the selectors of combined shading and hybrid-error.
            const std::size_t channels = c.method == "hybrid-combined" ? 2 : c.method == "hybrid-error" ? 4 : 1;
            EXPECT_EQ(h["field"]["channels"].size(), channels);
            EXPECT_EQ(h["tiled"], c.name == "error") << "selector tiles only where a texel is 1.5 px or more";
            // 'H' has no curve: its twelve corners are the hybrids' corner data.
            for (const auto& g : h["glyphs"]) {
                if (g["unicode"] == 'H') {
                    EXPECT_EQ(g["corners"].size(), 12u);
                }
            }
        }
    }
}

// [SECTION] the msdf-atlas-gen layout and the BMFont file

/// FreeType's unscaled metrics of a glyph in em: advance and the exact outline bounds.
struct FtGlyph {
    double advance = 0, left = 0, bottom = 0, right = 0, top = 0;
    bool ink = false;
};

std::map<uint32_t, FtGlyph> freetypeMetrics(const std::string& fontPath, const json& glyphs) {
    std::map<uint32_t, FtGlyph> out;
    FT_Library lib = nullptr;
    FT_Face face = nullptr;
    if (FT_Init_FreeType(&lib) || FT_New_Face(lib, fontPath.c_str(), 0, &face)) return out;
    const double upem = face->units_per_EM;
    for (const auto& g : glyphs) {
        uint32_t index = g["index"];
        if (FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING)) continue;
        FtGlyph m;
        m.advance = face->glyph->advance.x / upem;
        FT_BBox box;
        FT_Outline_Get_BBox(&face->glyph->outline, &box);
        m.ink = face->glyph->outline.n_points > 0;
        m.left = box.xMin / upem, m.bottom = box.yMin / upem, m.right = box.xMax / upem, m.top = box.yMax / upem;
        out[index] = m;
    }
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
    return out;
}

struct FntChar {
    int x = 0, y = 0, width = 0, height = 0, xadvance = 0;
};

/// The `char` lines of a BMFont text file by id, and its `common` and `distanceField` values.
std::map<uint32_t, FntChar> parseFnt(const std::string& text, std::map<std::string, std::string>& header) {
    std::map<uint32_t, FntChar> chars;
    std::istringstream in(text);
    std::string row;
    while (std::getline(in, row)) {
        std::istringstream words(row);
        std::string tag, kv;
        words >> tag;
        std::map<std::string, std::string> v;
        while (words >> kv)
            if (auto eq = kv.find('='); eq != std::string::npos) v[kv.substr(0, eq)] = kv.substr(eq + 1);
        if (tag == "char") {
            FntChar c{std::stoi(v["x"]), std::stoi(v["y"]), std::stoi(v["width"]), std::stoi(v["height"]), std::stoi(v["xadvance"])};
            chars[static_cast<uint32_t>(std::stoul(v["id"]))] = c;
        } else if (tag == "common" || tag == "distanceField") {
            for (const auto& [k, val] : v) header[tag + "." + k] = val;
        }
    }
    return chars;
}

TEST_F(Export, AtlasJsonAgreesWithFreeTypeTheImageAndTheBmfontFile) {
    struct Field {
        std::string method, sets;
        double marginEm;  // how far planeBounds may reach past the outline's bounds
    };
    // atlas: a pixel of padding beyond the rounded-out bounds at 40 px per em; sdf: spread + 1 texels, rounded out.
    const std::vector<Field> fields = {{"atlas", "--set atlas.px=40", 2.0 / 40}, {"sdf", "--set sdf.res=32", 7.0 / 32}};
    for (const Field& f : fields) {
        SCOPED_TRACE(f.method);
        std::string out = path(f.method);
        Run r = run("glyphscope", "export --font " + font() + " --method " + f.method + " " + f.sets +
                                      " --charset ascii --out " + out);
        ASSERT_EQ(r.code, 0) << r.err;
        json j = loadJson(out + "/atlas.json");
        ASSERT_TRUE(j.is_object());
        const json& atlas = j["atlas"];
        const int W = atlas["width"], H = atlas["height"];
        EXPECT_EQ(atlas["yOrigin"], f.method == "atlas" ? "top" : "bottom");
        EXPECT_EQ(j["metrics"]["emSize"], 1);
        // The metrics' heights follow yOrigin too: the ascender is above the baseline.
        EXPECT_GT((atlas["yOrigin"] == "top" ? -1 : 1) * j["metrics"]["ascender"].get<double>(), 0.5);
        ASSERT_EQ(j["glyphs"].size(), 95u);  // U+0020–U+007E
        auto ft = freetypeMetrics(font(), j["glyphs"]);
        gs::test::PngImage image = gs::test::loadPng(out + "/atlas.png", 1);
        ASSERT_FALSE(image.px.empty());
        ASSERT_EQ(image.width, W);
        ASSERT_EQ(image.height, H);
        const std::vector<uint8_t>& png = image.px;
        // Texels that belong to a glyph's box (image rows, top-down).
        std::vector<uint8_t> owned(static_cast<std::size_t>(W) * H, 0);
        for (const auto& g : j["glyphs"]) {
            SCOPED_TRACE(g["unicode"].get<uint32_t>());
            const FtGlyph& m = ft.at(g["index"]);
            EXPECT_NEAR(g["advance"].get<double>(), m.advance, 1e-12);
            ASSERT_EQ(g.contains("planeBounds"), m.ink);
            if (!m.ink) continue;
            const json &plane = g["planeBounds"], &ab = g["atlasBounds"];
            // yOrigin top (the coverage atlas): planeBounds' y grows downwards, as msdf-atlas-gen -yorigin top.
            const double up = atlas["yOrigin"] == "top" ? -1 : 1;
            struct {
                double left, bottom, right, top;
            } pb{plane["left"].get<double>(), up * plane["bottom"].get<double>(), plane["right"].get<double>(),
                 up * plane["top"].get<double>()};
            // planeBounds hold the outline and reach past it by at most the method's margin.
            EXPECT_LE(pb.left, m.left);
            EXPECT_LE(pb.bottom, m.bottom);
            EXPECT_GE(pb.right, m.right);
            EXPECT_GE(pb.top, m.top);
            EXPECT_GE(pb.left, m.left - f.marginEm);
            EXPECT_GE(pb.bottom, m.bottom - f.marginEm);
            EXPECT_LE(pb.right, m.right + f.marginEm);
            EXPECT_LE(pb.top, m.top + f.marginEm);
            // atlasBounds lie in the image and are planeBounds at `size` texels per em.
            const double size = atlas["size"];
            int l = ab["left"], right = ab["right"], b = ab["bottom"], t = ab["top"];
            int top = f.method == "atlas" ? t : H - t, bottom = f.method == "atlas" ? b : H - b;
            EXPECT_GE(l, 0);
            EXPECT_LE(right, W);
            EXPECT_GE(top, 0);
            EXPECT_LE(bottom, H);
            EXPECT_NEAR(right - l, (pb.right - pb.left) * size, 1e-9);
            EXPECT_NEAR(bottom - top, (pb.top - pb.bottom) * size, 1e-9);
            // The box holds ink: coverage, or a texel inside the outline (above 127).
            int inside = 0;
            for (int y = top; y < bottom; ++y)
                for (int x = l; x < right; ++x) {
                    owned[static_cast<std::size_t>(y) * W + x] = 1;
                    inside += png[static_cast<std::size_t>(y) * W + x] > (f.method == "atlas" ? 0 : 127);
                }
            EXPECT_GT(inside, 0);
        }
        // And no ink outside the boxes: zero coverage, or "far outside" (0) for the field.
        int stray = 0;
        for (std::size_t i = 0; i < owned.size(); ++i) stray += !owned[i] && png[i] != 0;
        EXPECT_EQ(stray, 0) << "texels outside every glyph's atlasBounds";

        std::map<std::string, std::string> header;
        auto chars = parseFnt(readFile(out + "/atlas.fnt"), header);
        EXPECT_EQ(header["common.scaleW"], std::to_string(W));
        EXPECT_EQ(header["common.scaleH"], std::to_string(H));
        if (f.method == "sdf") {
            EXPECT_EQ(header["distanceField.fieldType"], "sdf");
            EXPECT_EQ(header["distanceField.distanceRange"], "8");
        }
        ASSERT_EQ(chars.size(), j["glyphs"].size());
        for (const auto& g : j["glyphs"]) {
            const FntChar& c = chars.at(g["unicode"].get<uint32_t>());
            EXPECT_EQ(c.xadvance, std::lround(g["advance"].get<double>() * atlas["size"].get<double>()));
            if (!g.contains("atlasBounds")) {
                EXPECT_EQ(c.width, 0);
                continue;
            }
            const json& ab = g["atlasBounds"];
            int t = ab["top"], b = ab["bottom"];
            EXPECT_EQ(c.x, ab["left"].get<int>());
            EXPECT_EQ(c.width, ab["right"].get<int>() - ab["left"].get<int>());
            EXPECT_EQ(c.y, f.method == "atlas" ? t : H - t);
            EXPECT_EQ(c.height, std::abs(t - b));
        }
    }
}

// [SECTION] the manifest

TEST_F(Export, TheManifestAloneReproducesTheExport) {
    std::string a = path("first"), b = path("again");
    Run r = run("glyphscope", "export --font " + font() + " --method msdf --set msdf.res=24 --set msdf.angle=150.25 "
                                  "--charset 'Qualität' --size 30 --out " + a);
    ASSERT_EQ(r.code, 0) << r.err;
    json m = loadJson(a + "/manifest.json");
    EXPECT_EQ(m["kind"], "glyphscope-export");
    EXPECT_EQ(m["method"], "msdf");
    EXPECT_EQ(m["params"]["msdf.res"], 24);
    EXPECT_EQ(m["params"]["msdf.angle"], 150.25);
    EXPECT_EQ(m["params"]["msdf.mode"], "msdf");
    EXPECT_EQ(m["params"].size(), gs::paramsOf("msdf").size());
    EXPECT_EQ(m["size_px"], 30);
    EXPECT_EQ(m["charset"], "Qualität");
    EXPECT_EQ(m["tool_version"], GLYPHSCOPE_VERSION);
    // From another folder, with nothing but the manifest.
    r = run("glyphscope", "export --manifest " + a + "/manifest.json --out " + b);
    ASSERT_EQ(r.code, 0) << r.err;
    json m2 = loadJson(b + "/manifest.json");
    for (const char* k : {"font", "font_path", "face", "method", "params", "size_px", "charset", "codepoints", "files"})
        EXPECT_EQ(m2[k], m[k]) << k;
    for (const auto& f : m["files"]) {
        std::string name = f;
        if (name == "manifest.json") continue;
        EXPECT_EQ(readFile(a + "/" + name), readFile(b + "/" + name)) << name << " differs in the replay";
    }
}

// [SECTION] shaping and variations

TEST_F(Export, ATextExportHoldsTheGlyphsItsShapingDraws) {
    const std::string libertine = font("LinLibertine_R.otf");
    const std::string sdf = " --method sdf --set sdf.res=16 --out ";
    std::vector<std::string> lines = {
        // Libertine draws "ffi" as one glyph (liga, on by default) that no character maps to.
        "export --font " + libertine + " --text office" + sdf + path("liga"),
        "export --font " + libertine + " --text office --features liga=0" + sdf + path("noliga"),
    };
    std::vector<std::string> shell;
    for (std::size_t i = 0; i < lines.size(); ++i) shell.push_back(line("glyphscope", lines[i], "job" + std::to_string(i)));
    std::vector<int> codes = gs::test::runAll(shell);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        Run r = result(codes[i], "job" + std::to_string(i));
        ASSERT_EQ(r.code, 0) << lines[i] << "\n" << r.err;
    }
    auto indexOnly = [](const json& glyphs) {
        int n = 0;
        for (const auto& g : glyphs) n += !g.contains("unicode");
        return n;
    };
    json liga = loadJson(path("liga") + "/atlas.json"), noliga = loadJson(path("noliga") + "/atlas.json");
    EXPECT_EQ(liga["glyphs"].size(), 6u);  // c e f i o, and the ligature
    EXPECT_EQ(indexOnly(liga["glyphs"]), 1) << liga["glyphs"].dump();
    EXPECT_EQ(indexOnly(noliga["glyphs"]), 0);
    for (const auto& g : liga["glyphs"]) {
        if (g.contains("unicode")) continue;
        EXPECT_NE(g["index"], 0);
        EXPECT_TRUE(g.contains("atlasBounds")) << "the ligature is in the atlas";
    }
    std::map<std::string, std::string> header;
    EXPECT_EQ(parseFnt(readFile(path("liga") + "/atlas.fnt"), header).size(), 5u) << "BMFont: the characters alone";
    EXPECT_EQ(loadJson(path("noliga") + "/manifest.json")["shaping"]["features"], "liga=0");
    // The manifest shapes the text again: the ligature comes back.
    Run replay = run("glyphscope", "export --manifest " + path("liga") + "/manifest.json --out " + path("again"));
    ASSERT_EQ(replay.code, 0) << replay.err;
    EXPECT_EQ(readFile(path("again") + "/atlas.json"), readFile(path("liga") + "/atlas.json"));
}

TEST_F(Export, AVariableFontExportsTheInstanceAskedForAndItsManifestReplaysIt) {
    const std::string vf = std::string(GS_SOURCE_DIR) + "/fonts/GlyphscopeStrokes-VF.ttf";
    std::string regular = path("vf_regular"), bold = path("vf_bold"), again = path("vf_again");
    ASSERT_EQ(run("glyphscope", "export --font " + vf + " --method sdf --charset HI --out " + regular).code, 0);
    Run r = run("glyphscope", "export --font " + vf + " --method sdf --charset HI --variations wght=900 --out " + bold);
    ASSERT_EQ(r.code, 0) << r.err;
    json m = loadJson(bold + "/manifest.json");
    EXPECT_EQ(m["variations"], "wght=900");
    EXPECT_EQ(loadJson(regular + "/manifest.json")["variations"], "");
    // The heavier instance's fields differ and its advances are wider (the stems grow).
    EXPECT_NE(readFile(regular + "/atlas.png"), readFile(bold + "/atlas.png"));
    json lightGlyphs = loadJson(regular + "/atlas.json")["glyphs"], boldGlyphs = loadJson(bold + "/atlas.json")["glyphs"];
    ASSERT_EQ(lightGlyphs.size(), boldGlyphs.size());
    EXPECT_GT(boldGlyphs[0]["advance"].get<double>(), lightGlyphs[0]["advance"].get<double>());
    // The manifest replays the instance, and --variations beside --manifest is refused.
    r = run("glyphscope", "export --manifest " + bold + "/manifest.json --out " + again);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(readFile(bold + "/atlas.png"), readFile(again + "/atlas.png"));
    EXPECT_EQ(run("glyphscope", "export --manifest " + bold + "/manifest.json --variations wght=100 --out " + path("vf_x")).code, 2);
    EXPECT_EQ(run("glyphscope", "export --font " + vf + " --method sdf --variations wght=5000 --out " + path("vf_y")).code, 2);
}

// [SECTION] bad input

TEST_F(Export, BadInputIsOneLineWithTheContractsExitCode) {
    struct Bad {
        std::string args, mention;
        int code;
    };
    std::string f = font();
    const std::vector<Bad> cases = {
        {"export --font " + f + " --method sdf --set slug.hbands=4 --out " + path("x"), "slug.hbands", 2},
        {"export --font " + f + " --method sdf --set sdf.res=8,16 --out " + path("x"), "one variant", 2},
        {"export --font " + f + " --method nope --out " + path("x"), "nope", 2},
        {"export --font " + f + " --method sdf", "--out", 2},
        {"export --font " + f + " --method sdf --charset ascii --text Hi --out " + path("x"), "--charset", 2},
        {"export --font " + f + " --method sdf --charset ascii --features liga=0 --out " + path("x"), "--features", 2},
        {"export --font " + f + " --method sdf --variations wght=700 --out " + path("x"), "wght", 2},
        {"export --font " + f + " --method sdf --charset \"$(printf '\\t')\" --out " + path("x"), "--charset", 2},
        {"export --manifest " + path("none.json") + " --out " + path("x"), "none.json", 2},
        {"export --font " + path("missing.ttf") + " --method sdf --out " + path("x"), "missing.ttf", 1},
        // An --out that cannot be made (even for root: /proc takes no new folders).
        {"export --font " + f + " --method sdf --out /proc/gs-export-test", "/proc", 1},
        // A bitmap atlas past any GPU's texture limit: refused before anything is rasterized.
        {"export --font " + f + " --method atlas --size 100000 --out " + path("x"), "atlas", 1},
        // Slug band data past its 16-bit offsets: refused by the build, after the folder was begun.
        {"export --font " + std::string(GS_SOURCE_DIR) + "/tests/bad_input/many-curves.ttf --method slug --charset A --out " +
             path("x"),
         "many-curves.ttf", 1},
    };
    std::vector<std::string> shell;
    for (std::size_t i = 0; i < cases.size(); ++i) shell.push_back(line("glyphscope", cases[i].args, "bad" + std::to_string(i)));
    std::vector<int> codes = gs::test::runAll(shell);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Bad& c = cases[i];
        SCOPED_TRACE(c.args);
        Run r = result(codes[i], "bad" + std::to_string(i));
        EXPECT_EQ(r.code, c.code) << r.err;
        EXPECT_EQ(lineCount(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(c.mention), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(path("x")));
    }
    // Nothing half-written: no temporary folder is left beside --out.
    for (const auto& e : fs::directory_iterator(dir_))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(Export, AFolderThatIsNotAnExportIsLeftAlone) {
    std::string out = path("precious");
    fs::create_directories(out);
    std::ofstream(out + "/notes.txt") << "keep me\n";
    Run r = run("glyphscope", "export --font " + font() + " --method sdf --out " + out);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("precious"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(out + "/notes.txt"), "keep me\n");
    EXPECT_FALSE(fs::exists(out + "/manifest.json"));
    // An earlier export is replaced whole.
    std::string again = path("again");
    ASSERT_EQ(run("glyphscope", "export --font " + font() + " --method sdf --charset AB --out " + again).code, 0);
    Run second = run("glyphscope", "export --font " + font() + " --method atlas --charset C --out " + again);
    ASSERT_EQ(second.code, 0) << second.err;
    json m = loadJson(again + "/manifest.json");
    EXPECT_EQ(m["method"], "atlas");
    EXPECT_EQ(loadJson(again + "/atlas.json")["glyphs"].size(), 1u);
}

TEST_F(Export, CharactersTheFontLacksAreNotdefWithOneWarningEach) {
    // The initials font has a dozen capitals: B and Z are not among them.
    std::string out = path("initials");
    Run r = run("glyphscope", "export --font " + font("EBGaramond-Initials.ttf") + " --method sdf --set sdf.res=16 "
                                  "--charset ABZ --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(lineCount(r.err), 2) << r.err;
    EXPECT_NE(r.err.find("U+0042 'B'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("U+005A 'Z'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(".notdef"), std::string::npos) << r.err;
    json j = loadJson(out + "/atlas.json");
    ASSERT_EQ(j["glyphs"].size(), 3u);
    const json &a = j["glyphs"][0], &b = j["glyphs"][1], &z = j["glyphs"][2];
    EXPECT_EQ(a["unicode"], 65);
    EXPECT_NE(a["index"], 0);
    EXPECT_EQ(b["index"], 0);
    EXPECT_EQ(z["index"], 0);
    EXPECT_EQ(b["atlasBounds"], z["atlasBounds"]);  // both draw the one .notdef
    json m = loadJson(out + "/manifest.json");
    EXPECT_EQ(m["missing"], json::array({66, 90}));
    EXPECT_EQ(m["glyph_count"], 2);
}

}  // namespace
