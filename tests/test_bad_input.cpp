// Issue 8: bad fonts, bad parameters, GPU limits and GL failures give one line naming the
// file, glyph or parameter and docs/cli.md's exit code (1 runtime, 2 usage) — never a crash.
// Suites: BadInputFont / BadInputOutline / BadInputGl run in this process; BadInputBench
// spawns glyphscope-bench (every build has it); BadInputCli spawns glyphscope (the inspector
// build only: the sanitizer run of test.sh leaves it out). Fonts: tests/bad_input/.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_test_helpers.h"
#include "corner_detection.h"
#include "font_loader.h"
#include "gl_objects.h"
#include "hybrid_regions.h"
#include "gpu_test_env.h"
#include "method_renderer.h"
#include "offscreen_render.h"
#include "quality_protocol.h"
#include "quality_runner.h"
#include "sdf_generator.h"
#include "settings.h"
#include "test_helpers.h"
#include "text_layout.h"

namespace {

namespace fs = std::filesystem;

using gs::test::CommandResult;
using gs::test::lineCount;
using gs::test::runBinary;
using gs::test::scratchPath;
using gs::test::shellQuote;

std::string badFont(const std::string& name) { return std::string(GS_SOURCE_DIR) + "/tests/bad_input/" + name; }

/// The error contract of docs/cli.md: exit `code`, exactly one line, "glyphscope: ", naming `mention`.
void expectError(const CommandResult& r, int code, const std::string& mention, const std::string& what) {
    EXPECT_EQ(r.code, code) << what << "\n" << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << what << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("glyphscope: ", 0), 0u) << what << "\n" << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << what << ": should name '" << mention << "'\n" << r.err;
}

/// Each of `options` (an option and its bad value: "--sizes 0") after `command` is a usage error
/// naming the option; `tail` (the output option) ends each command line.
void expectOptionsRefused(const std::string& binary, const std::string& command, const std::vector<std::string>& options,
                          const std::string& tail) {
    for (const std::string& o : options) {
        const std::string args = command + " " + o;
        expectError(runBinary(binary, args + tail), 2, o.substr(0, o.find(' ')), args);
    }
}

std::string openSans() { return gs::test::fontPath("OpenSans-Regular.ttf"); }

