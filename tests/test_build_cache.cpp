// The build cache (core/gl/build_cache.h): a parameter change rebuilds only the stages whose
// inputs it changed, going back to an earlier setting reuses what that built, and the pixels
// are always those of a build from scratch.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "build_cache.h"
#include "gpu_test_env.h"
#include "render_test_helpers.h"
#include "test_helpers.h"

using namespace gs;

namespace {

struct Built {
    MethodStats stats;
    std::vector<uint8_t> rgba;
};

// A new renderer of `method` with `s` (through `cache` when given), its scene set, drawn.
Built build(const std::string& method, const Settings& s, BuildCache* cache, const Scene& scene) {
    Built b;
    auto r = test::makeRenderer(method, s, cache);
    if (!r) return b;
    auto set = r->setScene(scene);
    EXPECT_TRUE(set.ok()) << method << ": " << set.error();
    b.stats = r->stats();
    b.rgba = test::drawRgba(*r, 220, 48);
    return b;
}

// Items of stage `name` made anew (-1: the build has no such stage).
int built(const Built& b, const std::string& name) {
    for (const auto& s : b.stats.stages)
        if (s.name == name) return s.built;
    return -1;
}
int reused(const Built& b, const std::string& name) {
    for (const auto& s : b.stats.stages)
        if (s.name == name) return s.reused;
    return -1;
}

Settings with(const std::string& assignment) {
    Settings s;
    auto r = applySetting(s, assignment);
    EXPECT_TRUE(r.ok()) << r.error();
    return s;
}

struct Change {
    Built before, after;
};

// `method` built with the defaults, then with `assignment`, both through `cache`; the changed
// build must draw what a build from scratch of the same settings draws.
Change change(const std::string& method, const std::string& assignment, BuildCache& cache, const Scene& scene) {
    Change c{build(method, Settings{}, &cache, scene), build(method, with(assignment), &cache, scene)};
    EXPECT_EQ(c.after.rgba, build(method, with(assignment), nullptr, scene).rgba)
        << method << ", " << assignment << ": a cached build draws what a build from scratch draws";
    return c;
}

// Another valid value of `spec` than the default's, far from it so that the change shows: the
// next choice; auto for a number that may be auto; else the lowest value (the highest where the
// default is the lowest).
std::string otherValue(const ParamSpec& spec) {
    const double d = spec.read(Settings{});
    if (spec.kind == ParamKind::Choice) return spec.choices[(static_cast<std::size_t>(d) + 1) % spec.choices.size()];
    if (spec.orAuto && d != 0) return "auto";
    return spec.format(d != spec.lo ? spec.lo : spec.hi);
}

}  // namespace

TEST(BuildCache, AHybridThetaChangeRebuildsNoSdfAndGoingBackRebuildsNothing) {
    GS_REQUIRE_GPU();
    Scene scene = test::sceneOf("OpenSans-Regular.ttf", U"Hamburg", 24);
    ASSERT_TRUE(scene.font);
    const int glyphs = 7;
    BuildCache cache;
    // θmax moves the corners: new regions over the same SDFs, the same programs.
    Change theta = change("hybrid-combined", "hybrid.theta_max=120", cache, scene);
    const Built& first = theta.before;
    EXPECT_EQ(built(first, "sdf"), glyphs);
    EXPECT_EQ(built(first, "regions"), glyphs);
    EXPECT_GT(built(first, "program"), 0);
    EXPECT_EQ(built(theta.after, "sdf"), 0);
    EXPECT_EQ(reused(theta.after, "sdf"), glyphs);
    EXPECT_EQ(built(theta.after, "regions"), glyphs);
    EXPECT_EQ(built(theta.after, "program"), 0);
    // Back to 170: everything comes from the cache, and the same pixels as the first build.
    Built back = build("hybrid-combined", Settings{}, &cache, scene);
    for (const char* stage : {"sdf", "regions", "bands", "program"}) EXPECT_EQ(built(back, stage), 0) << stage;
    EXPECT_EQ(back.rgba, first.rgba);
    // Another hybrid shares the SDFs (its regions are its own).
    Built stencil = build("hybrid-stencil", Settings{}, &cache, scene);
    EXPECT_EQ(built(stencil, "sdf"), 0);
    EXPECT_EQ(built(stencil, "regions"), glyphs);
    // Without a cache every stage is built.
    Built fresh = build("hybrid-combined", Settings{}, nullptr, scene);
    EXPECT_EQ(built(fresh, "sdf"), glyphs);
    EXPECT_EQ(fresh.rgba, first.rgba);
}

