// The render-and-compare step of `stability`: draws a method into a float (RGBA32F) or RGBA8
// target, so shader NaNs survive to be counted, and compares the 8-bit-quantised image with the
// exact reference (RMSE, worst pixel, ink, speckles, holes, NaNs). It lays out no scenes.
#pragma once
#include <glm/mat4x4.hpp>

#include "coverage_image.h"
#include "gl_objects.h"
#include "method_renderer.h"

namespace gs::cli {

/// Where `stability` draws: `Float` (RGBA32F, NaNs detectable) or `Rgba8` (what `quality` uses).
enum class TargetFormat { Float, Rgba8 };

struct StabilityTargets {
    TargetFormat format = TargetFormat::Float;
    OffscreenTarget floatTarget{ColorFormat::Rgba32F};
    OffscreenTarget rgba8;
};

/// A method's image in the grey convention of docs/cli.md (255 = white), plus the NaN pixel count.
struct RenderedImage {
    GreyImage grey;
    int nans = 0;  // pixels whose red channel was NaN (float target only; NaN pixels read as black)
};

/// Black text on white, premultiplied blending, `transform` layout px → clip.
Result<RenderedImage> renderStable(MethodRenderer& renderer, StabilityTargets& targets, int width, int height,
                                   const glm::mat4& transform);

/// The figures of one image against its exact reference (same size).
struct PixelError {
    double rmse = 0;        // grey levels over the whole image
    double maxAbs = 0;      // grey levels
    double ink = 0;         // Σ rendered coverage, px²
    double inkRef = 0;      // Σ reference coverage, px²
    int speckles = 0;       // |error| > 127.5 grey levels (off by more than half coverage)
    int holes = 0;          // deep-inside pixels (see kHoleDefinition) rendered with coverage < 0.5
    int nans = 0;
    int pixels = 0;
};

/// One line for the JSON `definitions`: what a hole is.
extern const char* const kHoleDefinition;

PixelError compareStable(const RenderedImage& image, const CoverageImage& reference);

}  // namespace gs::cli
