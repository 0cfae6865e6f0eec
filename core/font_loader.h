// Font loading through FreeType: TrueType (quadratic) and CFF/OpenType (cubic) outlines into
// the outline model, plus metrics, kerning and FreeType's own bitmaps (the `atlas.source` baseline).
// It does not lay out text (text_layout) and does not rasterize outlines itself.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "font_variations.h"
#include "outline.h"
#include "result.h"
#include "settings.h"

struct hb_font_t;  // HarfBuzz's font (text_shaper)

namespace gs {

struct Glyph {
    uint32_t index = 0;
    std::string name;      // the font's glyph name, or "gid N"
    Outline outline;       // em units, y up, outer contours counter-clockwise
    double advanceEm = 0;  // horizontal advance
};

/// An 8-bit coverage bitmap from FreeType, placed with its top-left at (left, top) px from the pen.
struct FreeTypeBitmap {
    int width = 0, height = 0;
    int left = 0, top = 0;  // top-left pixel corner relative to the pen, y down
    std::vector<uint8_t> pixels;
};

class Font : public std::enable_shared_from_this<Font> {
public:
    /// Opens face `face` of `path`; cubics are split into quadratics within `cubicToleranceEm`.
    /// `variations` picks an instance of a variable font (checkVariations' rules): its outlines,
    /// advances and shaping; each instance is its own Font, so caches keyed by the font are
    /// keyed by the instance.
    static Result<std::shared_ptr<Font>> load(const std::string& path, int face = 0,
                                              double cubicToleranceEm = kAutoCubicToleranceEm,
                                              const std::vector<AxisValue>& variations = {});
    /// A font of given outlines (tests, torture shapes): glyph i answers code point `codepoints[i]`.
    /// Each outline is validated here; glyph() returns the error for one that fails.
    static std::shared_ptr<Font> synthetic(const std::string& name, std::vector<Glyph> glyphs,
                                           std::vector<uint32_t> codepoints, double ascenderEm = 0.8,
                                           double descenderEm = -0.2);
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    const std::string& path() const { return path_; }
    const std::string& fileName() const { return fileName_; }
    int face() const { return faceIndex_; }
    bool isCff() const { return isCff_; }
    double ascenderEm() const { return ascenderEm_; }
    double descenderEm() const { return descenderEm_; }  // negative below the baseline
    double lineHeightEm() const { return lineHeightEm_; }
    double underlineYEm() const { return underlineYEm_; }  // the underline's centre, negative below the baseline
    double underlineThicknessEm() const { return underlineThicknessEm_; }
    /// The family and style names ("Open Sans Regular"), or the file name when the font has none.
    const std::string& familyName() const { return familyName_; }
    double cubicToleranceEm() const { return cubicToleranceEm_; }
    /// The same face and instance with its cubics split within `toleranceEm` (Slug's exact
    /// coverage draws finer curves than the other methods): this font when it has no cubics or
    /// already splits them so, else a sibling loaded on first use and kept with this font.
    Result<std::shared_ptr<const Font>> withCubicTolerance(double toleranceEm) const;
    int glyphCount() const { return glyphCount_; }
    double unitsPerEm() const { return unitsPerEm_; }  // 1 for a synthetic font

    /// Glyph index of a Unicode code point, 0 (.notdef) when the font lacks it.
    uint32_t glyphIndex(uint32_t codepoint) const;
    /// The glyph's outline and metrics, loaded on first use and cached; thread-safe.
    Result<const Glyph*> glyph(uint32_t index) const;
    /// Horizontal kerning between two glyphs, em (from the 'kern' table; 0 without one).
    double kerningEm(uint32_t left, uint32_t right) const;
    /// FreeType's anti-aliased rendering of a glyph at `sizePx` per em, pen at sub-pixel `phase`.
    Result<FreeTypeBitmap> renderFreeType(uint32_t index, double sizePx, bool hinted, Vec2 phase) const;
    /// A variable font's axes and named instances (empty for a static font), the design
    /// coordinates in use (one per axis) and the settings that asked for them.
    const std::vector<VariationAxis>& axes() const { return variations_.axes; }
    const std::vector<NamedInstance>& namedInstances() const { return variations_.instances; }
    const std::vector<double>& designCoords() const { return variations_.coords; }
    const std::vector<AxisValue>& variations() const { return requested_; }
    /// HarfBuzz's font of the same face (and instance), for text_shaper; null for a synthetic
    /// font or a format without OpenType tables. Immutable, so shaping may run on any thread.
    hb_font_t* harfBuzzFont() const { return harfBuzz_.get(); }

private:
    Font() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string path_, fileName_;
    int faceIndex_ = 0;
    bool isCff_ = false;
    double ascenderEm_ = 0, descenderEm_ = 0, lineHeightEm_ = 0, cubicToleranceEm_ = kAutoCubicToleranceEm;
    double underlineYEm_ = 0, underlineThicknessEm_ = 0;
    std::string familyName_;
    int glyphCount_ = 0;
    double unitsPerEm_ = 1;
    FaceVariations variations_;
    std::vector<AxisValue> requested_;
    std::shared_ptr<hb_font_t> harfBuzz_;
    mutable std::mutex siblingsMutex_;
    mutable std::map<double, std::shared_ptr<const Font>> siblings_;  // withCubicTolerance's
    mutable std::mutex mutex_;
    mutable std::map<uint32_t, std::unique_ptr<Glyph>> glyphs_;
    std::map<uint32_t, uint32_t> syntheticCmap_;  // code point → glyph, synthetic fonts only
    std::map<uint32_t, std::string> invalid_;     // synthetic glyphs Outline::validate refused
};

}  // namespace gs
