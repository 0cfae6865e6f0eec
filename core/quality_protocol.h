// The quality protocol of docs/protocols.md: which glyphs are measured and the shared canvas
// (union of exact outline bounds at the size, rounded out, plus 2 px, one integer pen).
// It renders nothing; core/gl/quality_runner draws methods on this canvas.
#pragma once
#include <string>
#include <vector>

#include "font_loader.h"

namespace gs {

struct ProtocolGlyph {
    uint32_t glyph = 0;
    char32_t codepoint = 0;
};

struct GlyphSet {
    std::vector<ProtocolGlyph> glyphs;  // those the font has, with an outline
    std::vector<char32_t> skipped;      // requested but missing from the font
    std::string name;                   // "ascii", "caps" or the string
};

/// `spec`: "ascii" (33–126), "caps" (A–Z), any other string (its characters), or "" for the
/// protocol default: ascii, or caps for a font without lower case (the initials font).
GlyphSet protocolGlyphs(const Font& font, const std::string& spec);

struct QualityCanvas {
    int width = 0, height = 0;
    Vec2 penPx{0.0};  // integer, shared by every glyph of the set
};
QualityCanvas qualityCanvas(const Font& font, const GlyphSet& set, double sizePx);

}  // namespace gs