// The bad font files every command must refuse: (path, what the message must name).
std::vector<std::pair<std::string, std::string>> badFontFiles() {
    std::string empty = scratchPath("empty.ttf");
    std::ofstream(empty, std::ios::binary).flush();
    std::string truncated = scratchPath("truncated.ttf");
    {
        std::ifstream in(openSans(), std::ios::binary);
        std::vector<char> bytes(1000);
        in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::ofstream(truncated, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    std::string text = scratchPath("not-a-font.ttf");
    std::ofstream(text) << "This is a text file, not a font.\n";
    std::string dir = scratchPath("a-directory.ttf");
    fs::create_directories(dir);
    return {{empty, "empty.ttf"},
            {truncated, "truncated.ttf"},
            {text, "not-a-font.ttf"},
            {dir, "a-directory.ttf"},
            {scratchPath("missing.ttf"), "missing.ttf"},
            {badFont("bitmap-only.bdf"), "bitmap-only.bdf"},
            {badFont("huge.ttf"), "huge.ttf"}};
}

}  // namespace

// [SECTION] Fonts, in process

TEST(BadInputFont, EveryBadFileIsOneSentenceNamingIt) {
    for (const auto& [path, name] : badFontFiles()) {
        if (name == "huge.ttf") continue;  // loads; its glyph 'A' is what fails (below)
        auto f = gs::Font::load(path);
        ASSERT_FALSE(f.ok()) << path;
        EXPECT_NE(f.error().find(name), std::string::npos) << f.error();
        EXPECT_EQ(f.error().find('\n'), std::string::npos) << f.error();
        EXPECT_EQ(f.error().back(), '.') << f.error();
    }
    auto bdf = gs::Font::load(badFont("bitmap-only.bdf"));
    ASSERT_FALSE(bdf.ok());
    EXPECT_NE(bdf.error().find("no scalable outlines"), std::string::npos) << bdf.error();
    auto dir = gs::Font::load(scratchPath("a-directory.ttf"));
    EXPECT_NE(dir.error().find("directory"), std::string::npos) << dir.error();
}

TEST(BadInputFont, TinyHandMadeFontLoadsExactly) {
    auto f = gs::Font::load(badFont("tiny.ttf"));
    ASSERT_TRUE(f.ok()) << f.error();
    const gs::Font& font = *f.value();
    EXPECT_EQ(font.glyphCount(), 4);
    auto a = font.glyph(font.glyphIndex('A'));
    ASSERT_TRUE(a.ok()) << a.error();
    ASSERT_EQ(a.value()->outline.contours.size(), 2u);
    // Triangle (0.05, 0)–(0.35, 0.7)–(0.65, 0) less its hole (0.25, 0.15)–(0.45, 0.15)–(0.35, 0.4).
    EXPECT_NEAR(a.value()->outline.signedArea(), 0.5 * 0.6 * 0.7 - 0.5 * 0.2 * 0.25, 1e-12);
    auto o = font.glyph(font.glyphIndex('o'));
    ASSERT_TRUE(o.ok()) << o.error();
    // Four off-curve points only: four quadratics through the implied midpoints.
    EXPECT_EQ(o.value()->outline.curveCount(), 4u);
    EXPECT_GT(o.value()->outline.signedArea(), 0.0);
}

TEST(BadInputFont, DegenerateContoursAreDroppedOrDrawnNeverInvalid) {
    auto f = gs::Font::load(badFont("degenerate.ttf"));
    ASSERT_TRUE(f.ok()) << f.error();
    for (char c : {'A', 'B', 'C'}) {
        auto g = f.value()->glyph(f.value()->glyphIndex(static_cast<char32_t>(c)));
        ASSERT_TRUE(g.ok()) << c << ": " << g.error();
        EXPECT_TRUE(g.value()->outline.validate("test").ok());
        for (const auto& contour : g.value()->outline.contours) EXPECT_FALSE(contour.curves.empty());
    }
    // 'A': the 1-point contour is dropped; box, hairline, collinear and repeated-point ones stay.
    auto a = f.value()->glyph(f.value()->glyphIndex('A'));
    EXPECT_EQ(a.value()->outline.contours.size(), 4u);
    EXPECT_NEAR(std::abs(a.value()->outline.signedArea()), 0.16 + 0.2 * 0.3 + 0.0, 1e-3);
    // 'C' has no contours: an empty outline (a space-like glyph), not an error.
    EXPECT_TRUE(f.value()->glyph(f.value()->glyphIndex('C')).value()->outline.empty());
}

TEST(BadInputFont, GlyphFarOutsideTheEmIsRefusedByName) {
    auto f = gs::Font::load(badFont("huge.ttf"));
    ASSERT_TRUE(f.ok()) << f.error();
    auto a = f.value()->glyph(f.value()->glyphIndex('A'));
    ASSERT_FALSE(a.ok()) << "a glyph of ±1000 em must not reach the generators";
    EXPECT_NE(a.error().find("huge.ttf"), std::string::npos) << a.error();
    EXPECT_NE(a.error().find("em"), std::string::npos) << a.error();
    auto b = f.value()->glyph(f.value()->glyphIndex('B'));
    EXPECT_TRUE(b.ok()) << b.error();
}

// [SECTION] Outlines: Font::synthetic and Outline::validate

namespace {

gs::Glyph glyphOf(const std::string& name, gs::Outline o) { return gs::Glyph{0, name, std::move(o), 0.6}; }

std::vector<gs::Glyph> brokenGlyphs() {
    using gs::Vec2;
    gs::Outline open = gs::test::square(0.1, 0.1, 0.5);
    open.contours[0].curves.back().p2 = Vec2(0.2, 0.3);  // does not return to the start
    gs::Outline emptyContour = gs::test::square(0.1, 0.1, 0.5);
    emptyContour.contours.push_back({});
    gs::Outline nan = gs::test::square(0.1, 0.1, 0.5);
    nan.contours[0].curves[1].p1.x = std::nan("");
    nan.contours[0].curves[1].p1.y = 0.3;
    gs::Outline inf = gs::test::square(0.1, 0.1, 0.5);
    inf.contours[0].curves[2].p2 = Vec2(INFINITY, 0.6);
    inf.contours[0].curves[3].p0 = Vec2(INFINITY, 0.6);
    gs::Outline far = gs::test::square(1e6, 0, 1);
    return {glyphOf("open", open), glyphOf("emptyContour", emptyContour), glyphOf("nan", nan), glyphOf("inf", inf),
            glyphOf("far", far)};
}

}  // namespace

TEST(BadInputOutline, ValidateNamesTheContourAndTheProblem) {
    auto g = brokenGlyphs();
    struct Expect {
        std::string name, text;
    } cases[] = {{"open", "contour 0 is not closed"},
                 {"emptyContour", "contour 1 is empty"},
                 {"nan", "contour 0 has a non-finite point"},
                 {"inf", "non-finite"},
                 {"far", "em"}};
    for (std::size_t i = 0; i < g.size(); ++i) {
        auto v = g[i].outline.validate("X.ttf, glyph '" + g[i].name + "'");
        ASSERT_FALSE(v.ok()) << g[i].name;
        EXPECT_NE(v.error().find("glyph '" + cases[i].name + "'"), std::string::npos) << v.error();
        EXPECT_NE(v.error().find(cases[i].text), std::string::npos) << v.error();
    }
    EXPECT_TRUE(gs::test::square(0, 0, 1).validate("ok").ok());
    EXPECT_TRUE(gs::Outline{}.validate("empty outline (a space)").ok());
}

TEST(BadInputOutline, SyntheticFontRefusesInvalidGlyphsBeforeAnyGenerator) {
    auto glyphs = brokenGlyphs();
    std::vector<uint32_t> cps;
    for (std::size_t i = 0; i < glyphs.size(); ++i) cps.push_back(U'a' + static_cast<uint32_t>(i));
    glyphs.push_back(glyphOf("good", gs::test::square(0.1, 0.1, 0.5)));
    cps.push_back(U'z');
    auto font = gs::Font::synthetic("torture.synthetic", glyphs, cps);
    for (std::size_t i = 0; i + 1 < cps.size(); ++i) {
        auto g = font->glyph(font->glyphIndex(cps[i]));
        EXPECT_FALSE(g.ok()) << "synthetic glyph " << i << " reached the caller unvalidated";
        if (!g.ok()) {
            EXPECT_NE(g.error().find("torture.synthetic"), std::string::npos) << g.error();
        }
    }
    EXPECT_TRUE(font->glyph(font->glyphIndex(U'z')).ok());
    // Every generator entry point takes glyphs through Font::glyph: layout fails with the sentence.
    auto layout = gs::layoutText(*font, U"za", 24, gs::Vec2(8, 30));
    ASSERT_FALSE(layout.ok());
    EXPECT_NE(layout.error().find("glyph 'open'"), std::string::npos) << layout.error();
}

// [SECTION] Generators at the edges of their parameters

TEST(BadInputHybrid, StencilTrianglesStayFiniteAtThetaMax180) {
    // hybrid.theta_max=180 is in the registry's range and asks for every joint that is not smooth.
    // (1) The joints of tiny.ttf's 'o' (four off-curve points: implied on-curve midpoints) are
    // smooth, kinked only by rounding (acos read them as 179.999999°): no corners.
    auto font = gs::Font::load(badFont("tiny.ttf"));
    ASSERT_TRUE(font.ok()) << font.error();
    const gs::Outline& o = font.value()->glyph(font.value()->glyphIndex('o')).value()->outline;
    EXPECT_TRUE(gs::detectCorners(o, 180).empty()) << "rounding-level kinks are not corners";
    // (2) Real near-flat corners: a box whose bottom edge bends down by d at its middle (a kink of
    // about 8d rad; d = 1e-4 … 1e-9 em: 0.05° … 5e-7°) has them at 180; their triangles stay near
    // the corner, not ±inf or 1e13 em (a flat triangle's inradius → 0, its margin scale → ∞).
    gs::HybridSettings hs;
    hs.thetaMaxDeg = 180;
    const double sideEm = hs.sideTexels / hs.sdfRes, marginEm = 0.5 / hs.sdfRes;
    // The bound for a triangle of 170° (the flattest cornerTriangle builds): base vertices move
    // out by margin / sin(2.5°), from at most two legs away.
    const double reachEm = 2 * sideEm + marginEm / std::sin(2.5 * M_PI / 180);
    for (double d : {1e-4, 1e-6, 1e-8, 1e-9}) {
        gs::Outline box;
        box.contours.push_back(gs::test::polygon({{0, 0}, {0.25, -d}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}}));
        auto corners = gs::detectCorners(box, hs.thetaMaxDeg);
        ASSERT_EQ(corners.size(), 5u) << "d = " << d;
        gs::StencilRegions st = gs::buildStencilRegions(corners, hs, 0.5);
        ASSERT_FALSE(st.triangles.empty());
        for (const auto& t : st.triangles)
            for (const gs::Vec2& p : t) {
                ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << "non-finite stencil vertex, d = " << d;
                bool nearCorner = false;
                for (const auto& c : corners) nearCorner = nearCorner || glm::length(p - c.position) <= reachEm;
                EXPECT_TRUE(nearCorner) << "stencil vertex (" << p.x << ", " << p.y << ") is far from every corner";
            }
    }
    // (3) Arms exactly opposite (no kink; cornerTriangle is public): a bounded triangle on the
    // inside of a counter-clockwise contour running +x, i.e. above, holding the corner.
    gs::Corner flat{};
    flat.position = gs::Vec2(0.3, 0.2);
    flat.intoFromPrev = gs::Vec2(1, 0);
    flat.intoFromNext = gs::Vec2(-1, 0);
    flat.angleDeg = 180;
    gs::Triangle t = gs::cornerTriangle(flat, sideEm, marginEm);
    gs::Vec2 centroid = (t[0] + t[1] + t[2]) / 3.0;
    EXPECT_GT(centroid.y, flat.position.y);
    for (const gs::Vec2& p : t) {
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
        EXPECT_LE(glm::length(p - flat.position), reachEm);
    }
    gs::Polygon poly(t.begin(), t.end());
    EXPECT_GT(gs::polygonArea(poly), 0.0);
}

