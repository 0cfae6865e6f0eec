// The texel grid shared by the SDF and MSDF generators and their renderers: where a glyph's
// field sits in em space and how its distances are encoded in 8 bits (thesis 3.3) or 16.
#pragma once
#include <cstdint>
#include <vector>

#include "outline.h"

namespace gs {

/// Texel (u, v) of a glyph's field has its centre at em point
/// originEm + ((u + 0.5) / res, (v + 0.5) / res); v grows upwards (y up, like the outline).
struct FieldGrid {
    int width = 0, height = 0;  // texels
    int channels = 1;           // 1 (SDF), 3 (MSDF) or 4 (MTSDF)
    double res = 64;            // texels per em
    double spreadTexels = 4;    // distances clamp at ±spread
    Vec2 originEm{0.0};         // em position of texel (0, 0)'s lower-left corner
    Box boundsEm;               // the outline's bounds the grid was padded from

    Vec2 texelCenterEm(int u, int v) const { return originEm + (Vec2(u, v) + 0.5) / res; }
};

/// The grid for an outline: its bounds padded by the spread plus one texel, so bilinear
/// filtering at the quad's edge still reads clamped "far outside" values.
FieldGrid fieldGridFor(const Outline& outline, double res, double spreadTexels, int channels);

/// Thesis 3.3: d_c = round((clamp(d_t) + spread) / (2 spread) · 255), d_t in texels, inside > 0.
inline uint8_t encodeDistance(double distanceTexels, double spreadTexels) {
    double d = distanceTexels < -spreadTexels ? -spreadTexels : (distanceTexels > spreadTexels ? spreadTexels : distanceTexels);
    double v = (d + spreadTexels) / (2.0 * spreadTexels) * 255.0;
    return static_cast<uint8_t>(v + 0.5);
}

/// The same mapping onto 0–65535 (UNORM16): a code step of 2·spread/65535 texels.
inline uint16_t encodeDistance16(double distanceTexels, double spreadTexels) {
    double d = distanceTexels < -spreadTexels ? -spreadTexels : (distanceTexels > spreadTexels ? spreadTexels : distanceTexels);
    double v = (d + spreadTexels) / (2.0 * spreadTexels) * 65535.0;
    return static_cast<uint16_t>(v + 0.5);
}

/// The 8-bit code nearest a 16-bit one (the same value in [0, 1]).
inline uint8_t narrowCode(uint16_t code16) { return static_cast<uint8_t>((code16 * 255 + 32767) / 65535); }

struct DistanceField {
    FieldGrid grid;
    std::vector<uint8_t> texels;     // width × height × channels, row v = 0 first (bottom row)
    std::vector<uint16_t> texels16;  // a 16-bit field's codes, laid out as `texels` (which then holds
                                     // the nearest 8-bit codes, for views); empty for an 8-bit field
    double buildMs = 0;
    bool is16Bit() const { return !texels16.empty(); }
    uint8_t at(int u, int v, int ch = 0) const {
        return texels[(static_cast<std::size_t>(v) * grid.width + u) * grid.channels + ch];
    }
    /// Channel `ch` of texel (u, v) as the GPU reads it, in [0, 1]: 16-bit codes where there are.
    double value(int u, int v, int ch = 0) const {
        std::size_t i = (static_cast<std::size_t>(v) * grid.width + u) * grid.channels + ch;
        return is16Bit() ? texels16[i] / 65535.0 : texels[i] / 255.0;
    }
};

}  // namespace gs
