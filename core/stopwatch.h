// Milliseconds since a steady-clock instant: the build times the generators and renderers report.
#pragma once
#include <chrono>

namespace gs {

inline double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace gs