// Every hybrid at theta_max=180 on curve-rich glyphs: as accurate as at the default 170 (the
// Slug regions only grow), finite. Bounds as HybridGpu.EachHybridMatchesTheReference at 48 px.
TEST(BadInputHybrid, EveryHybridIsSaneAtThetaMax180) {
    GS_REQUIRE_GPU();
    auto font = gs::test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    gs::GlyphSet set = gs::protocolGlyphs(*font, "oSeg&");
    ASSERT_EQ(set.glyphs.size(), 5u);
    gs::ReferenceCache refs;
    gs::OffscreenTarget target;
    for (const char* id : {"hybrid-stencil", "hybrid-tiles", "hybrid-combined", "hybrid-error"}) {
        double rmse[2] = {0, 0};
        for (int k = 0; k < 2; ++k) {
            gs::Settings s;
            s.hybrid.thetaMaxDeg = k == 0 ? 170 : 180;
            auto r = gs::createRenderer(id, s);
            ASSERT_TRUE(r.ok()) << id << ": " << r.error();
            auto run = gs::runQuality(*r.value(), font, set, 48, refs, target);
            ASSERT_TRUE(run.ok()) << id << ": " << run.error();
            rmse[k] = run.value().rmse.mean;
            ASSERT_TRUE(std::isfinite(rmse[k])) << id;
            EXPECT_LT(run.value().rmse.max, 5.0) << id << " at theta_max " << s.hybrid.thetaMaxDeg;
        }
        EXPECT_LT(rmse[1], 2.5) << id;
        EXPECT_LT(rmse[1], rmse[0] + 0.25) << id << ": theta_max 180 is worse than 170";
        std::printf("%s 48 px: rmse %.3f at theta_max 170, %.3f at 180\n", id, rmse[0], rmse[1]);
    }
}

