// The command-line contract of docs/cli.md: exit codes, one-line errors, JSON shape, .notdef.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_test_helpers.h"
#include "test_helpers.h"

namespace {

using gs::test::CommandResult;
using gs::test::lineCount;
using gs::test::runBinary;
using gs::test::scratchPath;

std::string font(const std::string& name) { return gs::test::fontPath(name); }

// The report of `glyphscope-bench quality` with `args`, written to the scratch file `name`; null,
// and the test failed, where the command failed.
nlohmann::json quality(const std::string& args, const std::string& name) {
    const std::string out = scratchPath(name);
    CommandResult r = runBinary("glyphscope-bench", "quality " + args + " --json " + out);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.code == 0 ? gs::test::loadJson(out) : nlohmann::json();
}

}  // namespace

TEST(Cli, BadFontFilesAreRuntimeErrorsOnOneLine) {
    std::string truncated = scratchPath("truncated.ttf");
    {
        std::ifstream in(font("OpenSans-Regular.ttf"), std::ios::binary);
        std::vector<char> bytes(4000);
        in.read(bytes.data(), bytes.size());
        std::ofstream(truncated, std::ios::binary).write(bytes.data(), bytes.size());
    }
    std::string notFont = scratchPath("not-a-font.ttf");
    std::ofstream(notFont) << "hello, this is not a font\n";
    for (const std::string& path : {truncated, notFont, scratchPath(""), scratchPath("missing.ttf")}) {
        CommandResult r = runBinary("glyphscope", "render --font " + path + " --method sdf --out " + scratchPath("x.png"));
        EXPECT_EQ(r.code, 1) << path << ": " << r.err;
        EXPECT_EQ(lineCount(r.err), 1) << r.err;
        EXPECT_NE(r.err.find("glyphscope: "), std::string::npos);
        std::string name = std::filesystem::path(path).filename().string();
        if (!name.empty()) {
            EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
        }
    }
}

TEST(Cli, UsageErrorsExitTwoAndNameTheParameter) {
    std::string f = font("OpenSans-Regular.ttf");
    struct Case {
        std::string args, mention;
    } cases[] = {
        {"render --font " + f + " --method sdf --set sdf.nope=3 --out x.png", "sdf.nope"},
        {"render --font " + f + " --method sdf --set sdf.res=2 --out x.png", "sdf.res"},
        {"render --font " + f + " --method sdf --set sdf.spread=nan --out x.png", "sdf.spread"},
        {"render --font " + f + " --method atlas --set sdf.res=32 --out x.png", "sdf.res"},
        {"render --font " + f + " --method sdf --size -4 --out x.png", "--size"},
        {"render --font " + f + " --method sdf --size 0 --out x.png", "--size"},
        {"render --font " + f + " --method nosuch --out x.png", "nosuch"},
        // An unknown method names the option typed: --method, not --methods.
        {"render --font " + f + " --method slugg --out x.png", "glyphscope: --method: unknown method 'slugg' (known: atlas,"},
        {"render --font " + f + " --method all --out x.png", "glyphscope: --method: unknown method 'all'"},
        {"compare --font " + f + " --methods sdf,slugg --out x.png", "glyphscope: --methods: unknown method 'slugg'"},
        {"render --font " + f + " --method sdf --text '' --out x.png", "--text"},
        {"quality --font " + f + " --methods sdf --sizes 12,abc --json x.json", "--sizes"},
        {"quality --font " + f + " --methods slug --set font.cubic_tolerance_em=0.001,0.0001 --json x.json",
         "font.cubic_tolerance_em"},
        {"render --font " + f + " --method sdf --bogus 1 --out x.png", "--bogus"},
        {"frobnicate", "frobnicate"},
    };
    for (const auto& c : cases) {
        CommandResult r = runBinary("glyphscope", c.args);
        EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
        EXPECT_EQ(lineCount(r.err), 1) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.mention), std::string::npos) << c.args << ": " << r.err;
    }
}

