// The method table (core/method_table.h) and the renderer factory's table beside it: the same
// ids in the same order, rows that name only registry keys, and renderers that honour their
// row's debug and field views.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "gpu_test_env.h"
#include "method_renderer.h"
#include "method_table.h"

namespace {

bool contains(const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

TEST(MethodTable, TheRendererFactoryHoldsTheSameIdsInTheSameOrder) {
    std::vector<std::string> methods, renderers;
    for (const auto& m : gs::methodList()) methods.push_back(m.id);
    for (const auto& r : gs::rendererTable()) renderers.push_back(r.id);
    EXPECT_EQ(methods, renderers);
    EXPECT_EQ(std::set<std::string>(methods.begin(), methods.end()).size(), methods.size()) << "an id twice";
}

TEST(MethodTable, RowsNameRegistryKeysAndEveryKeyHasAReader) {
    std::set<std::string> read(gs::everyMethodParams().begin(), gs::everyMethodParams().end());
    for (const auto& m : gs::methodList()) {
        EXPECT_FALSE(m.thesis.empty()) << m.id;
        ASSERT_TRUE(m.label) << m.id;
        EXPECT_FALSE(m.label(gs::Settings{}).empty()) << m.id;
        for (const auto& key : m.params) {
            EXPECT_NE(gs::findParam(key), nullptr) << m.id << " reads '" << key << "', which is no registry key";
            read.insert(key);
        }
        const gs::ParamSpec* corner = gs::findParam(m.cornerKey);
        ASSERT_NE(corner, nullptr) << m.id << ": corner key '" << m.cornerKey << "'";
        EXPECT_EQ(corner->unit, "degrees") << m.id;
        // paramsOf: the row's keys and the outline's, in registry order.
        auto keys = gs::paramsOf(m.id);
        EXPECT_EQ(keys.size(), m.params.size() + gs::everyMethodParams().size()) << m.id;
        std::size_t last = 0;
        const auto& registry = gs::paramRegistry();
        for (const auto& k : keys) {
            auto at = static_cast<std::size_t>(
                std::find_if(registry.begin(), registry.end(), [&](const gs::ParamSpec& p) { return p.key == k; }) -
                registry.begin());
            EXPECT_GE(at, last) << m.id << ": " << k << " out of registry order";
            last = at;
        }
    }
    for (const auto& p : gs::paramRegistry()) EXPECT_TRUE(read.count(p.key)) << p.key << " is read by no method";
}

TEST(MethodTable, UsersOfAKeyComeFromTheRows) {
    EXPECT_TRUE(gs::usersOf("font.cubic_tolerance_em").empty());  // every method
    EXPECT_EQ(gs::usersOf("sdf.step"), (std::vector<std::string>{"sdf", "msdf", "hybrid-stencil", "hybrid-tiles",
                                                                  "hybrid-combined", "hybrid-error"}));
    // hybrid-error's regions come from measured error: it does not read the corner threshold.
    EXPECT_FALSE(contains(gs::usersOf("hybrid.theta_max"), "hybrid-error"));
    EXPECT_FALSE(contains(gs::paramsOf("hybrid-error"), "hybrid.theta_max"));
    EXPECT_TRUE(contains(gs::paramsOf("hybrid-error"), "hybrid.max_error"));
    EXPECT_EQ(gs::findMethod("msdf")->cornerKey, "msdf.angle");
    EXPECT_EQ(gs::methodLabel("slug", gs::Settings{}), "Slug");
    gs::Settings wa;
    ASSERT_TRUE(gs::applySetting(wa, "slug.aa=wa").ok());
    EXPECT_EQ(gs::methodLabel("slug", wa), "Slug + WA");
    EXPECT_EQ(gs::methodLabel("sdf", gs::Settings{}), "SDF (64 × 64)");
    EXPECT_EQ(gs::findMethod("nosuch"), nullptr);
}

TEST(MethodTable, EveryRendererHasItsRowsIdAndViews) {
    GS_REQUIRE_GPU();
    for (const auto& m : gs::methodList()) {
        auto r = gs::createRenderer(m.id, gs::Settings{});
        ASSERT_TRUE(r.ok()) << m.id << ": " << r.error();
        EXPECT_EQ(r.value()->id(), m.id);
        for (gs::DebugView v : {gs::DebugView::Regions, gs::DebugView::Cost, gs::DebugView::Bands})
            EXPECT_EQ(r.value()->supports(v), m.hasDebugView(v)) << m.id << " " << gs::debugViewName(v);
    }
    EXPECT_FALSE(gs::createRenderer("nosuch", gs::Settings{}).ok());
}
