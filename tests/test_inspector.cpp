// End-to-end tests of the inspector window (app/inspector/, ui/): the built binary is
// started under the X server CTest runs in (test.sh: xvfb-run), saves a screenshot and a
// JSON of its state, and the view is checked against `glyphscope render` of the command the
// inspector itself reports ("copy as command"). UI changes are driven through --ui-script,
// which sets ImGui's mouse and keyboard input each frame. Without DISPLAY these tests skip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_test_helpers.h"
#include "method_table.h"
#include "png_test_helpers.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Bounds of "the same picture": the view and `render` draw with the same renderer and GL
// state on the same Mesa rasterizer (GLX window vs EGL surfaceless), so only float rounding
// of the zoomed transform can differ.
constexpr double kMaxRmseGrey = 0.5;
constexpr int kMaxPixelDiff = 16;

using gs::test::loadJson;
using gs::test::PngImage;
using gs::test::runAll;
using gs::test::runLine;

PngImage loadPng(const std::string& path) { return gs::test::loadPng(path, 3); }

class InspectorWindow : public gs::test::GlyphscopeFolderTest {
protected:
    InspectorWindow() : GlyphscopeFolderTest("gs_inspector_") {}
    void SetUp() override {
        const char* d = std::getenv("DISPLAY");
        if (!d || !*d) GTEST_SKIP() << "no DISPLAY: the inspector window tests need an X server (test.sh runs ctest under xvfb-run).";
        GlyphscopeFolderTest::SetUp();
        if (IsSkipped()) return;
        fs::create_directories(dir_ / "config");
    }

    /// The shell line that runs the inspector with this test's config directory, output in `logName`.
    std::string inspectorLine(const std::string& args, const std::string& logName = "log.txt") const {
        return "XDG_CONFIG_HOME=" + path("config") + " " + std::string(GS_BINARY_DIR) + "/glyphscope " + args + " > " +
               path(logName) + " 2>&1";
    }
    /// Runs the inspector; the exit status.
    int inspector(const std::string& args) const { return runLine(inspectorLine(args)); }
    std::string log(const std::string& name = "log.txt") const { return gs::test::readFile(path(name)); }

    /// The shell line of a `glyphscope render` command as the inspector printed it, writing `out`.
    std::string renderLine(std::string line, const std::string& out) const {
        const std::string head = "glyphscope render", tail = "--out view.png";
        EXPECT_EQ(line.rfind(head, 0), 0u) << line;
        auto at = line.rfind(tail);
        EXPECT_NE(at, std::string::npos) << line;
        return std::string(GS_BINARY_DIR) + "/glyphscope render" + line.substr(head.size(), at - head.size()) +
               "--out " + out + " > " + out + ".log 2>&1";
    }
    int render(const std::string& line, const std::string& out) const { return runLine(renderLine(line, out)); }
};

// The window's pane `pane` against `render` of its command: RMSE and worst channel difference.
void expectPaneMatchesRender(const PngImage& window, const json& pane, const std::string& out, int renderRc) {
    ASSERT_EQ(renderRc, 0) << pane["render_command"];
    PngImage ref = loadPng(out);
    int x0 = pane["rect"]["x"], y0 = pane["rect"]["y"], w = pane["rect"]["width"], h = pane["rect"]["height"];
    ASSERT_EQ(ref.width, w);
    ASSERT_EQ(ref.height, h);
    double sum = 0;
    int worst = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k) {
                int d = std::abs(window.at(x0 + x, y0 + y)[k] - ref.at(x, y)[k]);
                sum += d * d;
                worst = std::max(worst, d);
            }
    double rmse = std::sqrt(sum / (3.0 * w * h));
    EXPECT_LE(rmse, kMaxRmseGrey) << pane["method"] << ": view vs render RMSE";
    EXPECT_LE(worst, kMaxPixelDiff) << pane["method"] << ": view vs render worst pixel";
}

// The side panel is drawn: ImGui's dark window background with light text on it.
void expectPanelDrawn(const PngImage& window, int panelWidth) {
    int background = 0, text = 0;
    for (int y = 0; y < window.height; ++y)
        for (int x = 0; x < panelWidth; ++x) {
            const uint8_t* p = window.at(x, y);
            if (p[0] < 40 && p[1] < 40 && p[2] < 40) ++background;
            if (p[0] > 200 && p[1] > 200 && p[2] > 200) ++text;
        }
    int area = panelWidth * window.height;
    EXPECT_GT(background, area / 5) << "the side panel's background is missing";
    EXPECT_GT(text, 300) << "the side panel has no text";
}

int countPixels(const PngImage& img, const json& pane, const std::function<bool(const uint8_t*)>& pred) {
    int x0 = pane["rect"]["x"], y0 = pane["rect"]["y"], w = pane["rect"]["width"], h = pane["rect"]["height"];
    int n = 0;
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) n += pred(img.at(x, y)) ? 1 : 0;
    return n;
}

// Tall enough that every panel widget a script clicks is on screen.
const char* kWindow = "--reset --no-save --window 1000x900 --panel-width 380";

