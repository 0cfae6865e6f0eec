// parallelFor: runs fn(i) for i in [0, n) on the machine's cores. Generators are pure per
// glyph, so glyphs build independently; fn must not touch shared state without a lock.
#pragma once
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace gs {

template <class F>
void parallelFor(std::size_t n, F&& fn) {
    std::size_t workers = std::min<std::size_t>(n, std::max(1u, std::thread::hardware_concurrency()));
    if (workers <= 1) {
        for (std::size_t i = 0; i < n; ++i) fn(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < workers; ++w)
        pool.emplace_back([&] {
            for (std::size_t i = next++; i < n; i = next++) fn(i);
        });
    for (auto& t : pool) t.join();
}

}  // namespace gs
