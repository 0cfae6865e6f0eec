// The error-driven hybrid's region (`hybrid-error`, thesis 9.2 made concrete): where the SDF's
// reconstruction, measured against the exact reference coverage at a few display sizes, is
// worse than Slug's by more than hybrid.max_error grey levels. CPU models of both shaders
// (hybrid_sdf.frag, slug_common.glsl) live here; it draws nothing and touches no GL.
#pragma once
#include <cstddef>
#include <vector>

#include "coverage_image.h"
#include "hybrid_regions_field.h"
#include "settings.h"

namespace gs {

/// hybrid_sdf.frag's signed distance at em point `p`, texels, inside > 0: channel 0 of the
/// field filtered bilinearly (clamp to edge) and decoded.
double hybridSdfTexels(const HybridField& field, Vec2 p);

/// hybrid_sdf.frag on the CPU: bilinear filtering of channel 0 of the field at em point `p`
/// (clamp to edge), decoded to texels, divided by texels per pixel, then the linear step (or smoothstep).
double sdfModelCoverage(const HybridField& field, Vec2 p, double pxPerEm, bool smoothStep);

/// slug_common.glsl's coverage on the CPU, in double precision on the curves given: rays
/// towards +x and +y, each crossing adding clamp(x · ppe + 1/2, 0, 1), combined by `aa`
/// (average, three rays a direction, or weights from the slope at the nearest crossing), or for
/// exact the pixel's area (core/slug_exact); nonzero rule. The curves are binned by their control
/// points' extent, standing in for Slug's bands.
class SlugModel {
public:
    explicit SlugModel(const Outline& outline);
    /// Coverage in [0, 1] of the pixel centred at em point `p`, `pxPerEm` pixels per em.
    double coverage(Vec2 p, double pxPerEm, SlugAa aa) const;

private:
    struct Ray;
    void castRay(Vec2 p, double ppe, double offsetEm, bool vertical, bool wa, Ray& r) const;
    double exactCoverage(Vec2 p, double ppe) const;
    std::vector<QuadCurve> curves_;
    Box box_;
    int bins_ = 1;
    std::vector<std::vector<int>> rows_, cols_;  // curve indices whose control points meet a bin
};

/// Exact reference coverage of `outline` drawn at `sizePx` on a width × height pixel grid whose
/// pen is pen0 + (a, b) / n, for each phase a, b < n. Up to maxSummedCells cells at n × the
/// size, from one rasterization there: the pixel at a phase is an n × n block of those cells
/// and coverage (area) adds, so every phase is box sums of one summed-area table (n² times fewer
/// rasterizations; the initials' error mask 9.96 → 6.78 s). Past that, each phase is rasterized
/// on its own, so memory stays at one image of the grid (hybrid.sdf_res up to 1024 measures at
/// 4096 px per em).
class PhasedReference {
public:
    static constexpr std::size_t kMaxSummedCells = std::size_t(1) << 22;  // 32 MB of doubles
    PhasedReference(const Outline& outline, Vec2 pen0, double sizePx, int width, int height, int phases,
                    std::size_t maxSummedCells = kMaxSummedCells);
    /// Phase (a, b), row 0 at the top; valid until the next call.
    const CoverageImage& phase(int a, int b);

private:
    const Outline& outline_;
    Vec2 pen0_;
    double size_;
    int n_, stride_ = 0;
    CoverageImage image_;
    std::vector<double> sat_;  // inclusive prefix sums of the cells at n × the size, stride_ wide; empty past the limit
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

/// Sub-pixel phases per axis the error mask measures at `scale` (× the SDF resolution): enough
/// that a texel sees at least four pixel centres across, and never fewer than two.
/// Two diagonal phases (centres on texel centres and on texel corners) fitted the mask to the
/// one alignment where pixels and texels line up and misled elsewhere: on Open Sans at 48 px it
/// drew Slug where it lost (1.31 grey RMSE against 1.24 with no Slug at all; this grid: 1.16).
int errorMaskPhases(double scale);

/// Measures `field` (the SDF of `outline`) at each scale, over errorMaskPhases(scale)² sub-pixel
/// phases of the pixel grid. Over the pixel centres that fall in a texel, the RMS error
/// against the exact reference is taken for the SDF and for Slug; the texel is
/// marked when the SDF's exceeds Slug's by more than maxErrorGrey (grey levels, 0–255). Per
/// texel rather than per pixel, because both methods' errors along a curve alternate in sign
/// from pixel to pixel, and single pixels where Slug happens to win would scatter Slug everywhere.
ErrorMask measureSdfError(const Outline& outline, const HybridField& field, const ErrorMaskOptions& options);

/// Radius of the selector around a marked texel's centre, texels: just past its half-diagonal,
/// so the marked cell itself goes to Slug. The filter's reach (bilinear, one-pixel step) is
/// already inside the measurement, taken at pixel centres through the shader's own filter; a
/// further 3 × 3 dilation (radius 1.5) measured worse on Open Sans (48/96/192 px: 1.34/0.98/0.71
/// against 1.16/0.94/0.67 grey RMSE, llvmpipe) for more Slug pixels.
constexpr double kErrorReachTexels = 0.75;

/// A selector channel of `hybrid-error`: seedSelector over the marked texels' centres with
/// radius kErrorReachTexels.
std::vector<uint8_t> errorSelector(const ErrorMask& mask);

}  // namespace gs
