// A renderer keeps per-glyph data between scenes (the inspector changes text without rebuilding
// every glyph). Glyph indices belong to a font, so a scene in another font must not reuse them.
// The two-stage build (prepare on a worker, upload on the GL thread) gives setScene's pixels.
#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>

#include <glm/gtc/matrix_transform.hpp>

#include "gpu_test_env.h"
#include "render_test_helpers.h"
#include "settings.h"
#include "test_helpers.h"

using namespace gs;

TEST(RendererCache, AnotherFontWithTheSameGlyphIndicesIsRebuilt) {
    GS_REQUIRE_GPU();
    auto openSans = test::loadFont("OpenSans-Regular.ttf");
    auto blankenburg = test::loadFont("Blankenburg_UNZ1A.ttf");
    ASSERT_TRUE(openSans && blankenburg);
    // The same glyph indices in both fonts: the first font's text, drawn by index in the second.
    Scene first = test::sceneOf(openSans, U"Hamburg", 40);
    Scene second = first;
    second.font = blankenburg;
    const int w = 220, h = 64;
    for (const MethodInfo& info : methodList()) {
        const std::string& method = info.id;
        auto reused = test::makeRenderer(method), fresh = test::makeRenderer(method);
        ASSERT_TRUE(reused && fresh) << method;
        std::vector<uint8_t> a = test::drawSceneRgba(*reused, first, w, h);
        std::vector<uint8_t> b = test::drawSceneRgba(*reused, second, w, h);
        std::vector<uint8_t> c = test::drawSceneRgba(*fresh, second, w, h);
        ASSERT_EQ(b.size(), c.size());
        int differing = 0;
        for (std::size_t i = 0; i < b.size(); i += 4) differing += b[i] != c[i];
        EXPECT_EQ(differing, 0) << method << ": the second font drawn with the first font's glyph data";
        int changed = 0;
        for (std::size_t i = 0; i < a.size(); i += 4) changed += a[i] != b[i];
        EXPECT_GT(changed, 100) << method << ": the two fonts' glyphs should differ";
    }
}

TEST(RendererStages, PrepareOnAWorkerThenUploadMatchesSetSceneForEveryMethod) {
    // The inspector builds off its GL thread: prepare() on a worker while the renderer still
    // draws its last scene, upload() on the GL thread. Every method has a CPU stage; the last
    // scene's image must not change while the next is prepared, and the uploaded result must be
    // setScene's, pixel for pixel.
    GS_REQUIRE_GPU();
    auto openSans = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(openSans);
    Scene first = test::sceneOf(openSans, U"Hamburg", 40);
    Scene second = test::sceneOf(openSans, U"fonts", 32);
    const int w = 220, h = 64;
    for (const MethodInfo& info : methodList()) {
        const std::string& method = info.id;
        auto staged = test::makeRenderer(method), direct = test::makeRenderer(method);
        ASSERT_TRUE(staged && direct) << method;
        std::vector<uint8_t> before = test::drawSceneRgba(*staged, first, w, h);
        Result<std::shared_ptr<PreparedScene>> prepared = makeError("not run");
        std::thread worker([&] { prepared = staged->prepare(second, nullptr); });
        worker.join();
        ASSERT_TRUE(prepared.ok()) << method << ": " << prepared.error();
        EXPECT_TRUE(prepared.value()) << method << " has no CPU stage: its whole build would run on the GL thread";
        EXPECT_EQ(test::drawRgba(*staged, w, h), before) << method << ": prepare() changed what draw() shows";
        auto up = staged->upload(second, prepared.value());
        ASSERT_TRUE(up.ok()) << method << ": " << up.error();
        EXPECT_EQ(test::drawRgba(*staged, w, h), test::drawSceneRgba(*direct, second, w, h))
            << method << ": upload(prepare()) differs from setScene";
    }
}

namespace {

/// A build that was cancelled before it started.
class CancelledBuild : public BuildProgress {
public:
    void report(const char*, double) override {}
    bool cancelled() const override { return true; }
};

}  // namespace

