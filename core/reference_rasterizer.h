// The exact reference: box-filtered coverage (area of each pixel inside the shape, nonzero
// rule) in double precision, of the font's own curves (a CFF font's cubics, not the methods'
// quadratics), and the thesis's N×N supersampler for comparison.
// It renders outlines already placed in image space; placing glyphs is text_layout's job.
#pragma once
#include <functional>
#include <vector>

#include "coverage_image.h"
#include "outline.h"

namespace gs {

/// Maps an em-space point of a glyph to image space (pixels, y down).
using PointTransform = std::function<Vec2(Vec2)>;

/// The usual placement: pen at `penPx`, `sizePx` pixels per em, y flipped.
PointTransform placeGlyph(Vec2 penPx, double sizePx);

/// Closed polygons in image space, flattened from outlines within `tolerancePx`.
using Polygons = std::vector<std::vector<Vec2>>;
/// Flattens `outline` through `transform`: its cubic contours where it has them (the font's own
/// curves), else its quadratics. Curves are subdivided in em space finely enough that the
/// transformed polyline stays within `tolerancePx` (transform must be near-affine per curve).
void appendFlattened(const Outline& outline, const PointTransform& transform, double pxPerEm,
                     double tolerancePx, Polygons& out);

/// Default flattening tolerance: keeps every pixel within 0.05/255 of the exact area.
constexpr double kReferenceTolerancePx = 1e-4;

/// Adds nothing, replaces `image`'s coverage with the exact nonzero coverage of the polygons.
void rasterizePolygons(const Polygons& polygons, CoverageImage& image);

/// Exact coverage of one glyph placed by `transform` (em → px), written into `image`: its cubic
/// contours where it has them, else its quadratics.
void rasterizeReference(const Outline& outline, const PointTransform& transform, double pxPerEm,
                        CoverageImage& image);

/// Thesis 6.1: N×N point samples per pixel, nonzero winding from the exact quadratics (a CFF
/// glyph's cubics split into quadratics within kReferenceTolerancePx).
void rasterizeSupersampled(const Outline& outline, Vec2 penPx, double sizePx, int samplesPerAxis,
                           CoverageImage& image);

}  // namespace gs
