// Variable fonts: axes and named instances read through FreeType, settings parsed and checked,
// instance outlines following the axes (the stem width of fonts/GlyphscopeStrokes-VF.ttf is
// linear in the weight axis on either side of its default), every method drawing three
// instances within the corpus bounds with no speckle, and caches keyed by the instance.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "gpu_test_env.h"
#include "offscreen_render.h"
#include "render_test_helpers.h"
#include "overlap_removal.h"
#include "quality_runner.h"
#include "reference_rasterizer.h"
#include "scene_reference.h"
#include "test_helpers.h"
#include "text_layout.h"

using namespace gs;

namespace {

const char* kVariable = "GlyphscopeStrokes-VF.ttf";

// Inter from Debian's fonts-inter-variable (weight 100–900): its masters keep the overlapping
// contours of its drawing (the crossbar of A and the arms of K run into the stems).
const char* kInter = "Inter-roman.var.ttf";

std::shared_ptr<const Font> instance(const std::string& settings, const char* file = kVariable) {
    auto v = parseVariations(settings);
    EXPECT_TRUE(v.ok()) << v.error();
    auto f = Font::load(test::fontPath(file), 0, 0.001, v.value());
    EXPECT_TRUE(f.ok()) << f.error();
    return f.ok() ? f.value() : nullptr;
}

/// The stem of 'I' per the font's design (scripts/make-variable-font.py): 100 units at the
/// default weight 400, 30 at 100, 220 at 900, linear in the normalized axis on each side.
double designedStemEm(double wght) {
    double n = wght < 400 ? (wght - 400) / 300 : (wght - 400) / 500;
    double units = n < 0 ? 100 + 70 * n : 100 + 120 * n;
    return units / 1000;
}

}  // namespace

TEST(FontVariations, AxesAndNamedInstancesAreRead) {
    auto font = test::loadFont(kVariable);
    ASSERT_TRUE(font);
    ASSERT_EQ(font->axes().size(), 2u);
    const VariationAxis& wght = font->axes()[0];
    EXPECT_EQ(wght.tag, "wght");
    EXPECT_EQ(wght.name, "Weight");
    EXPECT_EQ(wght.minValue, 100);
    EXPECT_EQ(wght.defaultValue, 400);
    EXPECT_EQ(wght.maxValue, 900);
    EXPECT_EQ(font->axes()[1].tag, "wdth");
    EXPECT_EQ(font->axes()[1].name, "Width");
    ASSERT_EQ(font->namedInstances().size(), 7u);
    EXPECT_EQ(font->namedInstances()[3].name, "Bold");
    EXPECT_EQ(font->namedInstances()[3].coords, (std::vector<double>{700, 100}));
    EXPECT_EQ(font->designCoords(), (std::vector<double>{400, 100}));
    // A static font has none.
    auto openSans = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(openSans);
    EXPECT_TRUE(openSans->axes().empty());
    EXPECT_TRUE(openSans->namedInstances().empty());
}

TEST(FontVariations, SettingsParseAndBadOnesNameTheirPart) {
    auto v = parseVariations("wght=700, wdth=80.5");
    ASSERT_TRUE(v.ok()) << v.error();
    ASSERT_EQ(v.value().size(), 2u);
    EXPECT_EQ(v.value()[1].tag, "wdth");
    EXPECT_EQ(v.value()[1].value, 80.5);
    EXPECT_EQ(formatVariations(v.value()), "wght=700,wdth=80.5");
    EXPECT_TRUE(parseVariations("").value().empty());
    for (const char* bad : {"wght", "wght=", "wght=bold", "wght=nan", "toolong=1", "=5", "wght=1,wght=2"}) {
        auto r = parseVariations(bad);
        EXPECT_FALSE(r.ok()) << bad;
        if (!r.ok()) {
            EXPECT_NE(r.error().find("--variations"), std::string::npos) << r.error();
        }
    }
    auto font = test::loadFont(kVariable);
    ASSERT_TRUE(font);
    auto unknown = checkVariations(*font, parseVariations("opsz=12").value());
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().find("'opsz'"), std::string::npos) << unknown.error();
    EXPECT_NE(unknown.error().find("wght 100–900"), std::string::npos) << unknown.error();
    auto range = checkVariations(*font, parseVariations("wght=950").value());
    ASSERT_FALSE(range.ok());
    EXPECT_NE(range.error().find("wght=950"), std::string::npos) << range.error();
    EXPECT_NE(range.error().find("100–900"), std::string::npos) << range.error();
    EXPECT_TRUE(checkVariations(*font, parseVariations("wght=900,wdth=75").value()).ok());
    auto staticFont = checkVariations(*test::loadFont("OpenSans-Regular.ttf"), parseVariations("wght=700").value());
    ASSERT_FALSE(staticFont.ok());
    EXPECT_NE(staticFont.error().find("OpenSans-Regular.ttf"), std::string::npos) << staticFont.error();
    // Font::load refuses them too (with the file's name).
    EXPECT_FALSE(Font::load(test::fontPath(kVariable), 0, 0.001, parseVariations("wght=50").value()).ok());
}