TEST(RendererStages, UploadChecksWhatItIsGiven) {
    // The checks every two-stage renderer shares (core/gl/method_renderer.h StagedRenderer,
    // core/gl/glyph_store.h): another renderer's prepared scene is refused with an error, none is
    // setScene(), a cancelled build stops with an error, and a prepared scene that counted on
    // glyphs the renderer has dropped since (here by a scene in another font in between, which
    // breaks prepare()'s contract on purpose) is built again whole: it draws what a fresh
    // renderer draws.
    GS_REQUIRE_GPU();
    auto openSans = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(openSans);
    Scene first = test::sceneOf(openSans, U"Ham", 24), again = test::sceneOf(openSans, U"Hamm", 24);
    // The first scene's glyph indices in another font: a scene of it drops the first font's glyphs.
    Scene other = first;
    other.font = test::loadFont("Blankenburg_UNZ1A.ttf");
    ASSERT_TRUE(other.font);
    const int w = 80, h = 32;
    for (const MethodInfo& info : methodList()) {
        const std::string& method = info.id;
        const std::string otherMethod = method == "slug" ? "atlas" : "slug";
        auto r = createRenderer(method, Settings{});
        auto stranger = createRenderer(otherMethod, Settings{});
        auto fresh = createRenderer(method, Settings{});
        ASSERT_TRUE(r.ok() && stranger.ok() && fresh.ok()) << method;

        auto foreign = stranger.value()->prepare(first, nullptr);
        ASSERT_TRUE(foreign.ok()) << otherMethod << ": " << foreign.error();
        auto refused = r.value()->upload(first, foreign.value());
        ASSERT_FALSE(refused.ok()) << method << " took " << otherMethod << "'s prepared scene";
        EXPECT_EQ(refused.error(), method + ": upload() was given another renderer's prepared scene.");

        CancelledBuild cancel;
        auto cancelled = r.value()->prepare(first, &cancel);
        ASSERT_FALSE(cancelled.ok()) << method << " finished a cancelled build";
        EXPECT_EQ(cancelled.error(), method + ": the build was cancelled.");

        ASSERT_TRUE(r.value()->upload(first, nullptr).ok()) << method;
        EXPECT_EQ(test::drawRgba(*r.value(), w, h), test::drawSceneRgba(*fresh.value(), first, w, h)) << method << ": upload(null) is not setScene";

        auto stale = r.value()->prepare(again, nullptr);  // counts on first's glyphs
        ASSERT_TRUE(stale.ok()) << method << ": " << stale.error();
        ASSERT_TRUE(r.value()->setScene(other).ok()) << method;
        auto up = r.value()->upload(again, stale.value());
        ASSERT_TRUE(up.ok()) << method << ": " << up.error();
        EXPECT_EQ(test::drawRgba(*r.value(), w, h), test::drawSceneRgba(*fresh.value(), again, w, h))
            << method << ": a prepared scene that counted on dropped glyphs drew something else";
    }
}

namespace {

/// A renderer made with GS_HYBRID_SELECTOR_TILES and GS_HYBRID_SELECTOR_TILE_PX set to the
/// given values (null: unset), both unset again after.
Result<std::unique_ptr<MethodRenderer>> withSelectorTiles(const std::string& method, const Settings& settings,
                                                          const char* tiles, const char* tilePx) {
    if (tiles) setenv("GS_HYBRID_SELECTOR_TILES", tiles, 1);
    if (tilePx) setenv("GS_HYBRID_SELECTOR_TILE_PX", tilePx, 1);
    auto r = createRenderer(method, settings);
    unsetenv("GS_HYBRID_SELECTOR_TILES");
    unsetenv("GS_HYBRID_SELECTOR_TILE_PX");
    return r;
}

}  // namespace

