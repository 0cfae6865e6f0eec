// The CPU benchmarks' fonts (the thesis's three, by index 0–2, and a CFF font, 3, for the
// builders that read its cubics) and each one's protocol glyph set (quality_protocol), loaded
// once per process.
#pragma once
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "font_loader.h"
#include "quality_protocol.h"

namespace gs::bench {

inline const char* const kFonts[] = {"OpenSans-Regular.ttf", "Blankenburg_UNZ1A.ttf", "EBGaramond-Initials.ttf",
                                     "LinLibertine_R.otf"};
constexpr int kFontCount = 4;

struct BenchFont {
    std::shared_ptr<Font> font;            // null when the file did not load
    std::vector<uint32_t> glyphs;          // the protocol set's glyph indices
    std::vector<const Outline*> outlines;  // their outlines, in the same order
};

inline const BenchFont& benchFont(int index) {
    static BenchFont cache[kFontCount];
    BenchFont& b = cache[index];
    if (!b.font) {
        std::string here = __FILE__;  // …/tests/bench_fonts.h
        auto f = Font::load(here.substr(0, here.rfind("/tests/")) + "/fonts/" + kFonts[index]);
        if (!f.ok()) return b;
        b.font = f.value();
        for (const auto& g : protocolGlyphs(*b.font, "").glyphs) {
            b.glyphs.push_back(g.glyph);
            b.outlines.push_back(&b.font->glyph(g.glyph).value()->outline);
        }
    }
    return b;
}

/// The font of the run's first argument, or null after marking the run skipped.
inline const BenchFont* benchFontOf(benchmark::State& state) {
    const BenchFont& b = benchFont(static_cast<int>(state.range(0)));
    if (b.font) return &b;
    state.SkipWithError("font not found");
    return nullptr;
}

}  // namespace gs::bench
