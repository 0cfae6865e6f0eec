// One headless GL context for every GPU test in the binary (created on first use).
#pragma once
#include <gtest/gtest.h>

#include <memory>

#include "gl_context.h"

namespace gs::test {

inline HeadlessContext* gpuContext() {
    static auto ctx = HeadlessContext::create();
    return ctx.ok() ? ctx.value().get() : nullptr;
}

}  // namespace gs::test

/// Fails the test (never skips) when no context can be made: CI must have llvmpipe.
#define GS_REQUIRE_GPU()                                                              \
    do {                                                                              \
        if (!gs::test::gpuContext()) FAIL() << "no OpenGL 4.5 context through EGL"; \
    } while (0)

namespace gs::test {

/// A fixture whose every test needs the context (GS_REQUIRE_GPU before the test body); a GPU
/// suite derives its own class from it, named for the suite.
class GpuTest : public ::testing::Test {
protected:
    void SetUp() override { GS_REQUIRE_GPU(); }
};

}  // namespace gs::test
