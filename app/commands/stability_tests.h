// The six tests of `stability` (docs/protocols.md "Stability"): each lays out its shots, measures every
// method through stability_shots and appends one JSON result per method (and size or case).
// Option parsing, the summary and the file are stability_command.cpp's.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "shaping_options.h"
#include "stability_shots.h"

namespace gs::cli {

struct StabilityOptions {
    std::vector<double> sizesPx = {12, 24, 48, 96, 192};  // shimmer, rotation and tilt
    bool quick = false;                                   // fewer offsets, angles, scale steps, glyphs
    double magnifyEmPx = 20000;                           // on-screen em of the corner test
    double magnifyBasePx = 64;                            // the scene's (intended display) size there
    int magnifyViewportPx = 256;
    double tiltDistance = 1.5;                            // camera distance, image heights
    ShapingOptions shaping;                               // how the motion tests' text is laid out
};

struct StabilityRun {
    std::shared_ptr<const Font> font;
    std::vector<MethodUnderTest>& methods;
    StabilityTargets& targets;
    const StabilityOptions& options;
    nlohmann::json& results;  // one object per method and test (and size or case) is appended
};

/// (1) 16 sub-pixel offsets (4 × 4 grid of 0, ¼, ½, ¾ px) of a short text: ink and RMSE spread.
Result<void> testShimmer(StabilityRun& run, double sizePx);
/// (2) Rotation about the image centre, 0–90° in 7.5° steps.
Result<void> testRotation(StabilityRun& run, double sizePx);
/// (3) A text block tilted under perspective (pitch, then yaw, 15–75°) against the projected outline.
Result<void> testTilt(StabilityRun& run, double sizePx);
/// (4) A few glyphs from 6 to 2000 px per em in steps of √2; where RMSE crosses 2, 5 and 10.
Result<void> testScale(StabilityRun& run);
/// (5) One corner at an on-screen em of `magnifyEmPx` in a small viewport.
Result<void> testMagnify(StabilityRun& run);
/// (6) The synthetic torture outlines (stability_torture.h) at 16 and 48 px per em.
Result<void> testTorture(StabilityRun& run);

/// The scale sweep's sizes: 6 px × √2^k up to 2000 (quick: × 2 up to 384).
std::vector<double> scaleSweepSizes(bool quick);

/// Where a sweep's error crosses `thresholdGrey`, walking up and down from its best size;
/// crossing sizes are interpolated in log size (see the JSON definitions).
nlohmann::json sweepCrossing(const std::vector<double>& sizesPx, const std::vector<double>& rmse, double thresholdGrey);

}  // namespace gs::cli