TEST(Cli, MissingCharacterIsNotdefWithOneWarning) {
    std::string out = scratchPath("notdef.png");
    CommandResult r = runBinary("glyphscope", "render --font " + font("EBGaramond-Initials.ttf") + " --method sdf --text 'AzzD' --out " + out);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;  // 'z' named once, though it appears twice
    EXPECT_NE(r.err.find("'z'"), std::string::npos) << r.err;
    EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(Cli, NoContextIsARuntimeError) {
    // No EGL vendor library: the context cannot be made; a clear line and exit 1.
    CommandResult r = runBinary("glyphscope", "render --font " + font("OpenSans-Regular.ttf") + " --method sdf --out " + scratchPath("x.png"),
                "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("OpenGL"), std::string::npos) << r.err;
}

TEST(Cli, QualityJsonHasTheDesignShape) {
    auto j = quality("--font " + font("OpenSans-Regular.ttf") + " --methods atlas,sdf --sizes 24 --glyphs ab --set sdf.res=32,64",
                     "q.json");
    ASSERT_TRUE(j.is_object());
    for (const char* k : {"kind", "tool_version", "command", "date", "font", "face", "device", "results"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["kind"], "quality");
    EXPECT_EQ(j["font"], "OpenSans-Regular.ttf");
    for (const char* k : {"vendor", "renderer", "version"}) EXPECT_TRUE(j["device"].contains(k));
    ASSERT_EQ(j["results"].size(), 3u);  // atlas + the sdf.res sweep
    for (const auto& res : j["results"]) {
        for (const char* k : {"method", "label", "params", "size_px", "glyph_count", "build_ms", "gpu_bytes", "rmse_mean",
                              "rmse_var", "rmse_max", "per_glyph", "skipped"})
            EXPECT_TRUE(res.contains(k)) << k;
        EXPECT_EQ(res["glyph_count"], 2);
        EXPECT_EQ(res["per_glyph"].size(), 2u);
        EXPECT_TRUE(res["per_glyph"][0].contains("codepoint"));
        // A quadratic font: its curves are drawn as they are.
        EXPECT_EQ(res["cubics"], 0);
        EXPECT_EQ(res["cubic_error_em"], 0.0);
        EXPECT_GT(res["curves"].get<int>(), 10);
    }
    EXPECT_EQ(j["results"][1]["params"]["sdf.res"], 32);
    EXPECT_EQ(j["results"][2]["params"]["sdf.res"], 64);
    EXPECT_EQ(j["results"][1]["label"], "SDF (32 × 32)");
    // A coarser field is worse.
    EXPECT_GT(j["results"][1]["rmse_mean"].get<double>(), j["results"][2]["rmse_mean"].get<double>());
}

TEST(Cli, QualityJsonGivesTheCubicApproximationOfACffFont) {
    auto j = quality("--font " + font("LinLibertine_R.otf") +
                         " --methods sdf --sizes 24,400 --glyphs SQ --set font.cubic_tolerance_em=0.002",
                     "q-cff.json");
    ASSERT_TRUE(j.is_object());
    ASSERT_EQ(j["results"].size(), 2u);
    for (const auto& res : j["results"]) {
        double size = res["size_px"].get<double>(), em = res["cubic_error_em"].get<double>();
        EXPECT_GT(em, 0.5 * 0.002);
        EXPECT_LE(em, 0.002);
        EXPECT_NEAR(res["cubic_error_px"].get<double>(), em * size, 1e-9);
        EXPECT_GT(res["cubics"].get<int>(), 10);
        EXPECT_GE(res["curves"].get<int>(), res["cubics"].get<int>());
        EXPECT_TRUE(res["cubic_error_glyph"] == "S" || res["cubic_error_glyph"] == "Q") << res["cubic_error_glyph"];
        int curves = 0;
        double worst = 0;
        for (const auto& g : res["per_glyph"]) {
            curves += g["curves"].get<int>();
            worst = std::max(worst, g["cubic_error_em"].get<double>());
            EXPECT_NEAR(g["cubic_error_px"].get<double>(), g["cubic_error_em"].get<double>() * size, 1e-9);
        }
        EXPECT_EQ(res["curves"].get<int>(), curves);
        EXPECT_EQ(worst, em);
    }
}

TEST(Cli, ImageFilesNeedTheImageModuleBesideTheExecutable) {
    // glyphscope opens glyphscope-imageio.so from its own directory on the first image write:
    // a copy of the executable alone still runs every command but says why it writes no PNG.
    std::string dir = scratchPath("lonely");
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(std::string(GS_BINARY_DIR) + "/glyphscope", dir + "/glyphscope",
                               std::filesystem::copy_options::overwrite_existing);
    std::string out = scratchPath("lonely.png");
    std::string args = " reference --font " + font("OpenSans-Regular.ttf") + " --text A --size 12 --out " + out;
    int code = gs::test::runLine(dir + "/glyphscope" + args + " 2>" + scratchPath("lonely.txt"));
    std::string err = gs::test::readFile(scratchPath("lonely.txt"));
    EXPECT_EQ(code, 1) << err;
    EXPECT_EQ(lineCount(err), 1) << err;
    EXPECT_NE(err.find("glyphscope-imageio.so"), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_EQ(std::system((dir + "/glyphscope --help >/dev/null").c_str()), 0);
    // Beside its module the same command writes the image.
    CommandResult r = runBinary("glyphscope", args);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(Cli, HelpVersionAndMethods) {
    EXPECT_EQ(runBinary("glyphscope", "--version").code, 0);
    CommandResult h = runBinary("glyphscope", "--help");
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.out.find("quality"), std::string::npos);
    CommandResult m = runBinary("glyphscope-bench", "methods --json");
    ASSERT_EQ(m.code, 0);
    auto j = nlohmann::json::parse(m.out);
    EXPECT_GE(j["methods"].size(), 2u);
    bool hasRes = false;
    for (const auto& p : j["params"]) {
        hasRes = hasRes || p["key"] == "sdf.res";
        // The typed fields: an interval with its kind, or the choices; the default inside them.
        ASSERT_TRUE(p.contains("kind")) << p["key"];
        std::string kind = p["kind"], def = p["default"];
        if (kind == "choice") {
            auto choices = p["choices"].get<std::vector<std::string>>();
            EXPECT_NE(std::find(choices.begin(), choices.end(), def), choices.end()) << p["key"];
        } else if (def != "auto") {
            double d = std::stod(def);
            EXPECT_GE(d, p["lo"].get<double>()) << p["key"];
            EXPECT_LE(d, p["hi"].get<double>()) << p["key"];
            EXPECT_EQ(p["auto"].get<bool>(), kind.find("-or-auto") != std::string::npos) << p["key"];
        }
        if (p["key"] == "sdf.res") {
            EXPECT_EQ(kind, "integer");
            EXPECT_EQ(p["lo"], 4);
            EXPECT_EQ(p["hi"], 1024);
            EXPECT_EQ(p["range"], "4–1024");
        }
    }
    EXPECT_TRUE(hasRes);
}