TEST(HybridSelectorTiles, SplitQuadsDrawTheSamePixelsAsOneQuadPerGlyph) {
    // Selector tiles (hybrid-error's default where a texel covers 1.5 px or more; either method
    // at every size with GS_HYBRID_SELECTOR_TILES=1) draw combined shading and hybrid-error as
    // selector tiles plus SDF-only tiles. The pixels must be those of one quad per glyph
    // (GS_HYBRID_SELECTOR_TILES=0), but for float rounding of the interpolants across other
    // triangles: measured at most 4 of 141,440 pixels differing, by at most 3 grey levels.
    GS_REQUIRE_GPU();
    {
        // A fine field at a small size: the field's margin is under a pixel, so each glyph falls
        // back to one quad (the tiles would miss the dilated fringe).
        Scene scene = test::sceneOf("OpenSans-Regular.ttf", U"Hamburgefonstiv", 12);
        ASSERT_TRUE(scene.font);
        Settings fine;
        fine.hybrid.sdfRes = 256;
        auto one = withSelectorTiles("hybrid-combined", fine, "0", nullptr);
        auto tiled = withSelectorTiles("hybrid-combined", fine, "1", nullptr);
        ASSERT_TRUE(one.ok() && tiled.ok());
        EXPECT_EQ(test::drawSceneRgba(*one.value(), scene, 160, 36), test::drawSceneRgba(*tiled.value(), scene, 160, 36));
        EXPECT_EQ(tiled.value()->stats().drawCalls, 1);
    }
    struct Variant {
        const char* method;
        const char* tiles;   // GS_HYBRID_SELECTOR_TILES
        const char* tilePx;  // GS_HYBRID_SELECTOR_TILE_PX
    };
    // Forced tiles of one texel and of at least 8 pixels (coarser levels of the same grid), and
    // hybrid-error's default.
    const Variant variants[] = {{"hybrid-combined", "1", "0"},
                                {"hybrid-error", "1", "0"},
                                {"hybrid-error", "1", "8"},
                                {"hybrid-error", nullptr, nullptr}};
    for (const char* fontName : {"OpenSans-Regular.ttf", "Blankenburg_UNZ1A.ttf"}) {
        auto font = test::loadFont(fontName);
        ASSERT_TRUE(font);
        for (double size : {12.0, 48.0, 160.0}) {
            Scene scene = test::sceneOf(font, size > 100 ? U"Wag" : U"Hamburgefonstiv", size);
            const int w = size > 100 ? 520 : 40 + static_cast<int>(9 * size), h = static_cast<int>(1.6 * size) + 16;
            for (const Variant& v : variants) {
                const std::string method = std::string(v.method) + (v.tiles ? std::string(" tiles=") + v.tiles : "") +
                                           (v.tilePx ? std::string(" px=") + v.tilePx : "");
                auto one = withSelectorTiles(v.method, Settings{}, "0", nullptr);
                auto tiled = withSelectorTiles(v.method, Settings{}, v.tiles, v.tilePx);
                ASSERT_TRUE(one.ok() && tiled.ok()) << method;
                // Tiles from 16 px (a margin of 4 texels of 1/64 em reaches a pixel); by
                // default from 1.5 px a texel, 96 px.
                const bool split = v.tiles ? size >= 16 : size >= 96;
                std::vector<uint8_t> a = test::drawSceneRgba(*one.value(), scene, w, h), b = test::drawSceneRgba(*tiled.value(), scene, w, h);
                EXPECT_EQ(tiled.value()->stats().drawCalls, split ? 2 : 1) << method << " " << size << " px";
                ASSERT_EQ(a.size(), b.size());
                int worst = 0, differing = 0;
                for (std::size_t i = 0; i < a.size(); i += 4) {
                    int d = std::abs(int(a[i]) - int(b[i]));
                    worst = std::max(worst, d);
                    differing += d > 0;
                }
                EXPECT_LE(worst, 4) << method << " " << fontName << " " << size << " px";
                EXPECT_LE(differing, static_cast<int>(a.size() / 4 / 1000)) << method << " " << fontName << " " << size;
                std::printf("%s %s %g px: %d of %zu pixels differ, worst %d\n", method.c_str(), fontName, size, differing,
                            a.size() / 4, worst);
            }
        }
    }
}

TEST(HybridSelectorTiles, ViewsThatTilesCannotMatchDrawOneQuadPerGlyph) {
    // hybrid-error tiles "WagHE" at 160 px (2.5 px a texel, a margin of 12.5 px past the outline
    // box). Views where tiles would not draw the one quad's pixels draw one quad per glyph: shrunk
    // 32 times (a margin of 0.39 px, under the quad's half-pixel dilation: tiles clipped the
    // fringe, 40 pixels over 8 offsets), rotated, and in perspective (T-junctions between tiles
    // left hairline cracks: a full-ink pixel drawn empty). Each must equal one quad exactly.
    GS_REQUIRE_GPU();
    Scene scene = test::sceneOf("OpenSans-Regular.ttf", U"WagHE", 160);
    ASSERT_TRUE(scene.font);
    const int w = 820, h = 272;
    auto one = withSelectorTiles("hybrid-error", Settings{}, "0", nullptr);
    auto tiled = withSelectorTiles("hybrid-error", Settings{}, nullptr, nullptr);
    ASSERT_TRUE(one.ok() && tiled.ok());
    ASSERT_TRUE(one.value()->setScene(scene).ok());
    ASSERT_TRUE(tiled.value()->setScene(scene).ok());
    EXPECT_EQ(tiled.value()->stats().drawCalls, 2);
    std::vector<std::pair<std::string, glm::mat4>> views;
    for (int k = 0; k < 8; ++k)  // layout px scaled by 1/32 at sub-pixel offsets
        views.emplace_back("shrunk " + std::to_string(k),
                           imageTransform(w, h) * glm::translate(glm::mat4(1.0f), glm::vec3(20 + k / 8.0f, 20 + k / 8.0f, 0)) *
                               glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / 32, 1.0f / 32, 1.0f)));
    views.emplace_back("rotated", imageTransform(w, h, 17));
    views.emplace_back("tilted", cameraTransform(w, h, 35, 50, 1.6));
    for (const auto& [name, transform] : views) {
        std::vector<uint8_t> a = test::drawRgba(*one.value(), w, h, transform), b = test::drawRgba(*tiled.value(), w, h, transform);
        int ink = 0;
        for (std::size_t i = 0; i < a.size(); i += 4) ink += a[i] < 128;
        EXPECT_GT(ink, name == "tilted" || name == "rotated" ? 1000 : 10) << name << ": the text must be in view";
        EXPECT_TRUE(a == b) << name;
    }
}
