// Places a string of a font at a size in pixels per em: runs split by direction and script
// (bidi_runs), each shaped (text_shaper: HarfBuzz), lines broken at spaces with greedy word
// wrapping, then each line in visual order, left-aligned at the origin; image space, y down.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "font_loader.h"
#include "shaping_options.h"

namespace gs {

/// Decodes UTF-8; invalid bytes become U+FFFD.
std::u32string decodeUtf8(const std::string& s);
std::string encodeUtf8(char32_t c);

/// One glyph of the shaped text. A glyph may draw several characters (a ligature) and a
/// character several glyphs (a split vowel); `cluster` ties it to the text.
struct PlacedGlyph {
    uint32_t glyph = 0;      // glyph index in the font (0 = .notdef)
    uint32_t cluster = 0;    // index in the text (UTF-32) of the first character of its cluster
    char32_t codepoint = 0;  // that character
    Vec2 penPx{0.0};         // the glyph's origin on the baseline (pen plus shaping offset), image space
};

struct TextLayout {
    double sizePx = 0;
    std::u32string text;              // what was laid out (clusters index it)
    std::vector<PlacedGlyph> glyphs;  // in visual order per line; blank glyphs (spaces) only through advances
    std::vector<char32_t> missing;    // code points drawn as .notdef, once each
    Box inkPx;                        // exact outline bounds of all glyphs, image space
    double extentRightPx = 0;         // right-most pen advance
    double lastBaselinePx = 0;
    std::vector<uint32_t> clusterStarts;  // every cluster's first character, blank glyphs' too, ascending
    bool shaped = false;              // through HarfBuzz (false: one glyph per character, 'kern' table)
};

/// The layout of `text`; `wrapWidthPx` > 0 breaks lines at spaces past that width from the
/// origin. `shaping` must have passed validateShaping.
Result<TextLayout> layoutText(const Font& font, const std::u32string& text, double sizePx, Vec2 originPx,
                              double wrapWidthPx = 0, const ShapingOptions& shaping = {});

/// The characters of the cluster that begins at `cluster` (up to the next glyph's cluster).
std::u32string clusterText(const TextLayout& layout, uint32_t cluster);

/// docs/cli.md's default origin: 8 px margin left, baseline at 8 px + the ascender.
Vec2 defaultOrigin(const Font& font, double sizePx);

}  // namespace gs
