#include "text_layout.h"

#include <algorithm>
#include <cmath>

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

Result<TextLayout> layoutText(const Font& font, const std::u32string& text, double sizePx, Vec2 originPx,
                              double wrapWidthPx) {
    TextLayout layout;
    layout.sizePx = sizePx;
    double lineAdvance = font.lineHeightEm() * sizePx;
    // Split into words so wrapping happens at spaces; each word is placed whole.
    struct Item {
        uint32_t glyph;
        char32_t cp;
    };
    std::vector<Item> items;
    for (char32_t cp : text) {
        uint32_t gi = (cp == U'\n') ? 0 : font.glyphIndex(cp);
        if (gi == 0 && cp != U'\n' && std::find(layout.missing.begin(), layout.missing.end(), cp) == layout.missing.end())
            layout.missing.push_back(cp);
        items.push_back({gi, cp});
    }
    Vec2 pen = originPx;
    uint32_t prev = 0;
    std::size_t i = 0;
    auto advanceOf = [&](const Item& it) -> Result<double> {
        auto g = font.glyph(it.glyph);
        if (!g.ok()) return makeError(g.error());
        return g.value()->advanceEm * sizePx;
    };
    while (i < items.size()) {
        if (items[i].cp == U'\n') {
            pen = Vec2(originPx.x, pen.y + lineAdvance);
            prev = 0;
            ++i;
            continue;
        }
        // The word [i, j): up to the next space or newline, including that space.
        std::size_t j = i;
        double wordWidth = 0.0;
        while (j < items.size() && items[j].cp != U'\n') {
            auto adv = advanceOf(items[j]);
            if (!adv.ok()) return makeError(adv.error());
            wordWidth += adv.value();
            bool space = items[j].cp == U' ';
            ++j;
            if (space) break;
        }
        if (wrapWidthPx > 0 && pen.x > originPx.x && pen.x + wordWidth > originPx.x + wrapWidthPx) {
            pen = Vec2(originPx.x, pen.y + lineAdvance);
            prev = 0;
        }
        for (std::size_t k = i; k < j; ++k) {
            auto g = font.glyph(items[k].glyph);
            if (!g.ok()) return makeError(g.error());
            if (prev) pen.x += font.kerningEm(prev, items[k].glyph) * sizePx;
            const Glyph& glyph = *g.value();
            if (!glyph.outline.empty()) {
                layout.glyphs.push_back({items[k].glyph, items[k].cp, pen});
                Box b = glyph.outline.bounds();
                layout.inkPx.add(Vec2(pen.x + b.lo.x * sizePx, pen.y - b.hi.y * sizePx));
                layout.inkPx.add(Vec2(pen.x + b.hi.x * sizePx, pen.y - b.lo.y * sizePx));
            }
            pen.x += glyph.advanceEm * sizePx;
            layout.extentRightPx = std::max(layout.extentRightPx, pen.x);
            prev = items[k].glyph;
        }
        i = j;
    }
    layout.lastBaselinePx = pen.y;
    return layout;
}

}  // namespace gs