TEST_F(InspectorWindow, EveryMethodOpensMatchesRenderAndShowsItsDebugViews) {
    // Per method: a plain shot, then each renderer debug view through its radio button
    // (a view the renderer lacks is disabled, so its click changes nothing).
    const char* views[] = {"regions", "cost", "bands"};
    std::vector<std::string> lines;
    for (const auto& m : gs::methodList()) {
        std::string p = path(m.id);
        std::string script = "shot " + p + "_plain.png";
        for (const char* v : views)
            script += std::string("; click overlay.debug=") + v + "; wait 2; shot " + p + "_" + v + ".png";
        lines.push_back(inspectorLine(std::string(kWindow) + " --method " + m.id + " --ui-script '" + script +
                                          "; click overlay.debug=none' --screenshot " + p + "_end.png --frames 2",
                                      m.id + ".log"));
    }
    std::vector<int> rcs = runAll(lines);
    // What to check against `render`: the plain view and each debug view the renderer has.
    struct Check {
        std::string method, shot, view;
        json pane;
    };
    std::vector<Check> checks;
    std::vector<std::string> renders;
    for (std::size_t i = 0; i < gs::methodList().size(); ++i) {
        const std::string& id = gs::methodList()[i].id;
        SCOPED_TRACE(id);
        ASSERT_EQ(rcs[i], 0) << log(id + ".log");
        std::string plain = path(id + "_plain.png");
        json j = loadJson(plain + ".json");
        ASSERT_TRUE(j.is_object());
        const json& pane = j["panes_status"][0];
        EXPECT_EQ(pane["built_method"], id);
        EXPECT_EQ(pane["error"], "");
        EXPECT_GE(pane["builds"].get<int>(), 1);
        EXPECT_GT(pane["glyph_count"].get<int>(), 10);
        EXPECT_GT(pane["gpu_bytes"].get<long>(), 0);
        PngImage window = loadPng(plain);
        ASSERT_EQ(window.width, 1000);
        expectPanelDrawn(window, j["panel"]["width"]);
        EXPECT_GT(countPixels(window, pane, [](const uint8_t* p) { return p[0] < 100; }), 2000) << "the text is drawn";
        checks.push_back({id, plain, "", pane});
        for (const auto& v : pane["supports"]) {
            std::string shot = path(id + "_" + v.get<std::string>() + ".png");
            json dj = loadJson(shot + ".json");
            EXPECT_TRUE(dj["overlays"].value(v.get<std::string>(), false)) << v << ": the radio button switched the view";
            checks.push_back({id, shot, v, dj["panes_status"][0]});
        }
    }
    for (const auto& c : checks) renders.push_back(renderLine(c.pane["render_command"], c.shot + ".render.png"));
    std::vector<int> renderRcs = runAll(renders);
    for (std::size_t i = 0; i < checks.size(); ++i) {
        const Check& c = checks[i];
        SCOPED_TRACE(c.method + " " + c.view);
        PngImage img = loadPng(c.shot);
        if (!c.view.empty()) {
            int coloured = countPixels(img, c.pane, [](const uint8_t* p) {
                return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60;
            });
            EXPECT_GT(coloured, 500) << "a debug view colours the text";
        }
        expectPaneMatchesRender(img, c.pane, c.shot + ".render.png", renderRcs[i]);
    }
}

TEST_F(InspectorWindow, ZoomPanColoursAndCameraReproduceWithTheCommand) {
    struct Case {
        const char* args;
    } cases[] = {
        {"--method sdf --zoom 3.7 --pan -130.25,-40.5 --rotate 12 --fg 203040 --bg f0e8d0 --overlay points"},
        {"--method atlas --zoom 2.5 --pan -40,-20"},  // atlas.px=auto: the command pins the raster size
        {"--method sdf --camera 30,-40,1.4 --size 64 --overlay error"},
    };
    std::vector<std::string> lines, renders;
    for (std::size_t i = 0; i < std::size(cases); ++i)
        lines.push_back(inspectorLine(std::string(kWindow) + " " + cases[i].args + " --screenshot " +
                                          path("case" + std::to_string(i) + ".png"),
                                      "case" + std::to_string(i) + ".log"));
    std::vector<int> rcs = runAll(lines);
    std::vector<json> panes;
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        ASSERT_EQ(rcs[i], 0) << cases[i].args << "\n" << log("case" + std::to_string(i) + ".log");
        json j = loadJson(path("case" + std::to_string(i) + ".png.json"));
        panes.push_back(j["panes_status"][0]);
        renders.push_back(renderLine(panes.back()["render_command"], path("case" + std::to_string(i) + "_render.png")));
    }
    std::vector<int> renderRcs = runAll(renders);
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        SCOPED_TRACE(cases[i].args);
        expectPaneMatchesRender(loadPng(path("case" + std::to_string(i) + ".png")), panes[i],
                                path("case" + std::to_string(i) + "_render.png"), renderRcs[i]);
    }
}

// Builds run off the UI thread, so each change waits with `idle` until it is drawn.
TEST_F(InspectorWindow, ScriptChangesMethodAndParametersAndRebuilds) {
    std::string shot = path("after.png");
    std::string script =
        "wait 2; click method; click method=sdf; idle; wait 2; shot " + path("sdf.png") +
        "; click param.0.sdf.step; click param.0.sdf.step=smooth; idle; wait 2; "
        "ctrlclick param.0.sdf.res; key backspace; type 24; key enter; idle; wait 2; "
        "wheel view:300,60 2; wait 40; drag view:300,200 -50,-20; wait 2; "
        "key f12; wait 1; click copycommand; wait 1";
    fs::create_directories(path("shots"));
    ASSERT_EQ(inspector(std::string(kWindow) + " --method atlas --shots-dir " + path("shots") + " --ui-script '" + script +
                        "' --screenshot " + shot),
              0)
        << log();
    json before = loadJson(path("sdf.png") + ".json");
    json after = loadJson(shot + ".json");
    ASSERT_TRUE(after.is_object()) << log();
    EXPECT_EQ(before["panes_status"][0]["built_method"], "sdf");
    EXPECT_EQ(after["panes"][0]["method"], "sdf");
    EXPECT_EQ(after["panes"][0]["params"]["sdf.step"], "smooth");
    EXPECT_EQ(after["panes"][0]["params"]["sdf.res"], "24");
    // atlas, then sdf, then smooth, then res 24: each change rebuilt the renderer.
    EXPECT_GE(after["panes_status"][0]["builds"].get<int>(), 4);
    EXPECT_GT(after["panes_status"][0]["builds"].get<int>(), before["panes_status"][0]["builds"].get<int>());
    // Two wheel notches zoom 1.25² about the cursor (smoothly, so after some frames); a drag pans.
    const json& view = after["view"];
    EXPECT_NEAR(view["zoom"].get<double>(), 1.5625, 1e-3);
    EXPECT_NEAR(view["pan"][0].get<double>(), 300 * (1 - 1.5625) - 50, 0.05);
    EXPECT_NEAR(view["pan"][1].get<double>(), 60 * (1 - 1.5625) - 20, 0.05);
    // F12 saved the view (the pane alone) with a JSON of every setting; the button copied the command.
    std::string saved = after["last_screenshot"];
    EXPECT_EQ(fs::path(saved).parent_path(), fs::path(path("shots")));
    PngImage savedView = loadPng(saved);
    EXPECT_EQ(savedView.width, after["panes_status"][0]["rect"]["width"].get<int>());
    json savedJson = loadJson(fs::path(saved).replace_extension(".json").string());
    EXPECT_EQ(savedJson["panes"][0]["params"]["sdf.res"], "24");
    EXPECT_EQ(savedJson["image"], "view");
    EXPECT_EQ(after["message"].get<std::string>().rfind("copied: glyphscope render", 0), 0u) << after["message"];
    // The rebuilt view is what `render` draws for the new state.
    const json& pane = after["panes_status"][0];
    EXPECT_NE(pane["render_command"].get<std::string>().find("--set sdf.res=24"), std::string::npos);
    std::string out = path("after_render.png");
    expectPaneMatchesRender(loadPng(shot), pane, out, render(pane["render_command"], out));
}

