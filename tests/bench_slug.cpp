// CPU cost of Slug's band builder per glyph (quantise, choose band counts, build sorted lists, cells)
// and of the whole texture build, on the three fonts, with the default and auto band counts.
// Counters: curves per band (mean and max over every band of the protocol glyph set).
#include <benchmark/benchmark.h>

#include <string>

#include "bench_fonts.h"
#include "slug_bands.h"
#include "slug_cells.h"

namespace {

using namespace gs;

using bench::kFonts;

// Per glyph: the work of one glyph in buildSlugData, without texture packing.
void BM_SlugBandsPerGlyph(benchmark::State& state) {
    const bench::BenchFont* font = bench::benchFontOf(state);
    if (!font) return;
    SlugSettings o;
    o.hbands = o.vbands = static_cast<int>(state.range(1));
    double lists = 0, entries = 0;
    int largest = 0;
    for (auto _ : state) {
        lists = entries = 0;
        largest = 0;
        for (const Outline* outline : font->outlines) {
            std::vector<QuadCurve> flat;
            for (const auto& c : quantiseOutline(*outline, 16)) flat.insert(flat.end(), c.begin(), c.end());
            Box box;
            for (const auto& c : flat) box.add(curveBounds(c));
            int hb = 0, vb = 0;
            chooseSlugBandCounts(flat, box, o, kSlugAutoBudget, hb, vb);
            float sx, sy, ox, oy;
            SlugGlyphBands b = buildGlyphBands(flat, box, hb, vb, 0.0, sx, sy, ox, oy);
            auto cells = buildSlugCells(flat, box, {vb, sx, ox}, {hb, sy, oy}, b.h, b.v);
            benchmark::DoNotOptimize(cells);
            for (const auto* side : {&b.h, &b.v})
                for (const auto& list : *side) {
                    lists += 1;
                    entries += static_cast<double>(list.size());
                    largest = std::max(largest, static_cast<int>(list.size()));
                }
            benchmark::DoNotOptimize(b);
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(font->outlines.size()));
    state.counters["curves_per_band_mean"] = lists > 0 ? entries / lists : 0;
    state.counters["curves_per_band_max"] = largest;
    state.SetLabel(std::string(kFonts[state.range(0)]) + (state.range(1) == 0 ? " auto" : " 16"));
}
BENCHMARK(BM_SlugBandsPerGlyph)
    ->ArgsProduct({{0, 1, 2}, {16, 0}})
    ->Unit(benchmark::kMicrosecond);

// The whole build for the protocol set (in parallel over glyphs), textures included.
void BM_SlugBuildData(benchmark::State& state) {
    const bench::BenchFont* font = bench::benchFontOf(state);
    if (!font) return;
    SlugSettings o;
    o.hbands = o.vbands = static_cast<int>(state.range(1));
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto d = buildSlugData(font->outlines, font->glyphs, o, kFonts[state.range(0)]);
        bytes = d.ok() ? d.value().gpuBytes() : 0;
        benchmark::DoNotOptimize(d);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(font->outlines.size()));
    state.counters["gpu_bytes"] = static_cast<double>(bytes);
    state.SetLabel(std::string(kFonts[state.range(0)]) + (state.range(1) == 0 ? " auto" : " 16"));
}
BENCHMARK(BM_SlugBuildData)
    ->ArgsProduct({{0, 1, 2}, {16, 0}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
