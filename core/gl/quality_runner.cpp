#include "quality_runner.h"

#include <cmath>

#include "offscreen_render.h"
#include "parallel.h"
#include "reference_rasterizer.h"

namespace gs {

const CoverageImage& ReferenceCache::get(const Font& font, const ProtocolGlyph& g, const QualityCanvas& canvas,
                                         double sizePx) {
    auto key = std::make_pair(g.glyph, sizePx);
    auto it = images_.find(key);
    if (it != images_.end()) return it->second;
    CoverageImage img(canvas.width, canvas.height);
    rasterizeReference(font.glyph(g.glyph).value()->outline, placeGlyph(canvas.penPx, sizePx), sizePx, img);
    return images_[key] = std::move(img);
}

void ReferenceCache::prepare(const Font& font, const GlyphSet& set, const QualityCanvas& canvas, double sizePx) {
    std::vector<ProtocolGlyph> todo;
    for (const auto& g : set.glyphs)
        if (!images_.count({g.glyph, sizePx})) todo.push_back(g);
    std::vector<CoverageImage> made(todo.size(), CoverageImage(canvas.width, canvas.height));
    parallelFor(todo.size(), [&](std::size_t i) {
        rasterizeReference(font.glyph(todo[i].glyph).value()->outline, placeGlyph(canvas.penPx, sizePx), sizePx, made[i]);
    });
    for (std::size_t i = 0; i < todo.size(); ++i) images_[{todo[i].glyph, sizePx}] = std::move(made[i]);
}

Result<QualityRun> runQuality(MethodRenderer& renderer, const std::shared_ptr<const Font>& font, const GlyphSet& set,
                              double sizePx, ReferenceCache& refs, OffscreenTarget& target) {
    QualityRun run;
    run.sizePx = sizePx;
    QualityCanvas canvas = qualityCanvas(*font, set, sizePx);
    if (set.glyphs.empty() || canvas.width == 0) return makeError(font->fileName() + ": no glyph of the set to measure.");
    // Canvases tiled with a gap wide enough that no method's quad reaches a neighbour.
    int gap = 8 + static_cast<int>(std::ceil(0.5 * sizePx));
    int n = static_cast<int>(set.glyphs.size());
    int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    int rows = (n + cols - 1) / cols;
    int cellW = canvas.width + gap, cellH = canvas.height + gap;
    Scene scene{font, {}, sizePx};
    for (int i = 0; i < n; ++i) {
        Vec2 cell(gap + (i % cols) * cellW, gap + (i / cols) * cellH);
        scene.glyphs.push_back({set.glyphs[i].glyph, cell + canvas.penPx});
    }
    auto built = renderer.setScene(scene);
    if (!built.ok()) return makeError(built.error());
    run.stats = renderer.stats();
    int W = gap + cols * cellW, H = gap + rows * cellH;
    RenderRequest req;
    req.width = W;
    req.height = H;
    req.transform = imageTransform(W, H);
    auto rgba = renderRgba(renderer, target, req);
    if (!rgba.ok()) return makeError(rgba.error());
    GreyImage grey = greyFromRgba(rgba.value(), W, H);
    // References are computed in parallel (the expensive part on a CPU), then compared.
    refs.prepare(*font, set, canvas, sizePx);
    std::vector<const CoverageImage*> ref(n);
    for (int i = 0; i < n; ++i) ref[i] = &refs.get(*font, set.glyphs[i], canvas, sizePx);
    std::vector<double> values;
    for (int i = 0; i < n; ++i) {
        int ox = gap + (i % cols) * cellW, oy = gap + (i / cols) * cellH;
        GlyphQuality q{set.glyphs[i], compareToReference(grey, ox, oy, *ref[i])};
        values.push_back(q.error.rmse);
        run.glyphs.push_back(q);
    }
    run.rmse = statistics(values);
    return run;
}

}  // namespace gs
