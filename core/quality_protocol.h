// The quality protocol of docs/protocols.md: which glyphs are measured and the shared canvas
// (union of exact outline bounds at the size, rounded out, plus 2 px, one integer pen), and
// how far the methods' quadratics are from a CFF font's cubics over a set of glyphs.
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

/// The cubic → quadratic approximation over some glyphs: the methods draw the quadratics, the
/// reference the font's cubics, so at large sizes the distance between them is part of every
/// method's error (Outline::cubicErrorEm).
struct CurveApproximation {
    std::size_t quadratics = 0;  // curves the methods draw
    std::size_t cubics = 0;      // the font's own curves they replace (lines included); 0: a quadratic font
    double errorEm = 0;          // largest distance from a cubic to its quadratics, em
    uint32_t worstGlyph = 0;     // the glyph with that distance (0 when it is 0)
};
/// Sums over `glyphs` (indices; repeats count once, glyphs that fail to load are left out).
CurveApproximation curveApproximation(const Font& font, const std::vector<uint32_t>& glyphs);

}  // namespace gs
