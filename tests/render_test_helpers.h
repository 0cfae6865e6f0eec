// Drawing through a method for the GPU tests: a renderer (or a failed test), a line of text as a
// scene, one render read back as RGBA8 or grey, and two grey images' difference. The tests hold
// the bounds; nothing here decides that an image is right.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "method_renderer.h"
#include "offscreen_render.h"
#include "test_helpers.h"
#include "text_layout.h"

namespace gs::test {

/// The renderer of `method` with `s` (through `cache` when given); nullptr, and the test failed,
/// when it cannot be made.
inline std::unique_ptr<MethodRenderer> makeRenderer(const std::string& method, const Settings& s = Settings{},
                                                    BuildCache* cache = nullptr) {
    auto r = createRenderer(method, s, cache);
    if (!r.ok()) {
        ADD_FAILURE() << method << ": " << r.error();
        return nullptr;
    }
    return std::move(r.value());
}

/// `text` laid out at `sizePx` from `originPx` (text_layout.h), as a scene.
inline Scene sceneOf(const std::shared_ptr<const Font>& font, const std::u32string& text, double sizePx,
                     Vec2 originPx) {
    auto layout = layoutText(*font, text, sizePx, originPx);
    EXPECT_TRUE(layout.ok()) << layout.error();
    Scene s;
    s.font = font;
    s.sizePx = sizePx;
    if (layout.ok())
        for (const auto& g : layout.value().glyphs) s.glyphs.push_back({g.glyph, g.penPx});
    return s;
}

/// The same from docs/cli.md's default origin (8 px margin, baseline below the ascender).
inline Scene sceneOf(const std::shared_ptr<const Font>& font, const std::u32string& text, double sizePx) {
    return sceneOf(font, text, sizePx, defaultOrigin(*font, sizePx));
}

/// The same in fonts/`fontFile`; a scene without a font, and the test failed, where it does not load.
inline Scene sceneOf(const std::string& fontFile, const std::u32string& text, double sizePx) {
    std::shared_ptr<const Font> font = loadFont(fontFile);
    EXPECT_TRUE(font) << fontFile;
    return font ? sceneOf(font, text, sizePx) : Scene{};
}

/// What `r` draws now (its scene as it stands) into a w × h image under `transform`, as RGBA8,
/// top row first; empty, and the test failed, when the render fails.
inline std::vector<uint8_t> drawRgba(MethodRenderer& r, int w, int h, const glm::mat4& transform,
                                     DebugView debug = DebugView::None) {
    OffscreenTarget target;
    RenderRequest req;
    req.width = w;
    req.height = h;
    req.transform = transform;
    req.debug = debug;
    auto rgba = renderRgba(r, target, req);
    EXPECT_TRUE(rgba.ok()) << (rgba.ok() ? "" : rgba.error());
    return rgba.ok() ? rgba.value() : std::vector<uint8_t>{};
}

/// The same, upright (imageTransform(w, h)).
inline std::vector<uint8_t> drawRgba(MethodRenderer& r, int w, int h) { return drawRgba(r, w, h, imageTransform(w, h)); }

/// `scene` set on `r` (the test fails where it cannot be), then drawn upright as RGBA8.
inline std::vector<uint8_t> drawSceneRgba(MethodRenderer& r, const Scene& scene, int w, int h) {
    auto set = r.setScene(scene);
    EXPECT_TRUE(set.ok()) << (set.ok() ? "" : set.error());
    return drawRgba(r, w, h);
}

/// drawRgba as grey (greyFromRgba); a white w × h image when the render fails.
inline GreyImage drawGrey(MethodRenderer& r, int w, int h, const glm::mat4& transform) {
    std::vector<uint8_t> rgba = drawRgba(r, w, h, transform);
    return rgba.empty() ? GreyImage(w, h) : greyFromRgba(rgba, w, h);
}

struct GreyDiff {
    double rmse = 0;  // grey levels
    int worst = 0;    // the largest difference of one pixel, grey levels
    int over = 0;     // pixels more than `levels` apart
};

/// Two grey images of one size, pixel by pixel.
inline GreyDiff compareGrey(const GreyImage& a, const GreyImage& b, int levels) {
    GreyDiff d;
    double sum2 = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        int e = std::abs(static_cast<int>(a.pixels[i]) - static_cast<int>(b.pixels[i]));
        d.worst = std::max(d.worst, e);
        d.over += e > levels;
        sum2 += static_cast<double>(e) * e;
    }
    d.rmse = a.pixels.empty() ? 0 : std::sqrt(sum2 / static_cast<double>(a.pixels.size()));
    return d;
}

}  // namespace gs::test
