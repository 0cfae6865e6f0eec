// Adding a method is a settings struct with its rows, a builder, a renderer with its shaders
// and one row in the method table (with its renderer row beside it): a dummy method registered
// here through the tests-only hooks — the SDF's builder and shader under its own id, label and
// parameter list — is picked up, with no other edit, by the command line (--methods, --set and
// sweeps, `methods`, the reports' params), the inspector's model (--method, the pane's
// parameters, copy as command), its saved state and the chart run.
#include <gtest/gtest.h>

#include <algorithm>

#include "cli_args.h"
#include "build_cache.h"
#include "commands.h"
#include "field_renderer.h"
#include "gpu_test_env.h"
#include "inspector_chart.h"
#include "inspector_command.h"
#include "inspector_options.h"
#include "inspector_persist.h"
#include "report.h"
#include "sdf_generator.h"
#include "test_helpers.h"
#include "text_layout.h"

namespace {

bool contains(const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

// The dummy: reads sdf.res and sdf.spread (not sdf.step), draws like `sdf`, labels itself.
struct DummyMethod {
    gs::ScopedMethodRow row{gs::MethodInfo{
        "dummy", "(test)", "the SDF's builder and shader under another id", gs::MethodFamily::DistanceField,
        {"sdf.res", "sdf.spread"}, "hybrid.theta_max", {}, gs::FieldViews::Field,
        [](const gs::Settings& s) { return "Dummy " + std::to_string(s.sdf.res); },
        {{"fields", {"sdf.res", "sdf.spread"}}}}};
    gs::ScopedRendererRow renderer{gs::RendererRow{"dummy", [](const gs::Settings& s, gs::BuildCache* cache) {
        gs::SdfSettings sdf = s.sdf;
        return gs::FieldRenderer::create({"dummy", "sdf.frag", {}, [sdf](const gs::Outline& o) { return gs::generateSdf(o, sdf); },
                                          {}, false, gs::fieldStageKey("dummy", s)},
                                         cache);
    }}};
};

gs::Result<gs::ui::InspectorState> inspectorWith(const std::vector<std::string>& argv) {
    gs::ui::InspectorState s;
    auto a = gs::inspector::parseInspectorArgs(argv);
    if (!a.ok()) return gs::makeError(a.error());
    gs::inspector::RunOptions run;
    auto r = gs::inspector::applyInspectorArgs(a.value(), s, run);
    if (!r.ok()) return gs::makeError(r.error());
    return s;
}

}  // namespace

TEST(AddingAMethod, TheCommandLinePicksUpItsRow) {
    EXPECT_FALSE(gs::isMethod("dummy"));
    {
        DummyMethod dummy;
        ASSERT_TRUE(gs::isMethod("dummy"));
        auto one = gs::cli::parseMethods("dummy");
        ASSERT_TRUE(one.ok()) << one.error();
        auto all = gs::cli::parseMethods("all");
        ASSERT_TRUE(all.ok());
        EXPECT_EQ(all.value().back(), "dummy");
        // --set validates against the row's keys; a sweep makes one variant per value.
        auto swept = gs::cli::expandVariants({"dummy"}, {"sdf.res=32,48"});
        ASSERT_TRUE(swept.ok()) << swept.error();
        ASSERT_EQ(swept.value().size(), 2u);
        EXPECT_EQ(swept.value()[1].settings.sdf.res, 48);
        auto unused = gs::cli::expandVariants({"dummy"}, {"sdf.step=smooth"});
        ASSERT_FALSE(unused.ok());
        EXPECT_NE(unused.error().find("no requested method uses"), std::string::npos) << unused.error();
        // `methods` lists it with its keys, and the keys list it as a reader.
        nlohmann::json j = gs::cli::methodsJson();
        auto m = std::find_if(j["methods"].begin(), j["methods"].end(), [](const auto& x) { return x["id"] == "dummy"; });
        ASSERT_NE(m, j["methods"].end());
        EXPECT_EQ((*m)["label"], "Dummy 64");
        EXPECT_EQ((*m)["params"], (std::vector<std::string>{"font.cubic_tolerance_em", "sdf.res", "sdf.spread"}));
        for (const auto& p : j["params"])
            EXPECT_EQ(contains(p["methods"].get<std::vector<std::string>>(), "dummy"),
                      p["key"] == "sdf.res" || p["key"] == "sdf.spread")
                << p["key"];
        EXPECT_NE(gs::cli::methodsText().find("dummy            Dummy 64"), std::string::npos) << gs::cli::methodsText();
        // The reports' params: the row's keys, numbers as numbers.
        nlohmann::json params = gs::cli::paramsJson("dummy", swept.value()[0].settings);
        EXPECT_EQ(params, (nlohmann::json{{"font.cubic_tolerance_em", "auto"}, {"sdf.res", 32}, {"sdf.spread", 4}}));
    }
    EXPECT_FALSE(gs::isMethod("dummy")) << "the guard takes the row away again";
    EXPECT_FALSE(gs::cli::parseMethods("dummy").ok());
}

TEST(AddingAMethod, TheInspectorModelAndItsSavedStatePickUpItsRow) {
    DummyMethod dummy;
    auto s = inspectorWith({"--method", "dummy", "--set", "sdf.res=40", "--overlay", "field,error"});
    ASSERT_TRUE(s.ok()) << s.error();
    const gs::ui::PaneState& pane = s.value().panes[0];
    EXPECT_EQ(pane.method, "dummy");
    auto params = gs::ui::paneParams(pane);
    ASSERT_EQ(params.size(), 3u);
    EXPECT_EQ(params[1], (std::pair<std::string, std::string>{"sdf.res", "40"}));
    EXPECT_FALSE(inspectorWith({"--method", "dummy", "--set", "hybrid.theta_max=90"}).ok());
    // Its row has a field: the field overlay is available, no debug view is.
    auto available = gs::overlaysAvailable(*gs::findMethod("dummy"));
    EXPECT_TRUE(available[static_cast<std::size_t>(gs::Overlay::Field)]);
    EXPECT_FALSE(available[static_cast<std::size_t>(gs::Overlay::Regions)]);
    // Saved and loaded back with no warning.
    nlohmann::json j = gs::inspector::stateToJson(s.value());
    gs::ui::InspectorState back;
    std::vector<std::string> warnings;
    gs::inspector::stateFromJson(j, back, warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    EXPECT_EQ(back.panes[0].method, "dummy");
    EXPECT_EQ(back.panes[0].settings.sdf.res, 40);
    // Copy as command: the method, its keys, the overlays render has.
    auto font = gs::Font::load(gs::test::fontPath("OpenSans-Regular.ttf"));
    ASSERT_TRUE(font.ok()) << font.error();
    std::string cmd = gs::inspector::renderCommand(s.value(), 0, *font.value(), 300, 100, available);
    EXPECT_NE(cmd.find("--method dummy "), std::string::npos) << cmd;
    EXPECT_NE(cmd.find("--set sdf.res=40 --set sdf.spread=4 "), std::string::npos) << cmd;
    EXPECT_EQ(cmd.find("sdf.step"), std::string::npos) << cmd;
    EXPECT_NE(cmd.find("--overlay error "), std::string::npos) << cmd;
}

TEST(AddingAMethod, TheChartRunMeasuresItLikeTheMethodItCopies) {
    GS_REQUIRE_GPU();
    DummyMethod dummy;
    auto font = gs::Font::load(gs::test::fontPath("OpenSans-Regular.ttf"));
    ASSERT_TRUE(font.ok()) << font.error();
    gs::inspector::ChartRunOptions o;
    gs::Settings coarse;
    ASSERT_TRUE(gs::applySetting(coarse, "sdf.res=32").ok());
    o.variants = {{"dummy", coarse}, {"sdf", coarse}};
    o.sizesPx = {24};
    o.glyphs = "aHg";
    o.benchWidth = 256, o.benchHeight = 128, o.benchWarmup = 0, o.benchFrames = 1;
    auto run = gs::inspector::ChartRun::create(font.value(), 0, o, gs::currentDeviceInfo(), "test");
    ASSERT_TRUE(run.ok()) << run.error();
    while (run.value()->step()) {
    }
    ASSERT_TRUE(run.value()->error().empty()) << run.value()->error();
    const nlohmann::json& q = run.value()->quality()["results"];
    auto find = [&](const nlohmann::json& results, const std::string& method) {
        return std::find_if(results.begin(), results.end(), [&](const auto& r) { return r["method"] == method; });
    };
    auto d = find(q, "dummy"), sdf = find(q, "sdf");
    ASSERT_NE(d, q.end());
    ASSERT_NE(sdf, q.end());
    EXPECT_EQ((*d)["label"], "Dummy 32");
    EXPECT_EQ((*d)["params"]["sdf.res"], 32);
    EXPECT_GT((*d)["rmse_mean"].get<double>(), 0.0);
    // The same builder and shader: the same pixels, the same figures.
    EXPECT_EQ((*d)["rmse_mean"].get<double>(), (*sdf)["rmse_mean"].get<double>());
    const nlohmann::json& b = run.value()->bench()["results"];
    EXPECT_NE(find(b, "dummy"), b.end());
    auto label = gs::Font::load(gs::test::fontPath("OpenSans-Regular.ttf"));
    auto chart = run.value()->chart(*label.value(), gs::ChartStyle{});
    EXPECT_TRUE(chart.ok()) << chart.error();
}

TEST(AddingAMethod, ItsRowsStagesKeyItsCachedFields) {
    GS_REQUIRE_GPU();
    DummyMethod dummy;
    auto font = gs::Font::load(gs::test::fontPath("OpenSans-Regular.ttf"));
    ASSERT_TRUE(font.ok()) << font.error();
    auto layout = gs::layoutText(*font.value(), U"aHg", 24, gs::Vec2(4, 30));
    ASSERT_TRUE(layout.ok()) << layout.error();
    gs::Scene scene{font.value(), {}, 24};
    for (const auto& g : layout.value().glyphs) scene.glyphs.push_back({g.glyph, g.penPx});
    gs::BuildCache cache;
    auto fieldsBuilt = [&](const gs::Settings& s) {
        auto r = gs::createRenderer("dummy", s, &cache);
        EXPECT_TRUE(r.ok()) << r.error();
        if (!r.ok() || !r.value()->setScene(scene).ok()) return -1;
        for (const auto& st : r.value()->stats().stages)
            if (st.name == "fields") return st.built;
        return -1;
    };
    gs::Settings coarse;
    ASSERT_TRUE(gs::applySetting(coarse, "sdf.res=32").ok());
    EXPECT_EQ(fieldsBuilt(gs::Settings{}), 3);
    EXPECT_EQ(fieldsBuilt(coarse), 3) << "sdf.res is in the row's fields stage";
    EXPECT_EQ(fieldsBuilt(gs::Settings{}), 0) << "the first build's fields are reused";
}
