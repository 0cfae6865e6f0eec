// `stability`: the comparison counts on images whose answer is known, the float target's NaN
// detection, the torture geometry, the sweep crossings, known-answer motion tests on synthetic
// shapes (atlas exact for an axis-aligned square under translation, not for a diamond), and the
// command's JSON shape on a real font.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "gl_context.h"
#include "stability_render.h"
#include "stability_tests.h"
#include "stability_torture.h"
#include "test_helpers.h"

using namespace gs;
using namespace gs::cli;

namespace {

// A 20 × 20 image with a fully covered 10 × 10 block at (5, 5).
CoverageImage blockReference() {
    CoverageImage ref(20, 20);
    for (int y = 5; y < 15; ++y)
        for (int x = 5; x < 15; ++x) ref.at(x, y) = 1.0;
    return ref;
}

RenderedImage exactRendering(const CoverageImage& ref) { return RenderedImage{toGrey(ref), 0}; }

}  // namespace

TEST(StabilityCompare, CountsHolesOnlyDeepInside) {
    CoverageImage ref = blockReference();
    RenderedImage img = exactRendering(ref);
    PixelError exact = compareStable(img, ref);
    EXPECT_EQ(exact.rmse, 0.0);
    EXPECT_EQ(exact.speckles, 0);
    EXPECT_EQ(exact.holes, 0);
    EXPECT_NEAR(exact.ink, 100.0, 1e-9);
    // A white pixel deep inside: a hole and a speckle. One on the block's border row: a speckle only.
    img.grey.pixels[10 * 20 + 10] = 255;
    img.grey.pixels[5 * 20 + 9] = 255;
    // A grey pixel at coverage 0.6 deep inside is neither (off by 0.4, and not below 0.5).
    img.grey.pixels[8 * 20 + 8] = static_cast<uint8_t>(std::lround(255 * 0.4));
    PixelError e = compareStable(img, ref);
    EXPECT_EQ(e.holes, 1);
    EXPECT_EQ(e.speckles, 2);
    EXPECT_NEAR(e.maxAbs, 255.0, 1e-9);
    EXPECT_NEAR(e.ink, 100.0 - 2.0 - 102.0 / 255.0, 1e-9);
    EXPECT_NEAR(e.rmse, std::sqrt((2 * 255.0 * 255.0 + 102.0 * 102.0) / 400.0), 1e-9);
}

TEST(StabilityCompare, SweepCrossingsInterpolateInLogSize) {
    std::vector<double> sizes = {6, 12, 24, 48}, rmse = {8, 3, 1, 4};
    auto two = sweepCrossing(sizes, rmse, 2.0);
    EXPECT_FALSE(two["never_below"].get<bool>());
    EXPECT_EQ(two["up_step_px"].get<double>(), 48.0);
    EXPECT_NEAR(two["up_px"].get<double>(), 24.0 * std::cbrt(2.0), 1e-9);  // 1/3 of the way from 1 to 4
    EXPECT_EQ(two["down_step_px"].get<double>(), 12.0);
    EXPECT_NEAR(two["down_px"].get<double>(), 24.0 / std::sqrt(2.0), 1e-9);  // halfway from 1 to 3
    auto five = sweepCrossing(sizes, rmse, 5.0);
    EXPECT_TRUE(five["up_px"].is_null());
    EXPECT_NEAR(five["down_px"].get<double>(), 12.0 * std::pow(2.0, -0.4), 1e-9);
    EXPECT_TRUE(sweepCrossing(sizes, rmse, 0.5)["never_below"].get<bool>());

    std::vector<double> full = scaleSweepSizes(false);
    ASSERT_GE(full.size(), 17u);
    EXPECT_EQ(full.front(), 6.0);
    EXPECT_EQ(full.back(), 2000.0);
    for (std::size_t i = 1; i < full.size(); ++i) EXPECT_LE(full[i] / full[i - 1], std::sqrt(2.0) + 1e-3);
}

