// The quality protocol of docs/protocols.md for one method, font, size and glyph set, for GPU tests.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "offscreen_render.h"
#include "quality_runner.h"
#include "scene_reference.h"
#include "test_helpers.h"

namespace gs::test {

/// RMSE of `method` with settings `s` on fonts/`font` at `size` px over `glyphs` (a protocol
/// glyph spec, e.g. "ascii" or "HMW"); a failure fails the test and returns an empty run.
inline QualityRun measureQuality(const std::string& method, const Settings& s, const std::string& font, double size,
                                 const std::string& glyphs) {
    auto f = loadFont(font);
    EXPECT_TRUE(f) << font;
    if (!f) return {};
    auto r = createRenderer(method, s);
    EXPECT_TRUE(r.ok()) << r.error();
    if (!r.ok()) return {};
    ReferenceCache refs;
    OffscreenTarget target;
    GlyphSet set = protocolGlyphs(*f, glyphs);
    auto run = runQuality(*r.value(), f, set, size, refs, target);
    EXPECT_TRUE(run.ok()) << run.error();
    return run.ok() ? run.value() : QualityRun{};
}

}  // namespace gs::test
