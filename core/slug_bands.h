// Slug's GPU data (thesis 4.2, Lengyel 2017) for a set of glyphs, as plain arrays: the curve
// texture (control points, RGBA16F or RGBA32F, 4096 texels wide) and the band texture (RG16UI:
// per-glyph band headers, then curve lists), plus per-glyph vertex attributes. No GL here.
//
// Data rules (what the shader in shaders/slug_common.glsl relies on):
// - Curve texel k holds (p0.x, p0.y, p1.x, p1.y), texel k+1 holds (p2.x, p2.y, ...). Where a
//   curve ends at the next curve's start, texel k+1 is that next curve's first texel (shared).
//   A curve never straddles two rows: a row with one texel left gets the end point and the
//   contour resumes at the start of the next row. Unused texels are 0.
// - Every coordinate is quantised once (half floats for precision 16) relative to the glyph's
//   curve origin (slugCurveOrigin: its box centre on a 1/64 em grid), so a half float's step is
//   that of half the glyph's extent, not of its far edge; bands, bounds and sort keys are
//   computed on the quantised values, exactly those the shader reads. The band transform and
//   the vertex's em coordinate are relative to the same origin (slugVertex subtracts it).
// - Band texture, from a glyph's `bandStart`: hbands headers (count, offset) for horizontal
//   bands (bottom to top), then vbands headers for vertical bands (left to right), then
//   hbands × vbands cell texels (core/slug_cells.h; cell (bx, by) at by · vbands + bx), then
//   the lists of (texel x, texel y) of curves. Offsets count from `bandStart`; texel i of the
//   texture is (i mod 4096, i div 4096), so a glyph's data may continue on the next row.
// - Horizontal lists hold curves whose y-range meets the band (grown by kSlugBandOverlapEm and
//   slugBandGrowthEm), sorted by descending max x (the early exit); straight horizontal curves are
//   never listed there. Vertical lists likewise in x, sorted by descending max y. Each list is
//   followed by the same curves sorted by ascending min (for rays towards −x / −y); a band
//   whose list equals the previous band's shares it.
// - Inline lists (ours: one fetch a curve instead of an entry, then two curve texels): an
//   RGBA32UI texture indexed like the band texture, 4096 wide; for the band texel i of a list
//   entry, precision 16: texel i = packHalf2x16 of (p0, p1, p2, 0); precision 32: texels 2i,
//   2i + 1 = float bits of (p0, p1) and (p2, 0, 0). For the band texel i of a cell, inline
//   texel i · stride = (the cell's R | G << 16, start of the horizontal list the cell's rays
//   walk, start of the vertical one, horizontal count | vertical count << 16): list starts
//   are band texel indices (absolute), already the reverse list where the cell chose −x / −y,
//   so a pixel starts with one fetch. Other texels are 0.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "font_loader.h"
#include "result.h"
#include "settings.h"

