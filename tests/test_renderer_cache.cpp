// A renderer keeps per-glyph data between scenes (the inspector changes text without rebuilding
// every glyph). Glyph indices belong to a font, so a scene in another font must not reuse them.
// The two-stage build (prepare on a worker, upload on the GL thread) gives setScene's pixels.
#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>

#include "gpu_test_env.h"
#include "offscreen_render.h"
#include "settings.h"
#include "test_helpers.h"
#include "text_layout.h"

using namespace gs;

namespace {

Scene sceneOf(const std::shared_ptr<Font>& font, const std::u32string& text, double size) {
    auto layout = layoutText(*font, text, size, defaultOrigin(*font, size));
    EXPECT_TRUE(layout.ok()) << layout.error();
    Scene s;
    s.font = font;
    s.sizePx = size;
    for (const auto& g : layout.value().glyphs) s.glyphs.push_back({g.glyph, g.penPx});
    return s;
}

// What the renderer draws now, as RGBA8 (its scene as it stands).
std::vector<uint8_t> shot(MethodRenderer& r, int w, int h) {
    OffscreenTarget target;
    RenderRequest req;
    req.width = w;
    req.height = h;
    req.transform = imageTransform(w, h);
    auto px = renderRgba(r, target, req);
    EXPECT_TRUE(px.ok()) << px.error();
    return px.ok() ? px.value() : std::vector<uint8_t>{};
}

std::vector<uint8_t> draw(MethodRenderer& r, const Scene& scene, int w, int h) {
    auto set = r.setScene(scene);
    EXPECT_TRUE(set.ok()) << set.error();
    return shot(r, w, h);
}

}  // namespace

TEST(RendererCache, AnotherFontWithTheSameGlyphIndicesIsRebuilt) {
    GS_REQUIRE_GPU();
    auto openSans = test::loadFont("OpenSans-Regular.ttf");
    auto blankenburg = test::loadFont("Blankenburg_UNZ1A.ttf");
    ASSERT_TRUE(openSans && blankenburg);
    // The same glyph indices in both fonts: the first font's text, drawn by index in the second.
    Scene first = sceneOf(openSans, U"Hamburg", 40);
    Scene second = first;
    second.font = blankenburg;
    const int w = 220, h = 64;
    for (const MethodInfo& info : methodList()) {
        const std::string& method = info.id;
        auto reused = createRenderer(method, Settings{});
        auto fresh = createRenderer(method, Settings{});
        ASSERT_TRUE(reused.ok() && fresh.ok()) << method;
        std::vector<uint8_t> a = draw(*reused.value(), first, w, h);
        std::vector<uint8_t> b = draw(*reused.value(), second, w, h);
        std::vector<uint8_t> c = draw(*fresh.value(), second, w, h);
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
    Scene first = sceneOf(openSans, U"Hamburg", 40);
    Scene second = sceneOf(openSans, U"fonts", 32);
    const int w = 220, h = 64;
    for (const MethodInfo& info : methodList()) {
        const std::string& method = info.id;
        auto staged = createRenderer(method, Settings{});
        auto direct = createRenderer(method, Settings{});
        ASSERT_TRUE(staged.ok() && direct.ok()) << method;
        std::vector<uint8_t> before = draw(*staged.value(), first, w, h);
        Result<std::shared_ptr<PreparedScene>> prepared = makeError("not run");
        std::thread worker([&] { prepared = staged.value()->prepare(second, nullptr); });
        worker.join();
        ASSERT_TRUE(prepared.ok()) << method << ": " << prepared.error();
        EXPECT_TRUE(prepared.value()) << method << " has no CPU stage: its whole build would run on the GL thread";
        EXPECT_EQ(shot(*staged.value(), w, h), before) << method << ": prepare() changed what draw() shows";
        auto up = staged.value()->upload(second, prepared.value());
        ASSERT_TRUE(up.ok()) << method << ": " << up.error();
        EXPECT_EQ(shot(*staged.value(), w, h), draw(*direct.value(), second, w, h))
            << method << ": upload(prepare()) differs from setScene";
    }
}

TEST(HybridSelectorTiles, SplitQuadsDrawTheSamePixelsAsOneQuadPerGlyph) {
    // GS_HYBRID_SELECTOR_TILES=1 (a GPU timing experiment) draws combined shading and hybrid-error
    // as selector tiles plus SDF-only tiles. The pixels must be those of one quad per glyph, but
    // for float rounding of the interpolants across other triangles: measured at most 4 of
    // 141,440 pixels differing, by at most 3 grey levels.
    GS_REQUIRE_GPU();
    {
        // A fine field at a small size: the field's margin is under a pixel, so each glyph falls
        // back to one quad (the tiles would miss the dilated fringe).
        auto font = test::loadFont("OpenSans-Regular.ttf");
        ASSERT_TRUE(font);
        Scene scene = sceneOf(font, U"Hamburgefonstiv", 12);
        Settings fine;
        fine.hybrid.sdfRes = 256;
        unsetenv("GS_HYBRID_SELECTOR_TILES");
        auto one = createRenderer("hybrid-combined", fine);
        setenv("GS_HYBRID_SELECTOR_TILES", "1", 1);
        auto tiled = createRenderer("hybrid-combined", fine);
        unsetenv("GS_HYBRID_SELECTOR_TILES");
        ASSERT_TRUE(one.ok() && tiled.ok());
        EXPECT_EQ(draw(*one.value(), scene, 160, 36), draw(*tiled.value(), scene, 160, 36));
    }
    for (const char* fontName : {"OpenSans-Regular.ttf", "Blankenburg_UNZ1A.ttf"}) {
        auto font = test::loadFont(fontName);
        ASSERT_TRUE(font);
        for (double size : {12.0, 48.0, 160.0}) {
            Scene scene = sceneOf(font, size > 100 ? U"Wag" : U"Hamburgefonstiv", size);
            const int w = size > 100 ? 520 : 40 + static_cast<int>(9 * size), h = static_cast<int>(1.6 * size) + 16;
            // Tiles of one texel, and of at least 8 pixels (coarser levels of the same grid).
            for (const std::string method : {"hybrid-combined", "hybrid-error", "hybrid-error:8"}) {
                const std::string tilePx = method.back() == '8' ? "8" : "0";
                unsetenv("GS_HYBRID_SELECTOR_TILES");
                auto one = createRenderer(method.substr(0, method.find(':')), Settings{});
                setenv("GS_HYBRID_SELECTOR_TILES", "1", 1);
                setenv("GS_HYBRID_SELECTOR_TILE_PX", tilePx.c_str(), 1);
                auto tiled = createRenderer(method.substr(0, method.find(':')), Settings{});
                unsetenv("GS_HYBRID_SELECTOR_TILES");
                unsetenv("GS_HYBRID_SELECTOR_TILE_PX");
                ASSERT_TRUE(one.ok() && tiled.ok()) << method;
                std::vector<uint8_t> a = draw(*one.value(), scene, w, h), b = draw(*tiled.value(), scene, w, h);
                ASSERT_EQ(a.size(), b.size());
                EXPECT_EQ(tiled.value()->stats().drawCalls, 2) << method;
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
