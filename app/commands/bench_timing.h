// Timing the text's draws (docs/protocols.md "Performance"): GL timer queries bracketing only the
// renderer's state binding and draws, every frame finished and checked (reset status, query
// availability, plausible values); CPU time around draw and glFinish on a software renderer.
// Shared by `bench` and the inspector's chart panel.
#pragma once
#include <string>
#include <vector>

#include "gl_context.h"
#include "gl_objects.h"
#include "method_renderer.h"

namespace gs::cli {

struct Timing {
    std::vector<double> frameMs;  // the timed frames (warm-up excluded), ms
    std::string timer;            // "gl-timer-query" or "cpu-finish"
};

/// Times `frames` draws after `warmup`, `repeats` times, within `budgetS` seconds in all
/// (at least one timed frame), into `target`.
Result<Timing> timeDraws(MethodRenderer& r, OffscreenTarget& target, const DeviceInfo& dev, int warmup, int frames,
                         int repeats, double budgetS);

double median(std::vector<double> v);

}  // namespace gs::cli
