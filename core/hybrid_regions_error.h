// The error-driven hybrid's region (`hybrid-error`, thesis 9.2 made concrete): where the SDF's
// reconstruction, measured against the exact reference coverage at a few display sizes, is
// worse than Slug's by more than hybrid.max_error grey levels. CPU models of both shaders
// (hybrid_sdf.frag, slug_common.glsl) live here; it draws nothing and touches no GL.
#pragma once
#include <vector>

#include "hybrid_regions_field.h"
#include "settings.h"

namespace gs {

/// hybrid_sdf.frag on the CPU: bilinear filtering of channel 0 of the field at em point `p`
/// (clamp to edge), decoded to texels, divided by texels per pixel, then the linear step (or smoothstep).
double sdfModelCoverage(const HybridField& field, Vec2 p, double pxPerEm, bool smoothStep);

/// slug_common.glsl's coverage on the CPU, in double precision on the unquantised curves: rays
/// towards +x and +y, each crossing adding clamp(x · ppe + 1/2, 0, 1), combined by `aa`
/// (average, three rays a direction, or weights from the slope at the nearest crossing), nonzero
/// rule. The curves are binned by their control points' extent, standing in for Slug's bands.
class SlugModel {
public:
    explicit SlugModel(const Outline& outline);
    /// Coverage in [0, 1] of the pixel centred at em point `p`, `pxPerEm` pixels per em.
    double coverage(Vec2 p, double pxPerEm, SlugAa aa) const;

private:
    struct Ray;
    void castRay(Vec2 p, double ppe, double offsetEm, bool vertical, bool wa, Ray& r) const;
    std::vector<QuadCurve> curves_;
    Box box_;
    int bins_ = 1;
    std::vector<std::vector<int>> rows_, cols_;  // curve indices whose control points meet a bin
};

struct ErrorMaskOptions {
    double maxErrorGrey = 2;             // hybrid.max_error
    std::vector<double> scales{1, 2, 4}; // display sizes measured, × the SDF resolution (px/em)
    bool smoothStep = false;             // sdf.step of the SDF being measured
    SlugAa slugAa = SlugAa::Wa;          // hybrid.slug_aa of the Slug it would be replaced by
    int slugPrecision = 16;              // curve texture bits of that Slug (its control points are rounded so)
};

struct ErrorMask {
    FieldGrid grid;                 // the SDF's grid
    std::vector<uint8_t> marked;    // per texel, row v = 0 first: 1 where the SDF lost
    int markedTexels = 0;
    int samples = 0;                // pixel centres compared
    double buildMs = 0;
};

/// Measures `field` (the SDF of `outline`) at each scale and at two sub-pixel phases (pixel
/// centres on texel centres and on texel corners). Over the pixel centres that fall in a texel,
/// the RMS error against the exact reference is taken for the SDF and for Slug; the texel is
/// marked when the SDF's exceeds Slug's by more than maxErrorGrey (grey levels, 0–255). Per
/// texel rather than per pixel, because both methods' errors along a curve alternate in sign
/// from pixel to pixel, and single pixels where Slug happens to win would scatter Slug everywhere.
ErrorMask measureSdfError(const Outline& outline, const HybridField& field, const ErrorMaskOptions& options);

/// Radius of the selector around a marked texel's centre, texels: just past its half-diagonal,
/// so the marked cell itself goes to Slug. The filter's reach (bilinear, one-pixel step) is
/// already inside the measurement, taken at pixel centres through the shader's own filter; a
/// further 3 × 3 dilation (radius 1.5) measured worse on Open Sans (48/96/192 px: 1.46/1.05/0.73
/// against 1.31/0.97/0.69 grey RMSE) for 2.7 times the Slug pixels.
constexpr double kErrorReachTexels = 0.75;

/// A selector channel of `hybrid-error`: seedSelector over the marked texels' centres with
/// radius kErrorReachTexels.
std::vector<uint8_t> errorSelector(const ErrorMask& mask);

}  // namespace gs
