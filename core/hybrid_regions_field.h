// The hybrids' distance field: the SDF of thesis 3 (true distance to the nearest quadratic of
// the filled region's boundary, sign from the winding number) at hybrid.sdf_res, stored in 16 bits instead of 8, plus the
// selector channels of combined shading and the error-driven hybrid. It draws nothing.
//
// Why 16 bits: where the hybrids keep the SDF (away from corners) at large sizes, the 8-bit
// step (2·spread/255 texels) is what remains: ±0.047 px of edge position at 192 px, up to ±12
// grey levels along every straight edge. 16 bits remove it at twice the field memory, and the
// spread (4 texels) still covers the anti-aliasing ramp at 12 px.
#pragma once
#include <cstdint>
#include <vector>

#include "distance_field.h"

namespace gs {

struct HybridField {
    FieldGrid grid;                 // channels: 1 (SDF), 2 (+ corner selector), 4 (+ three error selectors)
    std::vector<uint16_t> texels;   // width × height × channels, row v = 0 first; UNORM16
    double buildMs = 0;
    /// Channel `ch` of texel (u, v) as the GPU reads it, in [0, 1].
    double value(int u, int v, int ch = 0) const {
        return texels[(static_cast<std::size_t>(v) * grid.width + u) * grid.channels + ch] / 65535.0;
    }
};

/// The 16-bit SDF of `outline` on fieldGridFor(outline, res, spreadTexels, 1): encoded as
/// (clamp(d) + spread) / (2 spread), d in texels, inside positive.
HybridField generateHybridSdf(const Outline& outline, double res, double spreadTexels);

/// Appends 8-bit selector channels (seedSelector's encoding) to `field`, widened to 16 bits.
void appendSelectors(HybridField& field, const std::vector<std::vector<uint8_t>>& selectors);

}  // namespace gs
