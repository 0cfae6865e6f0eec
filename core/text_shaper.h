// Shapes one run of text (one script, one direction) into glyph ids with advances and offsets:
// HarfBuzz on the font file's OpenType tables, at the font's variation coordinates; a plain
// character-to-glyph map with the 'kern' table for fonts HarfBuzz cannot read (synthetic
// outlines, formats without OpenType tables). It neither splits runs nor breaks lines (text_layout).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "font_loader.h"
#include "shaping_options.h"

namespace gs {

/// One glyph as the shaper placed it, em units, y up (HarfBuzz's convention), in the run's
/// visual order (right-to-left runs come out reversed, as HarfBuzz gives them).
struct ShapedGlyph {
    uint32_t glyph = 0;
    uint32_t cluster = 0;    // index in the text of the first character this glyph belongs to
    double advanceEm = 0;    // pen advance after the glyph
    double offsetXEm = 0;    // the glyph's origin relative to the pen (mark positioning, kerning offsets)
    double offsetYEm = 0;
};

/// A run: characters [start, start + length) of `text`, the rest of the text being context
/// (Arabic joining across a run boundary). `script` is an ISO 15924 tag ("" = let HarfBuzz guess).
struct ShapeRequest {
    const std::u32string* text = nullptr;
    std::size_t start = 0, length = 0;
    bool rightToLeft = false;
    std::string script;
    std::string language;       // BCP 47, "" = none
    std::string features;       // validated HarfBuzz feature list (shaping_options)
};

/// Shapes one run; clusters index `text`. Errors only for a glyph the font cannot load.
Result<std::vector<ShapedGlyph>> shapeRun(const Font& font, const ShapeRequest& run);

/// Whether `font` shapes through HarfBuzz (false: the plain map of shapeRun's fallback).
bool shapesWithHarfBuzz(const Font& font);

/// The ISO 15924 tag of a code point's script ("Zyyy" common, "Zinh" inherited).
std::string scriptOf(char32_t c);

/// Features of `features` the font has in neither GSUB nor GPOS (for a warning); empty for a
/// font without HarfBuzz shaping.
std::vector<std::string> featuresMissingFrom(const Font& font, const std::string& features);

/// HarfBuzz's font for face `face` of `path` at design coordinates `coords` (one per fvar axis,
/// empty = default instance), scaled to 64 units per font unit; null when HarfBuzz finds no
/// OpenType glyph table matching FreeType's `glyphCount`. Used by Font::load.
std::shared_ptr<hb_font_t> createHarfBuzzFont(const std::string& path, int face, const std::vector<float>& coords,
                                                     int glyphCount);

}  // namespace gs