TEST_F(InspectorWindow, OverlaysPutTheirPixelsOnTheView) {
    // Each overlay is switched on through its checkbox; its colours appear only with it.
    std::string s = "wait 2; shot " + path("plain.png") + "; click overlay.error; wait 2; shot " + path("error.png") +
                    "; click overlay.error; click overlay.points; wait 2; shot " + path("points.png") +
                    "; click overlay.points; click overlay.corners; wait 2; shot " + path("corners.png") +
                    "; click overlay.corners; click overlay.wireframe; wait 2; shot " + path("wire.png") +
                    "; click overlay.wireframe; click overlay.field; wait 2; shot " + path("field.png") +
                    "; click overlay.field; wait 2";
    ASSERT_EQ(inspector(std::string(kWindow) + " --method sdf --size 64 --ui-script '" + s + "' --screenshot " +
                        path("end.png")),
              0)
        << log();
    json j = loadJson(path("plain.png") + ".json");
    const json& pane = j["panes_status"][0];
    auto red = [](const uint8_t* p) { return p[0] > 180 && p[1] < 120 && p[2] < 120; };
    auto blue = [](const uint8_t* p) { return p[2] > 180 && p[0] < 120 && p[1] < 120; };
    auto green = [](const uint8_t* p) { return p[0] == 20 && p[1] == 160 && p[2] == 40; };
    auto cyan = [](const uint8_t* p) { return p[0] == 0 && p[1] == 190 && p[2] == 230; };
    // Field texels: the grey of "just outside" (encoded distance between 1 and 3 texels out).
    auto fieldGrey = [](const uint8_t* p) { return p[0] == p[1] && p[1] == p[2] && p[0] > 40 && p[0] < 110; };
    PngImage plain = loadPng(path("plain.png"));
    EXPECT_EQ(countPixels(plain, pane, red) + countPixels(plain, pane, blue), 0);
    EXPECT_EQ(countPixels(plain, pane, green), 0);
    EXPECT_EQ(countPixels(plain, pane, cyan), 0);
    int plainGrey = countPixels(plain, pane, fieldGrey);
    PngImage error = loadPng(path("error.png"));
    EXPECT_GT(countPixels(error, pane, red) + countPixels(error, pane, blue), 20) << "error overlay";
    json je = loadJson(path("error.png") + ".json");
    EXPECT_GT(je["panes_status"][0]["error_rmse"].get<double>(), 0.0);
    EXPECT_GT(countPixels(loadPng(path("points.png")), pane, green), 200) << "on-curve points";
    auto orange = [](const uint8_t* p) { return p[0] == 255 && p[1] == 140 && p[2] == 0; };
    EXPECT_EQ(countPixels(plain, pane, orange), 0);
    EXPECT_GT(countPixels(loadPng(path("corners.png")), pane, orange), 300) << "corners";
    EXPECT_GT(countPixels(loadPng(path("wire.png")), pane, cyan), 500) << "wireframe";
    EXPECT_GT(countPixels(loadPng(path("field.png")), pane, fieldGrey), plainGrey + 2000) << "field texels";
    json end = loadJson(path("end.png") + ".json");
    EXPECT_FALSE(end["overlays"]["field"].get<bool>());
}