// [SECTION] GL failures, in process

TEST(BadInputGl, ShaderThatDoesNotCompileReturnsTheDriverLog) {
    GS_REQUIRE_GPU();
    auto missing = gs::buildProgram("quad.vert", "no-such-shader.frag");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().find("no-such-shader.frag"), std::string::npos) << missing.error();
    // A define that breaks the source: the message names the file and carries Mesa's log.
    auto broken = gs::buildProgram("quad.vert", "sdf.frag", {"BROKEN\nthis is not glsl;"});
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(broken.error().find("does not compile"), std::string::npos) << broken.error();
    EXPECT_NE(broken.error().find("error"), std::string::npos) << "no driver log: " << broken.error();
}

TEST(BadInputGl, TargetPastTheGpuLimitIsAnError) {
    GS_REQUIRE_GPU();
    GLint maxTex = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    gs::OffscreenTarget t;
    auto r = t.resize(maxTex + 1, 16);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find(std::to_string(maxTex + 1)), std::string::npos) << r.error();
    EXPECT_TRUE(t.resize(64, 64).ok());
}

TEST(BadInputGl, DegenerateGlyphsRenderWithEveryMethod) {
    GS_REQUIRE_GPU();
    auto f = gs::Font::load(badFont("degenerate.ttf"));
    ASSERT_TRUE(f.ok()) << f.error();
    std::shared_ptr<const gs::Font> font = f.value();
    gs::Scene scene;
    scene.font = font;
    scene.sizePx = 32;
    double x = 4;
    for (char c : {'A', 'B', 'C'}) {
        scene.glyphs.push_back({font->glyphIndex(static_cast<char32_t>(c)), gs::Vec2(x, 30)});
        x += 36;
    }
    gs::OffscreenTarget target;
    for (const auto& m : gs::methodList()) {
        auto r = gs::createRenderer(m.id, gs::Settings{});
        ASSERT_TRUE(r.ok()) << m.id << ": " << r.error();
        auto built = r.value()->setScene(scene);
        ASSERT_TRUE(built.ok()) << m.id << ": " << built.error();
        gs::RenderRequest req;
        req.width = 120;
        req.height = 40;
        req.transform = gs::imageTransform(120, 40);
        auto rgba = gs::renderRgba(*r.value(), target, req);
        ASSERT_TRUE(rgba.ok()) << m.id << ": " << rgba.error();
        // The 0.4 em box of 'A' is drawn: its centre pixel is dark.
        int cx = 4 + static_cast<int>(0.2 * 32), cy = 30 - static_cast<int>(0.2 * 32);
        EXPECT_LT(rgba.value()[(static_cast<std::size_t>(cy) * 120 + cx) * 4], 64) << m.id;
    }
}