TEST(StabilityTorture, GeometryIsWhatTheCasesClaim) {
    auto font = tortureFont();
    ASSERT_EQ(tortureCases().size(), 7u);
    for (const auto& c : tortureCases()) {
        auto g = font->glyph(c.glyph);
        ASSERT_TRUE(g.ok()) << c.name;
        ASSERT_TRUE(g.value()->outline.validate(c.name).ok()) << c.name;
        EXPECT_EQ(g.value()->name, c.name);
        EXPECT_GT(g.value()->outline.signedArea(), 0.0) << c.name << " must be counter-clockwise";
    }
    auto glyphOf = [&](const std::string& name) {
        for (const auto& c : tortureCases())
            if (c.name == name) return font->glyph(c.glyph).value();
        return static_cast<const Glyph*>(nullptr);
    };
    // The spike's apex angle is 1°.
    const Contour& spike = glyphOf("spike-1deg")->outline.contours[0];
    Vec2 apex = spike.curves[1].p0;
    Vec2 u = glm::normalize(spike.curves[0].p0 - apex), v = glm::normalize(spike.curves[1].p2 - apex);
    EXPECT_NEAR(std::acos(glm::dot(u, v)) * 180.0 / M_PI, 1.0, 1e-9);
    EXPECT_NEAR(glyphOf("hair-stem")->outline.bounds().size().x, 0.005, 1e-12);
    // Every end point of the tangent-row case, and the arch's peak, sit on pixel centres at the torture sizes.
    const Outline& rows = glyphOf("tangent-rows")->outline;
    // (The rectangle's and the arch's end points; the circle's extrema: its even-numbered arcs' starts.)
    for (double S : tortureSizesPx())
        for (std::size_t ci = 0; ci < rows.contours.size(); ++ci)
            for (std::size_t i = 0; i < rows.contours[ci].curves.size(); ++i) {
                if (ci == 2 && i % 2) continue;
                Vec2 p = S * rows.contours[ci].curves[i].p0 - Vec2(0.5);
                EXPECT_NEAR(p.y, std::round(p.y), 1e-9) << "size " << S << " contour " << ci << " curve " << i;
                EXPECT_NEAR(p.x, std::round(p.x), 1e-9) << "size " << S << " contour " << ci << " curve " << i;
            }
    const QuadCurve& arch = rows.contours[1].curves[1];
    for (double S : tortureSizesPx()) {
        double peak = S * arch.eval(0.5).y - 0.5;
        EXPECT_NEAR(peak, std::round(peak), 1e-9);
        EXPECT_NEAR(arch.derivative(0.5).y, 0.0, 1e-12);
    }
}

