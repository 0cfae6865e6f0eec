#include "bench_timing.h"

#include <algorithm>
#include <chrono>

#include <glm/mat4x4.hpp>

namespace gs::cli {

Result<Timing> timeDraws(MethodRenderer& r, OffscreenTarget& target, const DeviceInfo& dev, int warmup, int frames,
                         int repeats, double budgetS) {
    Timing t;
    t.timer = dev.software ? "cpu-finish" : "gl-timer-query";
    target.bind();
    DrawParams p;
    p.viewportPx = glm::vec2(target.width(), target.height());
    glm::mat4 base = imageTransform(target.width(), target.height());
    GLuint q = 0;
    glGenQueries(1, &q);
    Query query(q);
    auto start = std::chrono::steady_clock::now();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (int rep = 0; rep < repeats; ++rep) {
        for (int f = 0; f < warmup + frames; ++f) {
            glClearColor(1, 1, 1, 1);
            glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            // The transform is re-sent every frame (a new matrix object each time, as an engine would).
            p.transform = base;
            auto c0 = std::chrono::steady_clock::now();
            if (!dev.software) glBeginQuery(GL_TIME_ELAPSED, q);
            r.draw(p);
            if (!dev.software) glEndQuery(GL_TIME_ELAPSED);
            glFinish();
            auto c1 = std::chrono::steady_clock::now();
            if (glGetGraphicsResetStatus() != GL_NO_ERROR)
                return makeError("The GPU context was reset during the benchmark of " + r.id() + "; no figure is valid.");
            double ms;
            if (dev.software) {
                ms = std::chrono::duration<double, std::milli>(c1 - c0).count();
            } else {
                GLint ready = 0;
                glGetQueryObjectiv(q, GL_QUERY_RESULT_AVAILABLE, &ready);
                if (!ready) return makeError(r.id() + ": timer query result not available after glFinish.");
                GLuint64 ns = 0;
                glGetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);
                ms = static_cast<double>(ns) / 1e6;
                if (!(ms > 0.0) || ms > 10000.0)
                    return makeError(r.id() + ": implausible timer query result (" + std::to_string(ms) + " ms).");
            }
            if (f >= warmup) t.frameMs.push_back(ms);
            double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (elapsed > budgetS && !t.frameMs.empty()) break;
        }
        double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (elapsed > budgetS) break;
    }
    glDisable(GL_BLEND);
    std::string err = glErrorText();
    if (!err.empty()) return makeError(r.id() + ": " + err + " during the benchmark.");
    return t;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace gs::cli