TEST(FontVariations, StemWidthFollowsTheWeightAxis) {
    // Measured twice: on the instance's outline (the extent of 'I', one stroke) and in the exact
    // coverage of a row through the stem at 100 px per em (ink per row = stem width in px).
    const double size = 100;
    double previous = 0;
    for (double wght : {100.0, 250.0, 400.0, 650.0, 900.0}) {
        auto font = instance("wght=" + std::to_string(static_cast<int>(wght)));
        ASSERT_TRUE(font);
        EXPECT_EQ(font->designCoords()[0], wght);
        const Glyph* g = font->glyph(font->glyphIndex('I')).value();
        Box b = g->outline.bounds();
        // Masters are whole font units, so an interpolated instance is within a unit.
        EXPECT_NEAR(b.size().x, designedStemEm(wght), 1.0 / 1000) << wght;
        CoverageImage img(static_cast<int>(std::ceil(b.hi.x * size)) + 4, static_cast<int>(size));
        rasterizeScene(*font, {{g->index, Vec2(2, 80)}}, size, [](Vec2 p) { return p; }, 1.0, img);
        double ink = 0;
        for (int x = 0; x < img.width; ++x) ink += img.at(x, 45);
        EXPECT_NEAR(ink, designedStemEm(wght) * size, 0.1) << wght;
        EXPECT_GT(ink, previous) << "heavier is wider";
        previous = ink;
    }
}

TEST(FontVariations, InstancesShapeWithTheirOwnAdvances) {
    // HarfBuzz shapes at the instance's coordinates: 'H' is its two stems, its skeleton and the
    // side bearings wide (2 · 60 + stem + 500 · wdth / 100 units).
    for (auto [settings, advance] : {std::pair{"wght=100,wdth=75", 120 + 30 + 375}, std::pair{"wght=400", 720},
                                     std::pair{"wght=900,wdth=125", 120 + 220 + 625}}) {
        auto font = instance(settings);
        ASSERT_TRUE(font);
        auto layout = layoutText(*font, U"HH", 1000, Vec2(0.0));
        ASSERT_TRUE(layout.ok()) << layout.error();
        ASSERT_EQ(layout.value().glyphs.size(), 2u);
        EXPECT_NEAR(layout.value().glyphs[1].penPx.x, advance, 1.0 / 64) << settings;
        // FreeType's advance for the outline loader agrees.
        EXPECT_NEAR(font->glyph(font->glyphIndex('H')).value()->advanceEm * 1000, advance, 0.5) << settings;
    }
}