TEST_F(InspectorWindow, ComparePanesEachMatchTheirOwnCommand) {
    std::vector<std::string> methods;
    for (const auto& m : gs::methodList()) methods.push_back(m.id);
    while (methods.size() < 4) methods.push_back(methods.front());
    std::string list = methods[0] + "," + methods[1] + "," + methods[2] + "," + methods[3];
    std::string shot = path("compare.png");
    ASSERT_EQ(inspector("--reset --no-save --window 1200x600 --compare " + list + " --set 2:font.cubic_tolerance_em=0.002 --screenshot " + shot), 0)
        << log();
    json j = loadJson(shot + ".json");
    ASSERT_EQ(j["panes_status"].size(), 4u);
    PngImage window = loadPng(shot);
    std::vector<std::string> renders;
    for (int i = 0; i < 4; ++i)
        renders.push_back(renderLine(j["panes_status"][i]["render_command"], path("pane" + std::to_string(i) + ".png")));
    std::vector<int> rcs = runAll(renders);
    for (int i = 0; i < 4; ++i) {
        const json& pane = j["panes_status"][i];
        SCOPED_TRACE(pane["method"].get<std::string>());
        EXPECT_EQ(pane["built_method"], methods[static_cast<std::size_t>(i)]);
        // One locked camera: every pane has the same size and the same transform.
        EXPECT_EQ(pane["rect"]["width"], j["panes_status"][0]["rect"]["width"]);
        ASSERT_EQ(rcs[static_cast<std::size_t>(i)], 0);
        PngImage ref = loadPng(path("pane" + std::to_string(i) + ".png"));
        // Pane labels sit in the top-left corner and the active pane has a border: compare inside.
        double sum = 0;
        int x0 = pane["rect"]["x"], y0 = pane["rect"]["y"], w = pane["rect"]["width"], h = pane["rect"]["height"];
        for (int y = 24; y < h - 2; ++y)
            for (int x = 2; x < w - 2; ++x)
                for (int k = 0; k < 3; ++k) {
                    double d = window.at(x0 + x, y0 + y)[k] - ref.at(x, y)[k];
                    sum += d * d;
                }
        EXPECT_LE(std::sqrt(sum / (3.0 * (w - 4) * (h - 26))), kMaxRmseGrey);
    }
    EXPECT_EQ(j["panes"][1]["params"]["font.cubic_tolerance_em"], "0.002");
    EXPECT_EQ(j["panes"][0]["params"]["font.cubic_tolerance_em"], "auto");
}

// Window px of the pane `pane` of `img` against those of `other`, rows [0, rows): RMSE.
double paneRmse(const PngImage& img, const PngImage& other, const json& pane, int rows) {
    int x0 = pane["rect"]["x"], y0 = pane["rect"]["y"], w = pane["rect"]["width"];
    double sum = 0;
    for (int y = y0; y < y0 + rows; ++y)
        for (int x = x0; x < x0 + w; ++x)
            for (int k = 0; k < 3; ++k) {
                double d = img.at(x, y)[k] - other.at(x, y)[k];
                sum += d * d;
            }
    return std::sqrt(sum / (3.0 * w * rows));
}

TEST_F(InspectorWindow, SlowBuildRunsOffTheUiThreadAndItsResultAppearsAfter) {
    // hybrid.sdf_res=256 makes hybrid-error measure its SDF error on 16× the texels: a build of
    // about a second here, hundreds of frames. The window keeps drawing the last state meanwhile.
    std::string before = path("before.png"), during = path("during.png"), end = path("end.png");
    std::string script = "wait 2; idle; shot " + before +
                         "; ctrlclick param.0.hybrid.sdf_res; key ctrl+a; type 256; key enter; wait 3; shot " + during +
                         "; idle; wait 2";
    ASSERT_EQ(inspector(std::string(kWindow) + " --method hybrid-error --ui-script '" + script + "' --screenshot " + end),
              0)
        << log();
    json b = loadJson(before + ".json"), d = loadJson(during + ".json"), e = loadJson(end + ".json");
    ASSERT_TRUE(b.is_object() && d.is_object() && e.is_object()) << log();
    const json &pb = b["panes_status"][0], &pd = d["panes_status"][0], &pe = e["panes_status"][0];
    EXPECT_EQ(pb["built_method"], "hybrid-error");
    EXPECT_EQ(b["panes"][0]["params"]["hybrid.sdf_res"], "64");
    // During: the state has the new value, the build runs and reports its stage, frames go on,
    // and the view still shows the last build (the note at the pane's bottom aside).
    EXPECT_EQ(d["panes"][0]["params"]["hybrid.sdf_res"], "256");
    EXPECT_TRUE(pd["building"].get<bool>()) << "the build ended within 5 frames: make it slower";
    EXPECT_NE(pd["build_stage"].get<std::string>(), "");
    EXPECT_EQ(pd["builds"], pb["builds"]);
    EXPECT_GT(d["frame"].get<int>(), b["frame"].get<int>());
    int rows = pd["rect"]["height"].get<int>() - 80;
    EXPECT_LE(paneRmse(loadPng(during), loadPng(before), pb, rows), 0.01) << "the last state stays drawn";
    // After: built once more, many frames were drawn while it ran, and the view is the new state's.
    EXPECT_FALSE(pe["building"].get<bool>());
    EXPECT_EQ(pe["builds"].get<int>(), pb["builds"].get<int>() + 1);
    EXPECT_GE(pe["build_frames"].get<int>(), 5);
    EXPECT_NE(pe["render_command"].get<std::string>().find("--set hybrid.sdf_res=256"), std::string::npos);
    std::string out = path("end_render.png");
    expectPaneMatchesRender(loadPng(end), pe, out, render(pe["render_command"], out));
}