TEST(BuildCache, AStepOrAaChangeRebuildsNoCpuData) {
    GS_REQUIRE_GPU();
    Scene scene = test::sceneOf("OpenSans-Regular.ttf", U"Hamburg", 24);
    ASSERT_TRUE(scene.font);
    BuildCache cache;
    // sdf.step is a shader define: the fields stay, a program is compiled.
    Change step = change("sdf", "sdf.step=smooth", cache, scene);
    EXPECT_EQ(built(step.before, "fields"), 7);
    EXPECT_EQ(built(step.after, "fields"), 0);
    EXPECT_EQ(built(step.after, "program"), 1);
    EXPECT_NE(step.after.rgba, step.before.rgba) << "the step changed the pixels";
    // slug.aa between avg and wa changes only the shader; ss widens the bands: new bands.
    Change aa = change("slug", "slug.aa=wa", cache, scene);
    EXPECT_EQ(built(aa.before, "bands"), 1);
    EXPECT_EQ(built(aa.after, "bands"), 0);
    EXPECT_EQ(reused(aa.after, "bands"), 1);
    EXPECT_GT(built(aa.after, "program"), 0);
    Built ss = build("slug", with("slug.aa=ss"), &cache, scene);
    EXPECT_EQ(built(ss, "bands"), 1);
    // atlas.mipmaps is the upload's: the same bitmaps, mipmapped.
    Change mipmaps = change("atlas", "atlas.mipmaps=on", cache, scene);
    EXPECT_EQ(built(mipmaps.before, "bitmaps"), 7);
    EXPECT_EQ(built(mipmaps.after, "bitmaps"), 0);
    EXPECT_EQ(reused(mipmaps.after, "bitmaps"), 7);
    // A key a stage reads rebuilds it: msdf.angle remakes the fields.
    build("msdf", Settings{}, &cache, scene);
    Built angle = build("msdf", with("msdf.angle=150"), &cache, scene);
    EXPECT_EQ(built(angle, "fields"), 7);
}

TEST(BuildCache, ProgramsAreKeptBySourceAndDefines) {
    GS_REQUIRE_GPU();
    BuildCache cache;
    bool reused = true;
    auto a = cache.program("sdf.vert", "sdf.frag", {}, reused);
    ASSERT_TRUE(a.ok()) << a.error();
    EXPECT_FALSE(reused);
    auto b = cache.program("sdf.vert", "sdf.frag", {}, reused);
    ASSERT_TRUE(b.ok());
    EXPECT_TRUE(reused);
    EXPECT_EQ(a.value()->get(), b.value()->get());
    auto c = cache.program("sdf.vert", "sdf.frag", {"SMOOTH_STEP"}, reused);
    ASSERT_TRUE(c.ok());
    EXPECT_FALSE(reused);
    EXPECT_NE(c.value()->get(), a.value()->get());
    EXPECT_FALSE(cache.program("sdf.vert", "nosuch.frag", {}, reused).ok());
}

TEST(BuildCache, TheOldestEntriesGoPastTheBudget) {
    BuildCache cache(100);
    auto value = [](int v) { return std::make_shared<const int>(v); };
    cache.store("a", value(1), 40, nullptr);
    cache.store("b", value(2), 40, nullptr);
    ASSERT_TRUE(cache.find<int>("a"));  // a is now the most recent
    cache.store("c", value(3), 40, nullptr);
    EXPECT_FALSE(cache.find<int>("b")) << "the least recently used goes first";
    ASSERT_TRUE(cache.find<int>("a"));
    EXPECT_EQ(*cache.find<int>("c"), 3);
    EXPECT_EQ(cache.entries(), 2u);
    EXPECT_EQ(cache.bytes(), 80u);
}

TEST(BuildCache, EveryKeyOfAMethodIsReadByOneOfItsStages) {
    for (const auto& m : methodList()) {
        std::set<std::string> staged;
        for (const auto& st : m.stages)
            for (const auto& k : st.params) {
                staged.insert(k);
                EXPECT_NE(std::find(m.params.begin(), m.params.end(), k), m.params.end())
                    << m.id << ": stage " << st.name << " reads " << k << ", which the method does not";
            }
        for (const auto& k : m.params) EXPECT_TRUE(staged.count(k)) << m.id << ": no stage reads " << k;
        EXPECT_FALSE(stageKey(m.id, m.stages.front().name, Settings{}).empty()) << m.id;
    }
    EXPECT_EQ(stageKey("hybrid-combined", "sdf", with("hybrid.sdf_res=32")), "sdf|hybrid.sdf_res=32");
    EXPECT_EQ(stageKey("hybrid-error", "sdf", Settings{}), stageKey("hybrid-tiles", "sdf", Settings{}));
}

