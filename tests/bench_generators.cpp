// CPU cost per glyph of the SDF and MSDF generators (single-threaded) at 32, 64 and 128
// samples per em on the three fonts, over each font's protocol glyph set, and of the exact
// reference rasterizer at 12, 48 and 192 px per em (also on Linux Libertine, whose cubics it reads). The counter
// time_per_glyph is the figure to set beside msdfgen's (issue 3: MSDF 64 Open Sans 1,645 µs,
// Blankenburg 1,359 µs, initials 323,000 µs; SDF 64 Open Sans 426 µs, measured here).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "bench_fonts.h"
#include "msdf_generator.h"
#include "reference_rasterizer.h"
#include "sdf_generator.h"

namespace {

using namespace gs;

using bench::kFonts;

template <class Generate>
void runPerGlyph(benchmark::State& state, Generate generate) {
    const bench::BenchFont* font = bench::benchFontOf(state);
    if (!font) return;
    const auto& glyphs = font->outlines;
    const int res = static_cast<int>(state.range(1));
    for (auto _ : state)
        for (const Outline* o : glyphs) benchmark::DoNotOptimize(generate(*o, res).texels.data());
    state.SetLabel(kFonts[state.range(0)]);
    state.counters["glyphs"] = static_cast<double>(glyphs.size());
    // Seconds per glyph (printed with an SI prefix: 1.2m = 1.2 ms).
    state.counters["time_per_glyph"] = benchmark::Counter(static_cast<double>(glyphs.size()),
                                                          benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}

void BM_SdfPerGlyph(benchmark::State& state) {
    runPerGlyph(state, [](const Outline& o, int res) {
        SdfSettings s;
        s.res = res;
        return generateSdf(o, s);
    });
}

void BM_MsdfPerGlyph(benchmark::State& state) {
    runPerGlyph(state, [](const Outline& o, int res) {
        MsdfSettings s;
        s.res = res;
        return generateMsdf(o, s);
    });
}

// The exact coverage of each glyph alone in an image of its bounds at `res` px per em.
void BM_ReferencePerGlyph(benchmark::State& state) {
    runPerGlyph(state, [](const Outline& o, int sizePx) {
        Box b = o.bounds();
        int x0 = static_cast<int>(std::floor(b.lo.x * sizePx)) - 1, y0 = static_cast<int>(std::floor(-b.hi.y * sizePx)) - 1;
        int w = static_cast<int>(std::ceil(b.hi.x * sizePx)) + 1 - x0, h = static_cast<int>(std::ceil(-b.lo.y * sizePx)) + 1 - y0;
        CoverageImage image(std::max(w, 1), std::max(h, 1));
        rasterizeReference(o, placeGlyph(Vec2(-x0, -y0), sizePx), sizePx, image);
        struct Coverage {
            std::vector<double> texels;  // the name runPerGlyph reads
        };
        return Coverage{std::move(image.coverage)};
    });
}

void generatorArgs(benchmark::internal::Benchmark* b) {
    for (int font = 0; font < 3; ++font)
        for (int res : {32, 64, 128}) b->Args({font, res});
    b->ArgNames({"font", "res"})->Unit(benchmark::kMillisecond);
}

void referenceArgs(benchmark::internal::Benchmark* b) {
    for (int font = 0; font < 4; ++font)
        for (int px : {12, 48, 192}) b->Args({font, px});
    b->ArgNames({"font", "px"})->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_SdfPerGlyph)->Apply(generatorArgs);
BENCHMARK(BM_MsdfPerGlyph)->Apply(generatorArgs);
BENCHMARK(BM_ReferencePerGlyph)->Apply(referenceArgs);