TEST_F(InspectorWindow, ChartPanelRunsQualityAndBenchAndDrawsTheChart) {
    // Two methods (the pane's sdf and a ticked slug), two sizes, three glyphs, three bench frames:
    // per size the atlas baseline, then sdf and slug — six configurations, one a frame.
    std::string mid = path("mid.png"), end = path("end.png");
    fs::create_directories(path("shots"));
    std::string script = "click chart.header; click chart.method.slug; click chart.sizes; key ctrl+a; type 12,24; "
                         "click chart.glyphs; type HOx; ctrlclick chart.frames; key ctrl+a; type 3; key enter; "
                         "click chart.run; shot " + mid + "; idle; wait 2; click chart.save; wait 2";
    ASSERT_EQ(inspector("--reset --no-save --window 1400x900 --panel-width 380 --method sdf --shots-dir " + path("shots") +
                        " --ui-script '" + script + "' --screenshot " + end),
              0)
        << log();
    json m = loadJson(mid + ".json"), j = loadJson(end + ".json");
    ASSERT_TRUE(m.is_object() && j.is_object()) << log();
    EXPECT_TRUE(m["chart"]["running"].get<bool>());
    EXPECT_GT(m["chart"]["steps_done"].get<int>(), 0);
    EXPECT_LT(m["chart"]["steps_done"].get<int>(), 6) << "the run goes a configuration a frame";
    const json& c = j["chart"];
    EXPECT_EQ(c["error"], "");
    EXPECT_FALSE(c["running"].get<bool>());
    EXPECT_EQ(c["step_count"], 6);
    EXPECT_EQ(c["steps_done"], 6);
    EXPECT_EQ(c["quality_results"], 4);
    EXPECT_EQ(c["bench_results"], 6);
    ASSERT_TRUE(c.contains("rect")) << c.dump();
    // The chart window shows the chart at 1:1: its series colours (chart.cpp's palette, exact in
    // the markers' interiors and the legend): atlas baseline 0 (bench only), SDF 1 orange, Slug 2 green.
    PngImage window = loadPng(end);
    json rect = {{"rect", c["rect"]}};
    auto exact = [](int r, int g, int b) {
        return [=](const uint8_t* p) { return p[0] == r && p[1] == g && p[2] == b; };
    };
    EXPECT_GT(countPixels(window, rect, exact(255, 127, 14)), 40) << "SDF's series";
    EXPECT_GT(countPixels(window, rect, exact(44, 160, 44)), 40) << "Slug's series";
    EXPECT_GT(countPixels(window, rect, exact(255, 255, 255)), c["width"].get<int>() * c["height"].get<int>() / 2)
        << "the chart's white page";
    // Saved with its reports, from which `glyphscope chart` draws the same image.
    std::string saved = c["saved"];
    ASSERT_TRUE(fs::exists(saved)) << saved;
    std::string base = saved.substr(0, saved.size() - 4), again = path("again.png");
    ASSERT_EQ(runLine(std::string(GS_BINARY_DIR) + "/glyphscope chart " + base + ".bench.json " + base +
                  ".quality.json --width 1100 --height 480 --out " + again + " > " + again + ".log 2>&1"),
              0);
    PngImage a = loadPng(saved), b = loadPng(again);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    json whole = {{"rect", {{"x", 0}, {"y", 0}, {"width", a.width}, {"height", a.height}}}};
    // The same code on the same data: no pixel may differ (a bound, not a byte comparison, so
    // the message says how far off it is).
    EXPECT_EQ(paneRmse(a, b, whole, a.height), 0.0);
}

TEST_F(InspectorWindow, HybridFieldOverlayShowsItsSdfAndSelector) {
    std::string s = "wait 2; shot " + path("plain.png") + "; click overlay.field; wait 2; shot " + path("field.png") +
                    "; click overlay.selector; wait 2; shot " + path("selector.png");
    ASSERT_EQ(inspector(std::string(kWindow) + " --method hybrid-combined --size 64 --ui-script '" + s + "' --screenshot " +
                        path("end.png")),
              0)
        << log();
    json j = loadJson(path("plain.png") + ".json");
    const json& pane = j["panes_status"][0];
    // The SDF's ramp just outside the outline (1–3 texels out) is this grey.
    auto rampGrey = [](const uint8_t* p) { return p[0] == p[1] && p[1] == p[2] && p[0] > 40 && p[0] < 110; };
    int plain = countPixels(loadPng(path("plain.png")), pane, rampGrey);
    PngImage field = loadPng(path("field.png")), selector = loadPng(path("selector.png"));
    EXPECT_GT(countPixels(field, pane, rampGrey), plain + 2000) << "the hybrids' SDF texels";
    // The selector is another picture: dark inside the stems (far from corners) where the SDF is
    // white, and above 1/2 (Slug) around the corners.
    int changed = 0, slug = 0;
    int x0 = pane["rect"]["x"], y0 = pane["rect"]["y"], w = pane["rect"]["width"], h = pane["rect"]["height"];
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            const uint8_t *f = field.at(x, y), *q = selector.at(x, y);
            changed += f[0] > 250 && q[0] < 60;
            slug += q[0] == q[1] && q[1] == q[2] && q[0] > 127 && f[0] < 250;
        }
    EXPECT_GT(changed, 2000) << "interior texels: SDF white, selector dark";
    EXPECT_GT(slug, 50) << "texels near corners select Slug";
    json end = loadJson(path("end.png") + ".json");
    EXPECT_TRUE(end["overlays"]["selector"].get<bool>());
    EXPECT_FALSE(end["overlays"]["field"].get<bool>()) << "the field and its selector are one choice";
}

TEST_F(InspectorWindow, StatePersistsBetweenRuns) {
    ASSERT_EQ(inspector("--method sdf --set sdf.res=40 --text 'Persist me' --window 900x400 --screenshot " + path("a.png")), 0)
        << log();
    // No options: the saved state comes back.
    ASSERT_EQ(inspector("--screenshot " + path("b.png")), 0) << log();
    json j = loadJson(path("b.png") + ".json");
    EXPECT_EQ(j["panes"][0]["method"], "sdf");
    EXPECT_EQ(j["panes"][0]["params"]["sdf.res"], "40");
    EXPECT_EQ(j["doc"]["text"], "Persist me");
    EXPECT_EQ(j["window"]["width"], 900);
    EXPECT_TRUE(fs::exists(path("config/glyphscope/inspector.json")));
    EXPECT_TRUE(fs::exists(path("config/glyphscope/imgui.ini")));
}

