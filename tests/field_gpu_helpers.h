// The check test_msdf_gpu.cpp and test_mtsdf_gpu.cpp share: a field method's pixels against the
// CPU reconstruction of its field (msdf_generator.h's reconstructTexels) at each pixel's centre.
// The tests make the field and hold the bounds.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "msdf_generator.h"
#include "render_test_helpers.h"
#include "test_helpers.h"

namespace gs::test {

/// Open Sans 'R' at 150 px with its pen at (10.3, 170.6) of a 140 × 200 image, as a method drew it.
struct FieldView {
    static constexpr double kSizePx = 150;
    static constexpr int kWidth = 140, kHeight = 200;
    Vec2 pen{10.3, 170.6};
    Outline outline;  // the glyph's, for the field the method would build
    GreyImage gpu;    // white where the font, the renderer or the render failed (the test failed)
};

/// The view drawn by `method` with `s`.
inline FieldView drawFieldView(const std::string& method, const Settings& s) {
    FieldView v;
    v.gpu = GreyImage(FieldView::kWidth, FieldView::kHeight);
    auto font = loadFont("OpenSans-Regular.ttf");
    EXPECT_TRUE(font);
    auto r = makeRenderer(method, s);
    if (!font || !r) return v;
    uint32_t glyph = font->glyphIndex('R');
    v.outline = font->glyph(glyph).value()->outline;
    auto set = r->setScene(Scene{font, {{glyph, v.pen}}, FieldView::kSizePx});
    EXPECT_TRUE(set.ok()) << (set.ok() ? "" : set.error());
    v.gpu = drawGrey(*r, FieldView::kWidth, FieldView::kHeight, imageTransform(FieldView::kWidth, FieldView::kHeight));
    return v;
}

/// Each pixel of the view against `f` reconstructed at the pixel's centre (texels turned to pixels at
/// the view's size, coverage = distance + ½, as grey); `over` counts pixels more than `levels` apart.
inline GreyDiff againstReconstruction(const FieldView& v, const DistanceField& f, int levels) {
    const double size = FieldView::kSizePx;
    GreyImage cpu(v.gpu.width, v.gpu.height);
    for (int y = 0; y < cpu.height; ++y)
        for (int x = 0; x < cpu.width; ++x) {
            Vec2 em((x + 0.5 - v.pen.x) / size, (v.pen.y - (y + 0.5)) / size);
            double d = reconstructTexels(f, em) / (f.grid.res / size);
            cpu.pixels[static_cast<std::size_t>(y) * cpu.width + x] = coverageToGrey(std::clamp(d + 0.5, 0.0, 1.0));
        }
    return compareGrey(cpu, v.gpu, levels);
}

}  // namespace gs::test