// A renderer whose fragment shader writes 0/0 over a full-screen triangle.
class NanRenderer : public MethodRenderer {
public:
    bool build() {
        const char* vs = "#version 450 core\nvoid main(){ vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);"
                         " gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0); }";
        const char* fs = "#version 450 core\nuniform float uZero; out vec4 c; void main(){ c = vec4(uZero / uZero); }";
        GLuint v = glCreateShader(GL_VERTEX_SHADER), f = glCreateShader(GL_FRAGMENT_SHADER);
        glShaderSource(v, 1, &vs, nullptr);
        glShaderSource(f, 1, &fs, nullptr);
        glCompileShader(v);
        glCompileShader(f);
        program_ = glCreateProgram();
        glAttachShader(program_, v);
        glAttachShader(program_, f);
        glLinkProgram(program_);
        glDeleteShader(v);
        glDeleteShader(f);
        GLint ok = 0;
        glGetProgramiv(program_, GL_LINK_STATUS, &ok);
        glCreateVertexArrays(1, &vao_);
        return ok != 0;
    }
    ~NanRenderer() override {
        glDeleteProgram(program_);
        glDeleteVertexArrays(1, &vao_);
    }
    std::string id() const override { return "nan-test"; }
    Result<void> setScene(const Scene&) override { return {}; }
    void draw(const DrawParams&) override {
        glUseProgram(program_);
        glUniform1f(glGetUniformLocation(program_, "uZero"), 0.0f);
        glBindVertexArray(vao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    MethodStats stats() const override { return {}; }

private:
    GLuint program_ = 0, vao_ = 0;
};

TEST(StabilityRender, FloatTargetCountsNanPixelsAndRgba8CannotHoldThem) {
    auto ctx = HeadlessContext::create();
    ASSERT_TRUE(ctx.ok()) << ctx.error();
    NanRenderer r;
    ASSERT_TRUE(r.build());
    StabilityTargets targets;
    auto img = renderStable(r, targets, 16, 8, glm::mat4(1.0f));
    ASSERT_TRUE(img.ok()) << img.error();
    EXPECT_EQ(img.value().nans, 16 * 8);
    targets.format = TargetFormat::Rgba8;
    auto img8 = renderStable(r, targets, 16, 8, glm::mat4(1.0f));
    ASSERT_TRUE(img8.ok()) << img8.error();
    EXPECT_EQ(img8.value().nans, 0);
}

namespace {

// One glyph at 'H': the given outline; at 24 px per em and an integer pen.
std::shared_ptr<Font> oneGlyphFont(Outline o) {
    Glyph g;
    g.name = "shape";
    g.outline = std::move(o);
    g.advanceEm = 0.7;
    return Font::synthetic("shape", {g}, {'H'});
}

struct MotionFixture {
    std::unique_ptr<HeadlessContext> ctx;
    std::vector<MethodUnderTest> methods;
    StabilityTargets targets;
    StabilityOptions options;
    nlohmann::json results = nlohmann::json::array();

    bool open() {
        auto c = HeadlessContext::create();
        if (!c.ok()) return false;
        ctx = std::move(c.value());
        return renew();
    }
    /// Fresh renderers for a new font: their caches are keyed by glyph index.
    bool renew() {
        methods.clear();
        results = nlohmann::json::array();
        for (const char* id : {"atlas", "sdf"}) {
            Settings s;
            auto r = createRenderer(id, s);
            if (!r.ok()) return false;
            methods.push_back({id, methodLabel(id, s), s, nlohmann::json::object(), std::move(r.value())});
        }
        return true;
    }
    const nlohmann::json& result(const std::string& method, const std::string& test) const {
        for (const auto& r : results)
            if (r["method"] == method && r["test"] == test) return r;
        static const nlohmann::json none;
        return none;
    }
    static double sampleRmse(const nlohmann::json& r, const char* key, double v, const char* key2 = nullptr, double v2 = 0) {
        for (const auto& s : r["samples"])
            if (s[key].get<double>() == v && (!key2 || s[key2].get<double>() == v2)) return s["rmse"].get<double>();
        return -1;
    }
};

}  // namespace

TEST(StabilityMotion, AtlasIsExactForAnAxisAlignedSquareAtEveryOffsetButNotForADiamond) {
    // Bilinear filtering of exact box-filtered coverage is exact for an axis-aligned edge (the
    // coverage is linear across it), so the atlas's shimmer of a pixel-aligned square is only 8-bit
    // rounding; a 45° edge's coverage is not linear, so half-pixel offsets show the atlas's blur.
    MotionFixture f;
    ASSERT_TRUE(f.open());
    {
        auto font = oneGlyphFont(test::square(0.125, 0.0, 0.5));  // 3–15 px by 0–12 px at 24 px per em
        StabilityRun run{font, f.methods, f.targets, f.options, f.results};
        ASSERT_TRUE(testShimmer(run, 24).ok());
    }
    const auto& atlas = f.result("atlas", "shimmer");
    ASSERT_FALSE(atlas.is_null());
    EXPECT_EQ(atlas["offsets"].get<int>(), 16);
    EXPECT_EQ(atlas["samples"].size(), 16u);
    EXPECT_LT(atlas["rmse_max"].get<double>(), 0.6);
    EXPECT_LT(atlas["ink_spread"].get<double>(), 0.002);
    EXPECT_EQ(atlas["speckles"].get<int>(), 0);
    // The SDF of a square is close too, but its corners are rounded: worse than the atlas here.
    const auto& sdf = f.result("sdf", "shimmer");
    EXPECT_GT(sdf["rmse_mean"].get<double>(), atlas["rmse_mean"].get<double>());
    EXPECT_LT(sdf["rmse_max"].get<double>(), 5.0);

    ASSERT_TRUE(f.renew());
    {
        Outline diamond;
        diamond.contours.push_back(test::polygon({{0.375, 0.0}, {0.75, 0.375}, {0.375, 0.75}, {0.0, 0.375}}));
        auto font = oneGlyphFont(diamond);
        StabilityRun run{font, f.methods, f.targets, f.options, f.results};
        ASSERT_TRUE(testShimmer(run, 24).ok());
        ASSERT_TRUE(testRotation(run, 24).ok());
    }
    const auto& da = f.result("atlas", "shimmer");
    double at0 = MotionFixture::sampleRmse(da, "dx", 0, "dy", 0), atHalf = MotionFixture::sampleRmse(da, "dx", 0.5, "dy", 0.5);
    EXPECT_LT(at0, 0.6);     // at the integer origin the atlas is the reference
    EXPECT_GT(atHalf, 2.0);  // half a pixel off, bilinear filtering blurs the diagonal edges
    // Under rotation the SDF's error stays flat while the atlas's grows away from 0°.
    const auto& ra = f.result("atlas", "rotation");
    const auto& rs = f.result("sdf", "rotation");
    EXPECT_LT(MotionFixture::sampleRmse(ra, "angle_deg", 0), 0.6);
    EXPECT_GT(MotionFixture::sampleRmse(ra, "angle_deg", 22.5), 2.0);
    EXPECT_GT(ra["rmse_spread"].get<double>(), 3.0);
    EXPECT_LT(rs["rmse_spread"].get<double>(), 0.5 * ra["rmse_spread"].get<double>());
}

TEST(StabilityCommand, WritesTheStabilityJsonShape) {
    std::string out = std::string(GS_BINARY_DIR) + "/test_stability_quick.json";
    std::vector<std::string> args = {"--font", test::fontPath("OpenSans-Regular.ttf"), "--methods", "atlas,sdf", "--quick",
                                     "--tests", "shimmer,rotation,scale,magnify,torture", "--json", out};
    ASSERT_EQ(runStability(args, "glyphscope stability (test)"), kExitOk);
    std::ifstream in(out);
    nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["kind"], "stability");
    for (const char* k : {"tool_version", "command", "date", "font", "face", "device", "results", "definitions"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["font"], "OpenSans-Regular.ttf");
    EXPECT_TRUE(j["definitions"].contains("hole"));
    std::map<std::string, int> count;
    for (const auto& r : j["results"]) {
        for (const char* k : {"method", "label", "params", "test"}) ASSERT_TRUE(r.contains(k)) << k;
        EXPECT_FALSE(r.contains("failure")) << r["failure"];
        ++count[r["method"].get<std::string>() + "/" + r["test"].get<std::string>()];
    }
    // quick: one size (24) for shimmer and rotation; 7 torture cases; one scale, magnify and summary each.
    for (const char* m : {"atlas", "sdf"}) {
        std::string p = m;
        EXPECT_EQ(count[p + "/shimmer"], 1);
        EXPECT_EQ(count[p + "/rotation"], 1);
        EXPECT_EQ(count[p + "/scale"], 1);
        EXPECT_EQ(count[p + "/magnify"], 1);
        EXPECT_EQ(count[p + "/torture"], 7);
        EXPECT_EQ(count[p + "/summary"], 1);
    }
    for (const auto& r : j["results"]) {
        std::string m = r["method"], t = r["test"];
        if (t == "magnify" && m == "atlas") {
            // A 64 px bitmap magnified 312×: a blur ramp hundreds of pixels wide where the edge is sharp.
            EXPECT_GT(r["rmse_mean"].get<double>(), 20.0);
            EXPECT_GT(r["holes"].get<int>(), 0);
        }
        if (t == "torture" && m == "atlas") {
            EXPECT_LT(r["rmse_max"].get<double>(), 0.5) << r["case"];  // its own reference
        }
        if (t == "torture" && m == "sdf" && r["case"] == "hair-stem") {
            EXPECT_GT(r["ink_error_max"].get<double>(), 1.0);  // a 0.08 px stem drawn far too heavy
        }
        if (t == "scale") {
            ASSERT_EQ(r["crossings"].size(), 3u);
            EXPECT_EQ(r["samples"].size(), scaleSweepSizes(true).size());
        }
        if (t == "scale" && m == "atlas") {
            EXPECT_LT(r["rmse_max"].get<double>(), 0.5);  // auto atlas = the reference at every size
            EXPECT_TRUE(r["crossings"][0]["up_px"].is_null());
        }
        if (t == "summary") {
            ASSERT_EQ(r["motion"].size(), 1u);
            EXPECT_EQ(r["motion"][0]["size_px"].get<double>(), 24.0);
            EXPECT_GT(r["motion"][0]["motion_rmse"].get<double>(), 0.0);
        }
    }
}