// [SECTION] Parameters, in process

TEST(BadInputSettings, EveryRegistryKeyRefusesOutOfRangeValuesByName) {
    for (const auto& p : gs::paramRegistry()) {
        std::vector<std::string> bad = {"nan", "inf", "-inf", "garbage", "", "1e999", "0x10", " 4"};
        std::vector<std::string> good = {p.defaultValue};
        if (p.kind != gs::ParamKind::Choice) {
            const double lo = p.lo, hi = p.hi;
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.17g", lo - std::max(1e-3 * std::abs(lo), 1e-9));
            bad.push_back(buf);
            std::snprintf(buf, sizeof buf, "%.17g", hi + std::max(1e-3 * std::abs(hi), 1e-9));
            bad.push_back(buf);
            bad.push_back("-1");
            bad.push_back("1e9");
            bad.push_back("-1e9");
        }
        for (const auto& v : bad) {
            gs::Settings s;
            auto r = gs::applySetting(s, p.key + "=" + v);
            EXPECT_FALSE(r.ok()) << p.key << "=" << v << " was accepted";
            if (!r.ok()) {
                EXPECT_NE(r.error().find(p.key), std::string::npos) << r.error();
            }
        }
        for (const auto& v : good) {
            gs::Settings s;
            auto r = gs::applySetting(s, p.key + "=" + v);
            EXPECT_TRUE(r.ok()) << p.key << "=" << v << ": " << r.error();
        }
    }
}

// [SECTION] The lean binary (quality, bench, stability): every build has it

// A glyph that does not load (huge.ttf's 'A') is a bad font for quality too, not a skipped glyph.
TEST(BadInputBench, BadFontFilesExitOneForEveryCommand) {
    std::string json = scratchPath("out.json");
    for (const auto& [path, name] : badFontFiles()) {
        for (const std::string cmd : {"quality --methods sdf --sizes 24 --glyphs AB", "bench --methods sdf --sizes 24 --frames 1 --warmup 0 --repeats 1",
                                      "stability --methods sdf --quick --tests torture"}) {
            if (name == "huge.ttf" && cmd.rfind("quality", 0) != 0) continue;  // only quality draws 'A' alone
            CommandResult r = runBinary("glyphscope-bench", cmd + " --font " + shellQuote(path) + " --json " + json);
            expectError(r, 1, name, cmd + " " + path);
        }
    }
}

