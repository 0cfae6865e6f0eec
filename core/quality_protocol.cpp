#include "quality_protocol.h"

#include <algorithm>
#include <cmath>

#include "text_layout.h"

namespace gs {

GlyphSet protocolGlyphs(const Font& font, const std::string& spec) {
    GlyphSet set;
    std::u32string chars;
    std::string name = spec;
    if (name.empty()) {
        int lower = 0;
        for (char32_t c = U'a'; c <= U'z'; ++c) lower += font.glyphIndex(c) != 0;
        name = lower < 13 ? "caps" : "ascii";
    }
    if (name == "ascii")
        for (char32_t c = 33; c <= 126; ++c) chars.push_back(c);
    else if (name == "caps")
        for (char32_t c = U'A'; c <= U'Z'; ++c) chars.push_back(c);
    else
        chars = decodeUtf8(name);
    set.name = name;
    for (char32_t c : chars) {
        uint32_t g = font.glyphIndex(c);
        auto glyph = g ? font.glyph(g) : Result<const Glyph*>(makeError(""));
        if (g == 0 || !glyph.ok() || glyph.value()->outline.empty()) {
            if (std::find(set.skipped.begin(), set.skipped.end(), c) == set.skipped.end()) set.skipped.push_back(c);
            continue;
        }
        bool dup = false;
        for (const auto& pg : set.glyphs) dup = dup || pg.codepoint == c;
        if (!dup) set.glyphs.push_back({g, c});
    }
    return set;
}

QualityCanvas qualityCanvas(const Font& font, const GlyphSet& set, double sizePx) {
    Box b;
    for (const auto& g : set.glyphs) b.add(font.glyph(g.glyph).value()->outline.bounds());
    QualityCanvas c;
    if (b.empty()) return c;
    // Image space: x = pen.x + s·x_em, y = pen.y − s·y_em; outward rounding, then 2 px margin.
    double x0 = std::floor(b.lo.x * sizePx), x1 = std::ceil(b.hi.x * sizePx);
    double y0 = std::floor(-b.hi.y * sizePx), y1 = std::ceil(-b.lo.y * sizePx);
    c.penPx = Vec2(2.0 - x0, 2.0 - y0);
    c.width = static_cast<int>(x1 - x0) + 4;
    c.height = static_cast<int>(y1 - y0) + 4;
    return c;
}

CurveApproximation curveApproximation(const Font& font, const std::vector<uint32_t>& glyphs) {
    CurveApproximation a;
    std::vector<uint32_t> unique = glyphs;
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    for (uint32_t g : unique) {
        auto glyph = font.glyph(g);
        if (!glyph.ok()) continue;
        const Outline& o = glyph.value()->outline;
        a.quadratics += o.curveCount();
        a.cubics += o.cubicCount();
        if (o.cubicErrorEm > a.errorEm) {
            a.errorEm = o.cubicErrorEm;
            a.worstGlyph = g;
        }
    }
    return a;
}

}  // namespace gs
