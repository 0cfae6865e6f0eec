// MSDF error correction and texel refinement, both measured against the exact field at
// sample points between texel centres, where the shader's bilinear median is what counts:
//  - correction: a cell of 2×2 texels whose filtered median departs from the exact field
//    (a channel clash: a false edge, a dent, a bridge) has texels turned into true distance
//    (all channels equal) where that draws the cell and its neighbours better;
//  - refinement: each texel near the edge is nudged where that brings the filtered median nearer
//    the exact field (rounding each texel alone ignores its neighbours): by one code of an 8-bit
//    field, by the error parabola's minimum of a 16-bit one.
// After Chlumský's error correction, but checked against the shape. It generates nothing.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "distance_field.h"

namespace gs {

/// The exact reference at an em point, in texels: the median of the exact channels with the
/// true sign (or the true distance where that median's sign is wrong).
using ExactFieldFn = std::function<double(Vec2)>;

struct FieldFitStats {
    int correctedTexels = 0;  // turned into true distance
    int refinedTexels = 0;    // moved by a step
};

/// Works in place on the first three channels of `codes`, the field's texels on `grid` laid out as
/// DistanceField::texels, each code in 0..levels (255: 8 bits, 65535: 16 bits); `trueCodes` holds
/// the encoded true distance of every texel. `correct` enables the clash correction, `refine` the
/// refinement.
FieldFitStats fitMsdfTexels(const FieldGrid& grid, std::vector<uint16_t>& codes, int levels,
                            const std::vector<uint16_t>& trueCodes, const ExactFieldFn& exact, bool correct, bool refine);

}  // namespace gs