TEST(BadInputBench, SizesAndCountsOutOfRangeAreUsageErrors) {
    std::string f = shellQuote(openSans()), json = " --json " + scratchPath("out.json");
    const std::string bench = "glyphscope-bench";
    expectOptionsRefused(bench, "quality --font " + f + " --methods sdf",
                         {"--sizes 0", "--sizes -12", "--sizes nan", "--sizes inf", "--sizes 1e9", "--sizes 24,,48",
                          "--sizes ''", "--face -1", "--face nan"},
                         json);
    expectOptionsRefused(bench, "bench --font " + f + " --methods sdf",
                         {"--sizes 0", "--sizes 1e9", "--sizes nan", "--frames 0", "--frames 1.5", "--warmup -1",
                          "--repeats 0", "--width 0", "--width 1e9", "--height nan"},
                         json);
    expectOptionsRefused(bench, "stability --font " + f + " --methods sdf",
                         {"--sizes 0", "--sizes 1e9", "--sizes -1", "--magnify-em nan", "--target rgb"}, json);
}

TEST(BadInputBench, EverySetKeyOutOfRangeIsAUsageErrorNamingIt) {
    std::string f = shellQuote(openSans()), json = " --json " + scratchPath("out.json");
    for (const auto& p : gs::paramRegistry()) {
        // One process per key (BadInputSettings tries every bad value in process): past the
        // range where there is one, else a word that is no choice.
        for (const std::string v : {p.kind != gs::ParamKind::Choice ? "1e9" : "garbage"}) {
            std::string args = "quality --font " + f + " --methods all --sizes 24 --set " + shellQuote(p.key + "=" + v) + json;
            expectError(runBinary("glyphscope-bench", args), 2, p.key, args);
        }
    }
    // A sweep with one bad value fails before any work.
    expectError(runBinary("glyphscope-bench", "quality --font " + f + " --methods sdf --set sdf.res=32,64,5000" + json), 2,
                "sdf.res", "sweep");
}