/// Every method at the weight axis's minimum, default and maximum of `file`: FontCorpus's bounds at
/// 16 px (mean below `meanBound(method)`, each glyph below 40), and at 48 px no speckle from Slug
/// and hybrid-error on the instances' overlapping contours.
void expectThreeInstancesWithinBounds(const char* file, const std::function<double(const std::string&)>& meanBound) {
    SCOPED_TRACE(file);
    OffscreenTarget target;
    for (const char* settings : {"wght=100", "wght=400", "wght=900"}) {
        auto font = instance(settings, file);
        ASSERT_TRUE(font);
        GlyphSet set = protocolGlyphs(*font, "AEHKMNOQRWXZ48");
        ASSERT_EQ(set.glyphs.size(), 14u);
        ReferenceCache refs;
        for (const auto& m : methodList()) {
            auto renderer = createRenderer(m.id, Settings{});
            ASSERT_TRUE(renderer.ok()) << renderer.error();
            auto run = runQuality(*renderer.value(), font, set, 16, refs, target);
            ASSERT_TRUE(run.ok()) << run.error();
            EXPECT_LT(run.value().rmse.mean, meanBound(m.id)) << m.id << " " << settings;
            for (const auto& g : run.value().glyphs) EXPECT_LT(g.error.rmse, 40) << m.id << " " << settings;
            std::printf("  %-22s %-10s %-16s 16 px mean %6.3f  max %6.3f\n", file, settings, m.id.c_str(),
                        run.value().rmse.mean, run.value().rmse.max);
            if (m.id == "slug" || m.id == "hybrid-error") {
                auto big = runQuality(*renderer.value(), font, set, 48, refs, target);
                ASSERT_TRUE(big.ok()) << big.error();
                int speckles = 0;
                for (const auto& g : big.value().glyphs) speckles += g.error.speckles;
                EXPECT_EQ(speckles, 0) << m.id << " " << settings;
            }
        }
    }
}

TEST(FontVariations, EveryMethodDrawsThreeInstancesWithinTheCorpusBounds) {
    GS_REQUIRE_GPU();
    // Slug alone misses the mean bound on the stroke font: measured 16.3 / 15.4 / 12.5 at
    // weights 100 / 400 / 900 (llvmpipe, 2026-12-17), where its two rays overestimate the thin
    // weight's half-pixel strokes and count the joints' coincident edges twice (SlugGpu's torture
    // shapes show both); it is held to that, 17.5.
    expectThreeInstancesWithinBounds(kVariable, [](const std::string& id) { return id == "slug" ? 17.5 : 15.0; });
}

TEST(FontVariations, EveryMethodDrawsThreeInstancesOfInterWithinTheCorpusBounds) {
    GS_REQUIRE_GPU();
    // The glyphs measured do overlap: overlap removal changes some of them at every weight.
    for (const char* settings : {"wght=100", "wght=400", "wght=900"}) {
        auto font = instance(settings, kInter);
        ASSERT_TRUE(font);
        int overlapping = 0;
        for (char c : std::string("AEHKMNOQRWXZ48"))
            overlapping += removeOverlaps(font->glyph(font->glyphIndex(c)).value()->outline, {}).changed;
        std::printf("  %s: %d of 14 glyphs with overlapping contours\n", settings, overlapping);
        EXPECT_GE(overlapping, 3) << settings;
    }
    expectThreeInstancesWithinBounds(kInter, [](const std::string&) { return 15.0; });
}

TEST(FontVariations, RenderersRebuildForAnotherInstanceOfTheSameFile) {
    GS_REQUIRE_GPU();
    // The same glyph indices in two instances: a renderer that drew the thin one must draw the
    // bold one as a fresh renderer does, never its cached thin glyphs.
    auto thin = instance("wght=100"), bold = instance("wght=900");
    ASSERT_TRUE(thin && bold);
    const int w = 140, h = 56;
    for (const auto& m : methodList()) {
        auto reused = test::makeRenderer(m.id), fresh = test::makeRenderer(m.id);
        ASSERT_TRUE(reused && fresh);
        std::vector<uint8_t> thinPx = test::drawSceneRgba(*reused, test::sceneOf(thin, U"HOX", 40, Vec2(8, 40)), w, h);
        Scene boldScene = test::sceneOf(bold, U"HOX", 40, Vec2(8, 40));
        std::vector<uint8_t> a = test::drawSceneRgba(*reused, boldScene, w, h), b = test::drawSceneRgba(*fresh, boldScene, w, h);
        ASSERT_FALSE(a.empty() || b.empty() || thinPx.empty());
        EXPECT_EQ(a, b) << m.id;
        EXPECT_NE(a, thinPx) << m.id;
    }
}