TEST_F(InspectorWindow, MissingFontShowsTheReasonAndKeepsDrawing) {
    // Starts with a font that is not there, then a typed path that is not there either.
    std::string first = path("first.png"), shot = path("nofont.png");
    std::string s = "shot " + first + "; click fontpath; type /nonexistent/Other.ttf; key enter; wait 2";
    ASSERT_EQ(inspector(std::string(kWindow) + " --method sdf --font /nonexistent/Missing.ttf --ui-script '" + s +
                        "' --screenshot " + shot),
              0)
        << log();
    json j = loadJson(first + ".json");
    EXPECT_NE(j["font_error"].get<std::string>().find("Missing.ttf"), std::string::npos) << j["font_error"];
    EXPECT_EQ(j["panes_status"][0]["built_method"], "sdf");
    j = loadJson(shot + ".json");
    EXPECT_NE(j["font_error"].get<std::string>().find("Other.ttf"), std::string::npos) << j["font_error"];
    EXPECT_NE(j["doc"]["font"].get<std::string>().find("OpenSans-Regular.ttf"), std::string::npos);
    EXPECT_EQ(j["panes_status"][0]["builds"], 1) << "the last good font stays; nothing was rebuilt";
    EXPECT_GT(countPixels(loadPng(shot), j["panes_status"][0], [](const uint8_t* p) { return p[0] < 100; }), 2000);
}

TEST_F(InspectorWindow, LoupeShowsRenderedAndReferenceCoverage) {
    // Pane pixel (14, 40) is inside the stem of the 'H' at 48 px (origin 8, ascender ~51).
    std::string shot = path("loupe.png");
    ASSERT_EQ(inspector(std::string(kWindow) + " --method sdf --loupe 14,40 --screenshot " + shot), 0) << log();
    json j = loadJson(shot + ".json");
    ASSERT_TRUE(j.contains("loupe_sample")) << j.dump();
    const json& l = j["loupe_sample"];
    EXPECT_GT(l["reference"].get<double>(), 0.99);
    EXPECT_NEAR(l["rendered"].get<double>(), l["reference"].get<double>(), 0.05);
    EXPECT_NE(l["method_value"].get<std::string>().find("winding number 1"), std::string::npos) << l["method_value"];
    EXPECT_NE(l["method_value"].get<std::string>().find("field distance +"), std::string::npos) << l["method_value"];
}

TEST_F(InspectorWindow, StatsGiveTheCubicApproximationOfTheScene) {
    // Linux Libertine's cubics drawn as quadratics within 0.002 em; Open Sans is quadratic.
    std::string cff = path("cff.png"), tt = path("tt.png");
    ASSERT_EQ(inspector(std::string(kWindow) + " --method sdf --font " + std::string(GS_SOURCE_DIR) + "/fonts/LinLibertine_R.otf" +
                        " --text SQ --set font.cubic_tolerance_em=0.002 --screenshot " + cff),
              0)
        << log();
    json j = loadJson(cff + ".json");
    const json& p = j["panes_status"][0];
    EXPECT_GT(p["cubics"].get<int>(), 10);
    EXPECT_GE(p["curves"].get<int>(), p["cubics"].get<int>());
    EXPECT_GT(p["cubic_error_em"].get<double>(), 0.001);
    EXPECT_LE(p["cubic_error_em"].get<double>(), 0.002);
    EXPECT_TRUE(p["cubic_error_glyph"] == "S" || p["cubic_error_glyph"] == "Q") << p["cubic_error_glyph"];
    ASSERT_EQ(inspector(std::string(kWindow) + " --method sdf --text SQ --screenshot " + tt), 0) << log();
    const json q = loadJson(tt + ".json")["panes_status"][0];
    EXPECT_EQ(q["cubics"], 0);
    EXPECT_EQ(q["cubic_error_em"], 0.0);
    EXPECT_GT(q["curves"].get<int>(), 10);
}

TEST_F(InspectorWindow, ExactSlugShowsInTheLoupeAndTheCostView) {
    // slug.aa=exact like the other Slug modes: the loupe's rendered value (here it is the
    // reference's, to the output's rounding) and winding number, and the cost heat map, which
    // `glyphscope render` of the pane's own command reproduces.
    std::string shot = path("exact.png"), cost = path("exact_cost.png");
    ASSERT_EQ(inspector(std::string(kWindow) + " --method slug --set slug.aa=exact --loupe 14,40 --screenshot " + shot), 0)
        << log();
    json j = loadJson(shot + ".json");
    const json& l = j["loupe_sample"];
    EXPECT_NEAR(l["rendered"].get<double>(), l["reference"].get<double>(), 0.5 / 255 + 1e-6);
    EXPECT_NE(l["method_value"].get<std::string>().find("winding number 1"), std::string::npos) << l["method_value"];
    const json& pane = j["panes_status"][0];
    EXPECT_NE(pane["render_command"].get<std::string>().find("slug.aa=exact"), std::string::npos) << pane["render_command"];
    ASSERT_EQ(inspector(std::string(kWindow) + " --method slug --set slug.aa=exact --overlay cost --screenshot " + cost), 0)
        << log();
    json jc = loadJson(cost + ".json");
    EXPECT_TRUE(jc["overlays"].value("cost", false)) << jc["overlays"];
    int coloured = countPixels(loadPng(cost), jc["panes_status"][0], [](const uint8_t* p) {
        return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60;
    });
    EXPECT_GT(coloured, 500) << "the cost view colours the text";
    const json& cp = jc["panes_status"][0];
    expectPaneMatchesRender(loadPng(cost), cp, path("exact_cost.render.png"),
                            render(cp["render_command"], path("exact_cost.render.png")));
}

TEST_F(InspectorWindow, UsageErrorsExitWithTwo) {
    EXPECT_EQ(inspector("--method nosuch --screenshot " + path("x.png")), 2);
    EXPECT_EQ(inspector("--ui-script 'fly away' --screenshot " + path("x.png")), 2);
    EXPECT_EQ(inspector("--features smpc --screenshot " + path("x.png")), 2);
    EXPECT_EQ(inspector("--direction ttb --screenshot " + path("x.png")), 2);
    EXPECT_EQ(inspector("--variations wght=700 --screenshot " + path("x.png")), 2) << "Open Sans has no axes";
    EXPECT_EQ(inspector("--font " + std::string(GS_SOURCE_DIR) + "/fonts/GlyphscopeStrokes-VF.ttf --variations wght=1 " +
                        "--screenshot " + path("x.png")),
              2);
}

