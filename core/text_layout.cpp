#include "text_layout.h"

#include <algorithm>
#include <cmath>

#include "bidi_runs.h"
#include "text_shaper.h"

namespace gs {

std::u32string decodeUtf8(const std::string& s) {
    std::u32string out;
    std::size_t i = 0;
    while (i < s.size()) {
        unsigned char c = s[i];
        int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (len == 0 || i + len > s.size()) {
            out.push_back(0xFFFD);
            ++i;
            continue;
        }
        char32_t cp = len == 1 ? c : c & (0x7F >> len);
        bool bad = false;
        for (int k = 1; k < len; ++k) {
            unsigned char cc = s[i + k];
            if ((cc >> 6) != 2) bad = true;
            cp = (cp << 6) | (cc & 0x3F);
        }
        out.push_back(bad ? 0xFFFD : cp);
        i += bad ? 1 : len;
    }
    return out;
}

std::string encodeUtf8(char32_t c) {
    std::string s;
    if (c < 0x80) s += static_cast<char>(c);
    else if (c < 0x800) s += static_cast<char>(0xC0 | (c >> 6)), s += static_cast<char>(0x80 | (c & 0x3F));
    else if (c < 0x10000)
        s += static_cast<char>(0xE0 | (c >> 12)), s += static_cast<char>(0x80 | ((c >> 6) & 0x3F)),
            s += static_cast<char>(0x80 | (c & 0x3F));
    else
        s += static_cast<char>(0xF0 | (c >> 18)), s += static_cast<char>(0x80 | ((c >> 12) & 0x3F)),
            s += static_cast<char>(0x80 | ((c >> 6) & 0x3F)), s += static_cast<char>(0x80 | (c & 0x3F));
    return s;
}

Vec2 defaultOrigin(const Font& font, double sizePx) { return Vec2(8.0, 8.0 + font.ascenderEm() * sizePx); }

namespace {

/// A paragraph's glyphs in logical run order, with what line breaking and placing need.
struct ParagraphGlyphs {
    std::vector<ShapedGlyph> glyphs;
    std::vector<double> charAdvancePx;  // per character of the paragraph: the advances of its glyphs
};

Result<ParagraphGlyphs> shapeParagraph(const Font& font, const std::u32string& text, const BidiParagraph& para,
                                       std::size_t start, std::size_t end, double sizePx, const ShapingOptions& o) {
    ParagraphGlyphs out;
    out.charAdvancePx.assign(end - start, 0.0);
    for (const TextRun& run : para.runs()) {
        ShapeRequest req{&text, run.start, run.length, run.level % 2 == 1, run.script, o.language, o.features};
        auto shaped = shapeRun(font, req);
        if (!shaped.ok()) return makeError(shaped.error());
        for (const ShapedGlyph& g : shaped.value()) {
            out.charAdvancePx[g.cluster - start] += g.advanceEm * sizePx;
            out.glyphs.push_back(g);
        }
    }
    return out;
}

/// Greedy breaking at spaces, as [start, end) character ranges: a word keeps its trailing space
/// and moves to a new line when it would pass `wrapWidthPx` on a line that is not empty.
std::vector<std::pair<std::size_t, std::size_t>> breakLines(const std::u32string& text, std::size_t start,
                                                            std::size_t end, const std::vector<double>& advancePx,
                                                            double wrapWidthPx) {
    std::vector<std::pair<std::size_t, std::size_t>> lines;
    std::size_t lineStart = start;
    double lineWidth = 0;
    std::size_t i = start;
    while (i < end) {
        std::size_t j = i;
        double word = 0;
        while (j < end) {
            word += advancePx[j - start];
            if (text[j++] == U' ') break;
        }
        if (wrapWidthPx > 0 && lineWidth > 0 && lineWidth + word > wrapWidthPx) {
            lines.push_back({lineStart, i});
            lineStart = i;
            lineWidth = 0;
        }
        lineWidth += word;
        i = j;
    }
    lines.push_back({lineStart, end});
    return lines;
}

}  // namespace

Result<TextLayout> layoutText(const Font& font, const std::u32string& text, double sizePx, Vec2 originPx,
                              double wrapWidthPx, const ShapingOptions& shaping) {
    TextLayout layout;
    layout.sizePx = sizePx;
    layout.text = text;
    layout.shaped = shapesWithHarfBuzz(font);
    const double lineAdvance = font.lineHeightEm() * sizePx;
    std::string script = canonicalScript(shaping.script);
    Vec2 pen = originPx;
    std::size_t start = 0;
    bool firstLine = true;
    while (start <= text.size()) {
        std::size_t end = text.find(U'\n', start);
        if (end == std::u32string::npos) end = text.size();
        auto para = BidiParagraph::analyse(text, start, end, shaping.direction, script);
        if (!para.ok()) return makeError(para.error());
        auto shaped = shapeParagraph(font, text, para.value(), start, end, sizePx, shaping);
        if (!shaped.ok()) return makeError(shaped.error());
        const auto& glyphs = shaped.value().glyphs;
        for (const auto& g : glyphs) layout.clusterStarts.push_back(g.cluster);
        for (const auto& [a, b] : breakLines(text, start, end, shaped.value().charAdvancePx, wrapWidthPx)) {
            if (!firstLine) pen = Vec2(originPx.x, pen.y + lineAdvance);
            firstLine = false;
            auto visual = para.value().visualPositions(a, b);
            if (!visual.ok()) return makeError(visual.error());
            // The line's glyphs in visual order: by the visual position of their cluster's first
            // character; a stable sort keeps the shaper's order inside a cluster (marks, split vowels).
            std::vector<const ShapedGlyph*> line;
            for (const auto& g : glyphs)
                if (g.cluster >= a && g.cluster < b) line.push_back(&g);
            const auto& order = visual.value();
            const std::size_t lineStart = a;  // a structured binding: clang before 16 cannot capture it
            std::stable_sort(line.begin(), line.end(), [&](const ShapedGlyph* l, const ShapedGlyph* r) {
                return order[l->cluster - lineStart] < order[r->cluster - lineStart];
            });
            for (const ShapedGlyph* g : line) {
                auto loaded = font.glyph(g->glyph);
                if (!loaded.ok()) return makeError(loaded.error());
                const Glyph& glyph = *loaded.value();
                char32_t cp = text[g->cluster];
                if (g->glyph == 0 && std::find(layout.missing.begin(), layout.missing.end(), cp) == layout.missing.end())
                    layout.missing.push_back(cp);
                Vec2 at(pen.x + g->offsetXEm * sizePx, pen.y - g->offsetYEm * sizePx);
                if (!glyph.outline.empty()) {
                    layout.glyphs.push_back({g->glyph, g->cluster, cp, at});
                    Box bounds = glyph.outline.bounds();
                    layout.inkPx.add(Vec2(at.x + bounds.lo.x * sizePx, at.y - bounds.hi.y * sizePx));
                    layout.inkPx.add(Vec2(at.x + bounds.hi.x * sizePx, at.y - bounds.lo.y * sizePx));
                }
                pen.x += g->advanceEm * sizePx;
            }
            layout.extentRightPx = std::max(layout.extentRightPx, pen.x);
        }
        start = end + 1;
    }
    std::sort(layout.clusterStarts.begin(), layout.clusterStarts.end());
    layout.clusterStarts.erase(std::unique(layout.clusterStarts.begin(), layout.clusterStarts.end()),
                               layout.clusterStarts.end());
    layout.lastBaselinePx = pen.y;
    return layout;
}

std::u32string clusterText(const TextLayout& layout, uint32_t cluster) {
    auto next = std::upper_bound(layout.clusterStarts.begin(), layout.clusterStarts.end(), cluster);
    std::size_t end = next == layout.clusterStarts.end() ? layout.text.size() : *next;
    end = std::min(end, layout.text.find(U'\n', cluster));
    if (cluster >= layout.text.size()) return {};
    return layout.text.substr(cluster, end - cluster);
}

}  // namespace gs