TEST(BadInputBench, NoGlContextIsARuntimeErrorForEveryCommand) {
    std::string f = shellQuote(openSans()), json = " --json " + scratchPath("out.json");
    for (const std::string cmd : {"quality --methods sdf --sizes 24 --glyphs A", "bench --methods sdf --sizes 24 --frames 1",
                                  "stability --methods sdf --quick --tests torture"}) {
        CommandResult r = runBinary("glyphscope-bench", cmd + " --font " + f + json, "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
        expectError(r, 1, "OpenGL", cmd);
    }
}

TEST(BadInputBench, FieldAtlasPastTheGpuLimitIsARuntimeError) {
    // tall.ttf's 'I' is 120 em tall: at 140 texels per em its field needs 16,800+ texel rows.
    GS_REQUIRE_GPU();
    GLint maxTex = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    ASSERT_LT(maxTex, 120 * 140) << "this GPU takes the tall field; the case needs a larger one";
    std::string head = "quality --font " + shellQuote(badFont("tall.ttf")) + " --sizes 12 --glyphs I --json " + scratchPath("out.json");
    for (const std::string m : {"sdf --set sdf.res=140", "msdf --set msdf.res=140", "hybrid-stencil --set hybrid.sdf_res=140"}) {
        CommandResult r = runBinary("glyphscope-bench", head + " --methods " + m);
        expectError(r, 1, std::to_string(maxTex), m);
        EXPECT_NE(r.err.find("past this GPU's limit"), std::string::npos) << m << ": " << r.err;
    }
}

TEST(BadInputBench, AtlasPastTheGpuLimitIsARuntimeErrorBeforeRasterizing) {
    // ASCII at 4096 px per em: each bitmap fits 16384, the 94 together (~8e8 texels) do not; the
    // check comes before the atlas rasterizes them (gigabytes of doubles, minutes).
    std::string args = "quality --font " + shellQuote(openSans()) + " --methods atlas --sizes 4096 --json " + scratchPath("out.json");
    expectError(runBinary("glyphscope-bench", args), 1, "atlas", args);
}

TEST(BadInputBench, SlugBandDataPastSixteenBitOffsetsIsARuntimeError) {
    // many-curves.ttf's 'A' (FreeType loads it: 30,001 points) is a comb of 30,000 segments, each
    // spanning the glyph's height: every one of the 16 horizontal bands lists all of them (and
    // their reverse), far past the 65,536 entries 16-bit offsets address. Its 'B' (a box) draws.
    std::string head = "quality --font " + shellQuote(badFont("many-curves.ttf")) + " --sizes 12 --json " + scratchPath("out.json");
    for (const std::string m : {"slug", "hybrid-stencil"}) {
        CommandResult r = runBinary("glyphscope-bench", head + " --glyphs A --methods " + m);
        expectError(r, 1, "many-curves.ttf", m);
        EXPECT_NE(r.err.find("glyph 1"), std::string::npos) << m << ": should name the glyph\n" << r.err;
        EXPECT_NE(r.err.find("65,536"), std::string::npos) << m << ": should name the limit\n" << r.err;
    }
    CommandResult b = runBinary("glyphscope-bench", head + " --glyphs B --methods slug");
    EXPECT_EQ(b.code, 0) << b.err;
}

// [SECTION] The full binary (render, reference, compare): the inspector build

// huge.ttf loads but its 'A' does not: a runtime error (1), not a usage error (2).
TEST(BadInputCli, BadFontFilesExitOneForEveryCommand) {
    std::string png = " --out " + scratchPath("x.png");
    for (const auto& [path, name] : badFontFiles())
        for (const std::string cmd : {"render --method sdf --text A", "reference --text A", "compare --methods sdf --text A"}) {
            CommandResult r = runBinary("glyphscope", cmd + " --font " + shellQuote(path) + png);
            expectError(r, 1, name, cmd + " " + path);
        }
}

TEST(BadInputCli, SizesAndGeometryOutOfRangeAreUsageErrors) {
    std::string f = shellQuote(openSans()), png = " --out " + scratchPath("x.png");
    expectOptionsRefused("glyphscope", "render --font " + f + " --method sdf",
                         {"--size 0", "--size -48", "--size nan", "--size inf", "--size 1e9", "--size 48px", "--width 0",
                          "--width -5", "--height 1e9", "--height nan", "--width 10.5", "--origin 1", "--origin 1,2,3",
                          "--origin nan,0", "--origin 1e9,0", "--rotate nan", "--rotate 1e9", "--rotate abc",
                          "--camera 0,0", "--camera 0,0,0", "--camera 90,0,1", "--camera nan,0,1", "--camera 0,0,1e9",
                          "--fg 12345g", "--bg 0,0,300", "--overlay sparkles", "--face -1"},
                         png);
    expectOptionsRefused("glyphscope", "reference --font " + f,
                         {"--size 0", "--size 1e9", "--samples 0", "--samples nan"}, png);
    expectOptionsRefused("glyphscope", "compare --font " + f + " --methods sdf", {"--size nan", "--size -1"}, png);
}

TEST(BadInputCli, EverySetKeyOutOfRangeIsAUsageErrorNamingIt) {
    std::string f = shellQuote(openSans()), png = " --out " + scratchPath("x.png");
    for (const auto& p : gs::paramRegistry()) {
        const auto users = gs::usersOf(p.key);
        std::string method = users.empty() ? "sdf" : users.front();
        std::string v = p.kind != gs::ParamKind::Choice ? "1e9" : "garbage";
        std::string args = "render --font " + f + " --method " + method + " --set " + shellQuote(p.key + "=" + v);
        expectError(runBinary("glyphscope", args + png), 2, p.key, args);
    }
}

TEST(BadInputCli, MissingCharacterIsNotdefWithOneWarning) {
    std::string out = scratchPath("notdef.png");
    CommandResult r = runBinary("glyphscope", "render --font " + shellQuote(badFont("tiny.ttf")) + " --method slug --text 'AxIxy' --out " + out);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(lineCount(r.err), 2) << r.err;  // 'x' and 'y', each named once
    EXPECT_NE(r.err.find("'x'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out));
}

TEST(BadInputCli, ImageOrAtlasPastTheGpuLimitIsARuntimeErrorNotACrash) {
    std::string f = shellQuote(openSans()), png = " --out " + scratchPath("x.png");
    // The fitted image at 3000 px per em is wider than 16384 px: refused before any work.
    expectError(runBinary("glyphscope", "render --font " + f + " --method sdf --size 3000" + png), 2, "--size", "image");
    // 'W' at 100,000 px per em (the largest --size) in a small image: the atlas method would
    // rasterize a 100,000-pixel-square bitmap (80 GB of doubles) before it checks the GPU limit.
    CommandResult atlas = runBinary("glyphscope", "render --font " + f + " --method atlas --size 100000 --width 64 --height 64 --text W" + png);
    expectError(atlas, 1, "atlas", "atlas past the limit");
    EXPECT_NE(atlas.err.find("glyph 'W'"), std::string::npos) << atlas.err;
    // Each bitmap within the side limit, all together past what one texture holds.
    CommandResult area = runBinary("glyphscope", "render --font " + f + " --method atlas --size 20000 --width 64 --height 64 --text Hamburg" + png);
    expectError(area, 1, "atlas", "atlas area past the limit");
    // tall.ttf's 'I' (120 em) at 140 texels per em: its field is taller than the GPU's limit.
    std::string tall = shellQuote(badFont("tall.ttf"));
    expectError(runBinary("glyphscope", "render --font " + tall + " --method sdf --set sdf.res=140 --width 64 --height 64 --text I" + png),
                1, "16384", "sdf field past the limit");
}

TEST(BadInputCli, NoGlContextIsARuntimeErrorForEveryCommand) {
    std::string f = shellQuote(openSans()), png = " --out " + scratchPath("x.png");
    for (const std::string cmd : {"render --method sdf", "compare --methods sdf"}) {
        CommandResult r = runBinary("glyphscope", cmd + " --font " + f + png, "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
        expectError(r, 1, "OpenGL", cmd);
    }
}

// [SECTION] Shaping and variations (issue 16)

namespace {

std::string variableFont() { return gs::test::fontPath("GlyphscopeStrokes-VF.ttf"); }

// Shaping options and variation settings that every command refuses, each with what its one
// line must name; `font` is the file they are given with.
struct TextCase {
    std::string options, mention, font;
};
std::vector<TextCase> badTextOptions() {
    std::string vf = variableFont(), os = openSans();
    return {
        {"--features 'kern=0,smpc'", "'smpc'", os},       // not in the OpenType feature registry
        {"--features 'kern=='", "'kern=='", os},          // not HarfBuzz syntax
        {"--script Xyzw", "Xyzw", os},                    // no such ISO 15924 script
        {"--language 'not a tag'", "--language", os},
        {"--direction ttb", "ttb", os},                   // vertical text is not supported
        {"--direction sideways", "sideways", os},
        {"--variations wght=700", "OpenSans-Regular.ttf", os},  // a font without axes
        {"--variations opsz=12", "'opsz'", vf},                 // an axis the font lacks
        {"--variations wght=950", "wght=950", vf},              // out of the axis's range
        {"--variations wght=50,wdth=80", "wght=50", vf},
        {"--variations wght=bold", "'bold'", vf},
        {"--variations wght", "'wght'", vf},
    };
}

}  // namespace

TEST(BadInputBench, ShapingAndVariationsAreUsageErrorsNamingThem) {
    std::string json = " --json " + scratchPath("out.json");
    for (const auto& c : badTextOptions()) {
        std::string f = " --font " + shellQuote(c.font) + " --methods sdf --sizes 24 ";
        for (const std::string& cmd : {"bench" + f + "--frames 1 --warmup 0 --repeats 1", "stability" + f + "--quick --tests shimmer"}) {
            std::string args = cmd + " " + c.options + json;
            expectError(runBinary("glyphscope-bench", args), 2, c.mention, args);
        }
    }
    // quality lays out no text (one glyph per character), but takes --variations like every command with --font.
    for (const auto& c : badTextOptions()) {
        if (c.options.rfind("--variations", 0) != 0) continue;
        std::string args = "quality --font " + shellQuote(c.font) + " --methods sdf --sizes 24 " + c.options + json;
        expectError(runBinary("glyphscope-bench", args), 2, c.mention, args);
    }
    expectError(runBinary("glyphscope-bench", "quality --font " + shellQuote(openSans()) + " --methods sdf --features smcp" + json), 2,
                "--features", "quality has no layout");
}

TEST(BadInputCli, ShapingAndVariationsAreUsageErrorsNamingThem) {
    std::string png = " --out " + scratchPath("x.png");
    for (const auto& c : badTextOptions())
        for (const std::string cmd : {"render --method sdf", "reference", "compare --methods sdf"}) {
            std::string args = cmd + " --font " + shellQuote(c.font) + " " + c.options + png;
            expectError(runBinary("glyphscope", args), 2, c.mention, args);
        }
}

TEST(BadInputCli, AFeatureTheFontLacksIsAWarningNotAnError) {
    // smcp is registered but Open Sans has no small capitals: drawn, with one warning naming it.
    CommandResult r = runBinary("glyphscope", "render --font " + shellQuote(openSans()) + " --method sdf --text Hamburg --features smcp --out " +
                                   scratchPath("smcp.png"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("'smcp'"), std::string::npos) << r.err;
}