TEST_F(InspectorWindow, ShapingAndInstancesReproduceWithTheCommand) {
    const std::string fonts = std::string(GS_SOURCE_DIR) + "/fonts/";
    // Arabic, shaped (joined, right to left) with a feature turned off; the variable font at an
    // instance given on the command line; and one picked from the instance menu.
    std::string arabic = path("arabic.png"), given = path("given.png"), picked = path("picked.png");
    std::vector<int> rcs = runAll(
        {inspectorLine(std::string(kWindow) + " --method slug --font " + fonts + "NotoNaskhArabic-Regular.ttf " +
                           "--text 'سلام عليكم' --features kern=0 --size 40 --screenshot " + arabic,
                       "arabic.log"),
         inspectorLine(std::string(kWindow) + " --method sdf --font " + fonts + "GlyphscopeStrokes-VF.ttf " +
                           "--text HOX --variations wght=800,wdth=90 --screenshot " + given,
                       "given.log"),
         inspectorLine(std::string(kWindow) + " --method slug --font " + fonts + "GlyphscopeStrokes-VF.ttf --text HOX " +
                           "--ui-script 'click instance; click instance=Bold; idle; wait 2' --screenshot " + picked,
                       "picked.log")});
    ASSERT_EQ(rcs[0], 0) << log("arabic.log");
    ASSERT_EQ(rcs[1], 0) << log("given.log");
    ASSERT_EQ(rcs[2], 0) << log("picked.log");
    json a = loadJson(arabic + ".json"), g = loadJson(given + ".json"), p = loadJson(picked + ".json");
    EXPECT_EQ(a["doc"]["features"], "kern=0");
    EXPECT_EQ(a["shaping_error"], "");
    EXPECT_NE(a["panes_status"][0]["render_command"].get<std::string>().find("--features kern=0"), std::string::npos);
    EXPECT_EQ(g["doc"]["variations"], "wght=800,wdth=90");
    ASSERT_EQ(g["font_axes"].size(), 2u);
    EXPECT_EQ(g["font_axes"][0]["value"], 800);
    EXPECT_EQ(g["font_instances"].size(), 7u);
    EXPECT_NE(g["panes_status"][0]["render_command"].get<std::string>().find("--variations wght=800,wdth=90"),
              std::string::npos);
    EXPECT_EQ(p["doc"]["variations"], "wght=700,wdth=100");
    EXPECT_EQ(p["font_axes"][0]["value"], 700);
    std::vector<std::string> shots = {arabic, given, picked};
    std::vector<json> js = {a, g, p};
    std::vector<std::string> renders;
    for (std::size_t i = 0; i < shots.size(); ++i)
        renders.push_back(renderLine(js[i]["panes_status"][0]["render_command"], shots[i] + ".render.png"));
    std::vector<int> renderRcs = runAll(renders);
    for (std::size_t i = 0; i < shots.size(); ++i) {
        SCOPED_TRACE(shots[i]);
        expectPaneMatchesRender(loadPng(shots[i]), js[i]["panes_status"][0], shots[i] + ".render.png", renderRcs[i]);
    }
}

TEST_F(InspectorWindow, ShapingAndInstancePersistBetweenRuns) {
    const std::string vf = std::string(GS_SOURCE_DIR) + "/fonts/GlyphscopeStrokes-VF.ttf";
    ASSERT_EQ(inspector("--method sdf --font " + vf + " --variations wght=300 --features liga=0 --direction rtl " +
                        "--window 900x400 --screenshot " + path("a.png")),
              0)
        << log();
    ASSERT_EQ(inspector("--screenshot " + path("b.png")), 0) << log();
    json j = loadJson(path("b.png") + ".json");
    EXPECT_EQ(j["doc"]["variations"], "wght=300");
    EXPECT_EQ(j["doc"]["features"], "liga=0");
    EXPECT_EQ(j["doc"]["direction"], "rtl");
    EXPECT_EQ(j["font_axes"][0]["value"], 300);
}

