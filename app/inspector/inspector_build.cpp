#include "inspector_build.h"

#include <algorithm>

namespace gs::inspector {

void BuildJob::Progress::report(const char* name, double f) {
    std::lock_guard lock(mutex);
    // Glyphs finish out of order across the stage's threads: keep the furthest fraction.
    if (stage != name) stage = name, fraction = 0;
    fraction = std::max(fraction, std::clamp(f, 0.0, 1.0));
}

BuildJob::BuildJob(Kind kind, std::string key, std::unique_ptr<MethodRenderer> fresh, MethodRenderer* renderer,
                   cli::TextScene scene)
    : kind_(kind),
      key_(std::move(key)),
      fresh_(std::move(fresh)),
      renderer_(renderer),
      scene_(std::move(scene)),
      start_(std::chrono::steady_clock::now()) {
    worker_ = std::thread([this] {
        result_ = renderer_->prepare(scene_.scene, &progress_);
        finished_.store(true);
    });
}

BuildJob::~BuildJob() {
    cancel();
    if (worker_.joinable()) worker_.join();
}

Result<std::shared_ptr<PreparedScene>> BuildJob::take() {
    if (worker_.joinable()) worker_.join();
    return std::move(result_);
}

std::string BuildJob::stage() const {
    std::lock_guard lock(progress_.mutex);
    return progress_.stage;
}

double BuildJob::fraction() const {
    std::lock_guard lock(progress_.mutex);
    return progress_.fraction;
}

double BuildJob::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace gs::inspector
