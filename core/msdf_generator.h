// Multi-channel signed distance fields (Chlumský 2015; thesis 3.2): per-channel signed
// pseudo-distance to coloured edges of the glyph's visible boundary (overlaps resolved), the
// sign of every texel from the winding number, an error-correction pass that turns texels
// whose bilinear median would draw a false edge back into true distance, and a refinement of
// the 8- or 16-bit codes against the exact field between texels. MTSDF adds the true distance as
// a fourth channel. It does not pack atlases (glyph_atlas) or draw (shaders/msdf.frag).
#pragma once
#include <algorithm>

#include "distance_field.h"
#include "settings.h"

namespace gs {

struct MsdfStats {
    int edges = 0;            // coloured edges after overlap resolution and splitting
    int corners = 0;
    int signFixes = 0;        // texels whose median had the wrong sign (set to true distance)
    int correctedTexels = 0;  // texels turned into true distance by error correction
    int refinedTexels = 0;    // texels nudged by one 8-bit step towards the exact field
};

/// The MSDF (3 channels) or MTSDF (4, true distance in the last) of one glyph, on
/// fieldGridFor(outline, res, spread, channels); inside positive, encoded as the SDF is, in 8 bits
/// or (settings.bits = 16) in DistanceField::texels16.
DistanceField generateMsdf(const Outline& outline, const MsdfSettings& settings, MsdfStats* stats = nullptr);

/// Median of three, the MSDF reconstruction.
inline double median3(double a, double b, double c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); }

/// What the shader reconstructs at em point `p`: the field's channels decoded to texels,
/// filtered bilinearly with clamped edges, then the median of the first three (or the one
/// channel of an SDF); `channel` = 3 reads an MTSDF's true distance instead.
double reconstructTexels(const DistanceField& field, Vec2 p, int channel = -1);

}  // namespace gs