// The Export button writes what `glyphscope export` writes for the command line its manifest
// records: every file byte for byte, the manifest but for its date and command line.
TEST_F(InspectorWindow, ExportButtonWritesTheCommandsFiles) {
    const std::string fonts = std::string(GS_SOURCE_DIR) + "/fonts/";
    struct Case {
        std::string args;
    };
    // mtsdf (16-bit, box quads) on Libertine's shaped "office" (the ffi ligature) with a feature
    // off; Slug on a variable font's instance.
    const std::vector<Case> cases = {
        {"--method mtsdf --set mtsdf.res=32 --font " + fonts + "LinLibertine_R.otf --text 'office Hi' --features kern=0"},
        {"--method slug --font " + fonts + "GlyphscopeStrokes-VF.ttf --text HOX --variations wght=300"},
    };
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        std::string n = std::to_string(i);
        lines.push_back(inspectorLine(std::string(kWindow) + " " + cases[i].args + " --shots-dir " + path("shots" + n) +
                                          " --ui-script 'idle; wait 2; click export; wait 2' --screenshot " +
                                          path("shot" + n + ".png"),
                                      "log" + n + ".txt"));
    }
    std::vector<int> rcs = runAll(lines);
    std::vector<std::string> cli;
    std::vector<json> made;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        std::string n = std::to_string(i);
        ASSERT_EQ(rcs[i], 0) << log("log" + n + ".txt");
        json j = loadJson(path("shot" + n + ".png") + ".json");
        const std::string folder = j["last_export"];
        ASSERT_FALSE(folder.empty()) << j["message"] << log("log" + n + ".txt");
        EXPECT_EQ(fs::path(folder).parent_path(), fs::path(path("shots" + n)));
        EXPECT_NE(j["message"].get<std::string>().find("exported"), std::string::npos) << j["message"];
        json m = loadJson(folder + "/manifest.json");
        ASSERT_TRUE(m.is_object()) << folder;
        made.push_back(m);
        // The command line, with another --out.
        std::string command = m["command"], head = "glyphscope export ";
        ASSERT_EQ(command.rfind(head, 0), 0u) << command;
        auto out = command.rfind(" --out ");
        ASSERT_NE(out, std::string::npos) << command;
        cli.push_back(std::string(GS_BINARY_DIR) + "/glyphscope export " + command.substr(head.size(), out - head.size()) +
                      " --out " + path("cli" + n) + " > " + path("cli" + n + ".log") + " 2>&1");
    }
    std::vector<int> cliRcs = runAll(cli);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        std::string n = std::to_string(i);
        SCOPED_TRACE(cases[i].args);
        ASSERT_EQ(cliRcs[i], 0) << cli[i] << "\n" << log("cli" + n + ".log");
        const std::string button = loadJson(path("shot" + n + ".png") + ".json")["last_export"], command = path("cli" + n);
        json a = made[i], b = loadJson(command + "/manifest.json");
        ASSERT_EQ(a["files"], b["files"]);
        EXPECT_GT(a["files"].size(), 4u);
        for (const auto& f : a["files"]) {
            std::string name = f;
            if (name == "manifest.json") continue;
            std::string bx = gs::test::readFile(button + "/" + name), by = gs::test::readFile(command + "/" + name);
            EXPECT_FALSE(bx.empty()) << name;
            EXPECT_TRUE(bx == by) << name << " differs between the button's export and the command's";
        }
        for (json* m : {&a, &b}) m->erase("date"), m->erase("command");
        EXPECT_EQ(a, b) << "the manifests, but for date and command";
    }
    // What the panes showed went into the exports: the shaping, the instance, the ligature.
    EXPECT_EQ(made[0]["shaping"]["features"], "kern=0");
    EXPECT_EQ(made[0]["method"], "mtsdf");
    EXPECT_EQ(made[0]["params"]["mtsdf.res"], 32);
    EXPECT_EQ(made[1]["variations"], "wght=300");
    json layout = loadJson(loadJson(path("shot0.png") + ".json")["last_export"].get<std::string>() + "/atlas.json");
    int ligatures = 0;
    for (const auto& g : layout["glyphs"]) ligatures += !g.contains("unicode");
    EXPECT_EQ(ligatures, 1) << "the ffi ligature, by index";
}

TEST_F(InspectorWindow, LoupeNamesTheGlyphAndItsCharacters) {
    // Linux Libertine's ffi ligature at 48 px: the loupe over it names one glyph for three characters.
    std::string shot = path("ffi.png");
    ASSERT_EQ(inspector(std::string(kWindow) + " --method sdf --font " + std::string(GS_SOURCE_DIR) +
                        "/fonts/LinLibertine_R.otf --text ffi --loupe 30,40 --screenshot " + shot),
              0)
        << log();
    json j = loadJson(shot + ".json");
    ASSERT_TRUE(j.contains("loupe_sample")) << j.dump();
    std::string glyph = j["loupe_sample"]["glyph"];
    EXPECT_NE(glyph.find("'f_f_i'"), std::string::npos) << glyph;
    EXPECT_NE(glyph.find("'ffi' U+0066 U+0066 U+0069"), std::string::npos) << glyph;
}

// A θmax change makes a new renderer that, through the window's build cache, remakes the regions
// over the same SDFs and programs; going back reuses everything. The stats (and the screenshot's
// JSON) say which stages were built and how long the change took to show.
TEST_F(InspectorWindow, AThetaChangeRebuildsOnlyTheRegionsAndTheStatsSayWhich) {
    std::string first = path("first.png"), changed = path("changed.png"), back = path("back.png");
    auto theta = [](const char* v) {
        return std::string("ctrlclick param.0.hybrid.theta_max; key ctrl+a; type ") + v + "; key enter; idle; wait 2; ";
    };
    std::string script = "wait 2; idle; wait 2; shot " + first + "; " + theta("120") + "shot " + changed + "; " + theta("170");
    ASSERT_EQ(inspector(std::string(kWindow) + " --method hybrid-combined --ui-script '" + script + "' --screenshot " + back),
              0)
        << log();
    json a = loadJson(first + ".json"), b = loadJson(changed + ".json"), c = loadJson(back + ".json");
    ASSERT_TRUE(a.is_object() && b.is_object() && c.is_object()) << log();
    auto stage = [](const json& shot, const std::string& name, const char* what) {
        for (const auto& st : shot["panes_status"][0]["stages"])
            if (st["name"] == name) return st[what].get<int>();
        return -1;
    };
    const int glyphs = stage(a, "sdf", "built");
    EXPECT_GT(glyphs, 0);
    EXPECT_EQ(b["panes"][0]["params"]["hybrid.theta_max"], "120");
    EXPECT_EQ(stage(b, "sdf", "built"), 0);
    EXPECT_EQ(stage(b, "sdf", "reused"), glyphs);
    EXPECT_EQ(stage(b, "regions", "built"), glyphs);
    EXPECT_EQ(stage(b, "program", "built"), 0);
    EXPECT_GT(b["panes_status"][0]["change_ms"].get<double>(), 0.0);
    EXPECT_EQ(c["panes"][0]["params"]["hybrid.theta_max"], "170");
    for (const char* name : {"sdf", "regions", "bands", "program"}) EXPECT_EQ(stage(c, name, "built"), 0) << name;
    EXPECT_EQ(c["panes_status"][0]["builds"].get<int>(), a["panes_status"][0]["builds"].get<int>() + 2);
    // What the cache drew is what `render` draws for that state.
    const json& pane = c["panes_status"][0];
    std::string out = path("back_render.png");
    expectPaneMatchesRender(loadPng(back), pane, out, render(pane["render_command"], out));
}

}  // namespace
