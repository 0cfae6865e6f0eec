// Places a string of a font at a size in pixels per em: pen positions in image space
// (y down), kerning, line breaks and greedy word wrapping. It does not shape (no ligatures).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "font_loader.h"

namespace gs {

/// Decodes UTF-8; invalid bytes become U+FFFD.
std::u32string decodeUtf8(const std::string& s);
std::string encodeUtf8(char32_t c);

struct PlacedGlyph {
    uint32_t glyph = 0;      // glyph index in the font (0 = .notdef)
    char32_t codepoint = 0;  // what the text asked for
    Vec2 penPx{0.0};         // baseline pen position, image space
};

struct TextLayout {
    double sizePx = 0;
    std::vector<PlacedGlyph> glyphs;  // spaces included only through advances
    std::vector<char32_t> missing;    // code points the font lacks (drawn as .notdef), once each
    Box inkPx;                        // exact outline bounds of all glyphs, image space
    double extentRightPx = 0;         // right-most pen advance
    double lastBaselinePx = 0;
};

/// The layout of `text`; `wrapWidthPx` > 0 breaks lines at spaces past that width from the origin.
Result<TextLayout> layoutText(const Font& font, const std::u32string& text, double sizePx, Vec2 originPx,
                              double wrapWidthPx = 0);

/// docs/cli.md's default origin: 8 px margin left, baseline at 8 px + the ascender.
Vec2 defaultOrigin(const Font& font, double sizePx);

}  // namespace gs