// The method table's stage rows decide what a cached build reuses: a key missing from the stage
// that reads it would reuse a stale result. Every key of every method, changed alone after a
// build of the defaults filled the cache, must draw what a build from scratch draws; so too from
// slug.aa=exact, whose bands read more (the growth, and the overlap removal under the fill rule).
// The strokes font's contours overlap where strokes join, so the fill rule shows.
TEST(BuildCache, EveryKeyChangedAloneDrawsWhatABuildFromScratchDraws) {
    GS_REQUIRE_GPU();
    auto font = Font::load(test::fontPath("GlyphscopeStrokes-VF.ttf"));
    ASSERT_TRUE(font.ok()) << font.error();
    Scene scene = test::sceneOf(font.value(), U"HOA", 24);
    for (const std::string base : {"", "slug.aa=exact"})
        for (const auto& m : methodList()) {
            const std::string baseKey = base.substr(0, base.find('='));
            if (!base.empty() && std::find(m.params.begin(), m.params.end(), baseKey) == m.params.end()) continue;
            Settings from = base.empty() ? Settings{} : with(base);
            BuildCache cache;
            Built first = build(m.id, from, &cache, scene);
            ASSERT_FALSE(first.rgba.empty()) << m.id;
            for (const auto& key : m.params) {
                const ParamSpec* spec = findParam(key);
                ASSERT_TRUE(spec) << key;
                if (key == baseKey) continue;
                const std::string assignment = key + "=" + otherValue(*spec);
                Settings changed = from;
                ASSERT_TRUE(applySetting(changed, assignment).ok()) << assignment;
                Built cached = build(m.id, changed, &cache, scene);
                Built fresh = build(m.id, changed, nullptr, scene);
                EXPECT_EQ(cached.rgba, fresh.rgba) << m.id << " " << base << " " << assignment;
                // And back: the first build's entries are still its own.
                EXPECT_EQ(build(m.id, from, &cache, scene).rgba, first.rgba) << m.id << " " << base << " after " << assignment;
            }
        }
}

// Glyph indices are per font: another instance of a variable font, or another cubic tolerance,
// is another Font and builds its own fields, bands and regions.
TEST(BuildCache, InstancesAndTolerancesAreTheirOwnEntries) {
    GS_REQUIRE_GPU();
    auto load = [](const std::string& variations, double tol) -> std::shared_ptr<const Font> {
        auto v = parseVariations(variations);
        EXPECT_TRUE(v.ok()) << v.error();
        auto f = Font::load(test::fontPath("GlyphscopeStrokes-VF.ttf"), 0, tol, v.value());
        EXPECT_TRUE(f.ok()) << f.error();
        return f.ok() ? f.value() : nullptr;
    };
    auto thin = load("wght=100", 0.001), bold = load("wght=900", 0.001), coarse = load("wght=900", 0.05);
    ASSERT_TRUE(thin && bold && coarse);
    for (const char* method : {"sdf", "slug", "hybrid-combined"}) {
        BuildCache cache;
        const std::string stage = std::string(method) == "slug" ? "bands" : std::string(method) == "sdf" ? "fields" : "sdf";
        Built a = build(method, Settings{}, &cache, test::sceneOf(thin, U"HOX", 40));
        for (const auto& font : {bold, coarse}) {
            Scene scene = test::sceneOf(font, U"HOX", 40);
            Built cached = build(method, Settings{}, &cache, scene);
            EXPECT_EQ(reused(cached, stage), 0) << method;
            EXPECT_GT(built(cached, stage), 0) << method;
            EXPECT_EQ(cached.rgba, build(method, Settings{}, nullptr, scene).rgba) << method;
            EXPECT_NE(cached.rgba, a.rgba) << method;
        }
        // The same Font object again: all reused.
        Built again = build(method, Settings{}, &cache, test::sceneOf(thin, U"HOX", 40));
        EXPECT_EQ(built(again, stage), 0) << method;
        EXPECT_EQ(again.rgba, a.rgba) << method;
    }
}
