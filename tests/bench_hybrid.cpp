// CPU cost per glyph of the hybrids' regions on the three fonts (protocol glyph sets): corner
// detection, stencil triangles with hull merging, tiles with largest-rectangle merging (48 px),
// the corner selector of combined shading, and the measured-error mask of hybrid-error (three
// scales; also on Linux Libertine, font 3, whose exact reference reads its cubics). Counters: corners, Slug triangles and tiles, marked texels per glyph.
#include <benchmark/benchmark.h>

#include <string>

#include "bench_fonts.h"
#include "hybrid_regions.h"
#include "hybrid_regions_error.h"
#include "hybrid_regions_field.h"

namespace {

using namespace gs;

using bench::kFonts;

struct Glyphs {
    std::shared_ptr<Font> font;
    std::vector<const Outline*> outlines;
    std::vector<std::vector<Corner>> corners;
    std::vector<HybridField> fields;
};

const Glyphs& glyphs(int fontIndex) {
    static Glyphs cache[bench::kFontCount];
    Glyphs& g = cache[fontIndex];
    if (!g.font) {
        const bench::BenchFont& b = bench::benchFont(fontIndex);
        if (!b.font) return g;
        g.font = b.font;
        for (const Outline* o : b.outlines) {
            g.outlines.push_back(o);
            g.corners.push_back(detectCorners(*o, HybridSettings{}.thetaMaxDeg));
            g.fields.push_back(generateHybridSdf(*o, HybridSettings{}.sdfRes, 4));
        }
    }
    return g;
}

void perGlyph(benchmark::State& state, std::size_t n) {
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
    state.SetLabel(kFonts[state.range(0)]);
}

void BM_DetectCorners(benchmark::State& state) {
    const Glyphs& g = glyphs(static_cast<int>(state.range(0)));
    double corners = 0;
    for (auto _ : state)
        for (const Outline* o : g.outlines) {
            auto c = detectCorners(*o, 170);
            corners += static_cast<double>(c.size());
            benchmark::DoNotOptimize(c.data());
        }
    state.counters["corners/glyph"] = corners / static_cast<double>(state.iterations() * g.outlines.size());
    perGlyph(state, g.outlines.size());
}

void BM_StencilRegions(benchmark::State& state) {
    const Glyphs& g = glyphs(static_cast<int>(state.range(0)));
    double triangles = 0;
    for (auto _ : state)
        for (const auto& c : g.corners) {
            auto r = buildStencilRegions(c, HybridSettings{}, 0.25);
            triangles += static_cast<double>(r.triangles.size());
            benchmark::DoNotOptimize(r.triangles.data());
        }
    state.counters["triangles/glyph"] = triangles / static_cast<double>(state.iterations() * g.corners.size());
    perGlyph(state, g.corners.size());
}

void BM_TileRegions48px(benchmark::State& state) {
    const Glyphs& g = glyphs(static_cast<int>(state.range(0)));
    double slugTiles = 0, sdfTiles = 0;
    for (auto _ : state)
        for (std::size_t i = 0; i < g.fields.size(); ++i) {
            const FieldGrid& fg = g.fields[i].grid;
            auto t = buildTileRegions(fg.originEm, fg.originEm + Vec2(fg.width, fg.height) / fg.res, g.corners[i],
                                      HybridSettings{}, 48);
            slugTiles += static_cast<double>(t.slugTiles.size());
            sdfTiles += static_cast<double>(t.sdfTiles.size());
        }
    double n = static_cast<double>(state.iterations() * g.fields.size());
    state.counters["slug tiles/glyph"] = slugTiles / n;
    state.counters["sdf tiles/glyph"] = sdfTiles / n;
    perGlyph(state, g.fields.size());
}

void BM_CornerSelector(benchmark::State& state) {
    const Glyphs& g = glyphs(static_cast<int>(state.range(0)));
    for (auto _ : state)
        for (std::size_t i = 0; i < g.fields.size(); ++i) {
            auto s = cornerSelector(g.fields[i].grid, g.corners[i], 2);
            benchmark::DoNotOptimize(s.data());
        }
    perGlyph(state, g.fields.size());
}

void BM_ErrorMask(benchmark::State& state) {
    const Glyphs& g = glyphs(static_cast<int>(state.range(0)));
    double marked = 0;
    for (auto _ : state)
        for (std::size_t i = 0; i < g.fields.size(); ++i) {
            ErrorMask m = measureSdfError(*g.outlines[i], g.fields[i], ErrorMaskOptions{});
            marked += m.markedTexels;
        }
    state.counters["marked texels/glyph"] = marked / static_cast<double>(state.iterations() * g.fields.size());
    perGlyph(state, g.fields.size());
}

}  // namespace

BENCHMARK(BM_DetectCorners)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StencilRegions)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TileRegions48px)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornerSelector)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ErrorMask)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);