namespace gs {

constexpr int kSlugTextureWidth = 4096;
/// Most bands a glyph may have: fixed counts are 1–32 (slug.hbands), auto may go to 64.
constexpr int kSlugMaxBands = 64;
constexpr int kSlugMaxFixedBands = 32;
/// Bands grow by this much on both sides, so a curve on a boundary (and a sample whose
/// band index rounds either way in fp32) finds the curve in both bands.
constexpr double kSlugBandOverlapEm = 1.0 / 16384.0;

/// The auto band count's entry budget: list entries per direction ≤ budget × curves + bands.
constexpr double kSlugAutoBudget = 4;

/// Why `s` cannot be built (band counts outside 1–32 and not 0 = auto, precision not 16 or 32,
/// ss_min_px not positive), or nothing: the one check of SlugSettings, made by buildSlugData.
Result<void> checkSlugSettings(const SlugSettings& s);
/// Extra growth of every band, em, for the settings' AA: ss samples and exact's pixel heights
/// reach half a pixel at slug.ss_min_px, so their bands widen by that much; 0 for the others.
double slugBandGrowthEm(const SlugSettings& s);

/// One glyph's place in the textures: what a vertex needs to find its bands.
struct SlugGlyphInfo {
    uint32_t glyph = 0;
    bool empty = true;         // no curves: draw nothing
    uint32_t bandStart = 0;    // band texel index (linear) of the first header
    int hbands = 0, vbands = 0;
    Box emBox;                 // exact bounds of the quantised curves, em: the quad
    Vec2 originEm{0.0};        // the curves, bands and vertex em are relative to it (slugCurveOrigin)
    // Band index = floor(em · scale + offset), clamped; fp32 values exactly as the shader uses them.
    float bandScaleX = 0, bandScaleY = 0, bandOffsetX = 0, bandOffsetY = 0;
    // Statistics of this glyph.
    int curves = 0;            // curves stored (degenerate ones dropped)
    int hMaxCurves = 0, vMaxCurves = 0;
    double hMeanCurves = 0, vMeanCurves = 0;
    int bandTexels = 0;        // headers + cells + list entries
    int solidCells = 0, emptyCells = 0;  // cells no curve meets, winding ≠ 0 and = 0
};

struct SlugData {
    int precision = 16;
    float expandEm = 0;                // the bands' growth beyond kSlugBandOverlapEm (slugBandGrowthEm)
    int curveRows = 0;
    std::vector<uint16_t> curveHalf;   // precision 16: RGBA16F bits, 4096 × curveRows × 4
    std::vector<float> curveFloat;     // precision 32: RGBA32F, 4096 × curveRows × 4
    int bandRows = 0;
    std::vector<uint16_t> bandTexels;  // RG16UI, 4096 × bandRows × 2
    int inlineRows = 0;                // bandRows × (1 or 2 for precision 32)
    std::vector<uint32_t> inlineTexels;  // RGBA32UI, 4096 × inlineRows × 4
    std::vector<SlugGlyphInfo> glyphs; // in the order asked
    std::size_t gpuBytes() const;
};

/// IEEE half-float conversions (round to nearest even; subnormals kept).
uint16_t halfFromFloat(float f);
float floatFromHalf(uint16_t h);
/// The value the curve texture stores for `v` at `precision` bits.
float quantiseSlug(double v, int precision);

/// The curve lists of one glyph's bands, from quantised curves (for tests and the builder).
struct SlugGlyphBands {
    std::vector<std::vector<int>> h, v;        // curve indices per band, by descending max along the ray
    std::vector<std::vector<int>> hRev, vRev;  // the same curves by ascending min (rays towards −x / −y)
};
/// Bands of quantised curves over box `emBox` with the given counts (1–32 each).
SlugGlyphBands buildGlyphBands(const std::vector<QuadCurve>& curves, const Box& emBox, int hbands, int vbands,
                               double expandEm, float& scaleX, float& scaleY, float& offsetX, float& offsetY);

/// Band counts for quantised curves over `emBox`: the settings' fixed counts, or for a count of
/// 0 (auto, 1–64) the one with the smallest largest list within the entry budget, ties going
/// to the smaller mean list, then to fewer bands.
void chooseSlugBandCounts(const std::vector<QuadCurve>& curves, const Box& emBox, const SlugSettings& settings,
                          double autoBudget, int& hbands, int& vbands);

/// The point a glyph's curves are stored relative to: the centre of `outline`'s bounds rounded
/// to 1/64 em (exact in every format; (0, 0) for an empty outline).
Vec2 slugCurveOrigin(const Outline& outline);
/// The curves of `outline` as the shader sees them, in the glyph's em: each point quantised
/// relative to slugCurveOrigin(outline) and the origin added back (exact in double), contours
/// closed exactly, degenerate (single-point) curves dropped.
std::vector<std::vector<QuadCurve>> quantiseOutline(const Outline& outline, int precision);

/// Builds the textures for `outlines` (one per glyph, `ids[i]` naming it) with the settings'
/// bands, precision and AA growth (for exact: the overlaps removed under the fill rule,
/// core/overlap_removal.h); the error names `where` and the glyph when a glyph's band
/// data passes the 16-bit offsets, or the setting checkSlugSettings refuses.
Result<SlugData> buildSlugData(const std::vector<const Outline*>& outlines, const std::vector<uint32_t>& ids,
                               const SlugSettings& settings, const std::string& where,
                               double autoBudget = kSlugAutoBudget);
/// The font whose curves Slug draws with `slug`: `font`, or for the exact coverage its sibling at
/// exactCurveToleranceEm (font.cubic_tolerance_em=auto splits a CFF font's cubics finer there).
Result<std::shared_ptr<const Font>> slugCurvesFont(const std::shared_ptr<const Font>& font, const FontSettings& fontSettings,
                                                   const SlugSettings& slug);
/// The same for glyphs of a font (outlines loaded through the font's cache).
Result<SlugData> buildSlugData(const Font& font, const std::vector<uint32_t>& glyphs, const SlugSettings& settings,
                               double autoBudget = kSlugAutoBudget);
/// What buildSlugData reads of `settings` and `autoBudget`, as text: two settings with the same
/// key build the same data (avg and wa share theirs; ss and exact grow the bands, exact also
/// removes overlaps under the fill rule). A build cache's key (core/gl/build_cache.h).
std::string slugDataKey(const SlugSettings& settings, double autoBudget = kSlugAutoBudget);

}  // namespace gs
