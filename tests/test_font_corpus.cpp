// Issue 8's corpus: fonts of varied construction from the Debian packages that test.sh installs
// (TrueType quadratics, CFF and Type 1 cubics, italics, a script face, monospace) load every
// printable ASCII glyph and draw it with every method at one size, with
// a finite RMSE against the exact reference that is below a bound no broken method meets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gpu_test_env.h"
#include "quality_runner.h"
#include "settings.h"

namespace {

namespace fs = std::filesystem;

// Each stands for a kind of outline the tool must read.
const char* kCorpus[] = {
    "DejaVuSans.ttf",             // TrueType, hinted, large glyph set
    "DejaVuSerif-Bold.ttf",       // TrueType serif, heavy
    "DejaVuSansMono.ttf",         // TrueType monospace
    "LiberationSerif-Italic.ttf", // TrueType italic
    "LiberationMono-Regular.ttf", // TrueType monospace, metric-compatible
    "FreeSerifBoldItalic.ttf",    // TrueType, converted from Type 1 (dense points)
    "FreeMono.ttf",               // TrueType, thin strokes
    "C059-Italic.otf",            // CFF italic
    "URWGothic-Book.otf",         // CFF geometric sans (circles)
    "Z003-MediumItalic.otf",      // CFF script: long overlapping curves
    "NimbusSansNarrow-Bold.otf",  // CFF condensed
    "NimbusRoman-Regular.pfb",    // Type 1 (PostScript), through FreeType
    "Cantarell-Regular.otf",      // CFF
};

std::string findFont(const std::string& name) {
    std::error_code ec;
    for (const char* root : {"/usr/share/fonts", "/usr/local/share/fonts"})
        for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
             it.increment(ec))
            if (it->path().filename() == name) return it->path().string();
    return "";
}

// At 16 px the thesis's methods stay below about 6 grey levels of mean RMSE (measured on these
// fonts: see the failure message); a method that drew nothing would give about 30–60.
// Under AddressSanitizer (test.sh's second run) a glyph costs several times as much: there a
// dozen varied shapes stand in for the ASCII set (every ASCII glyph still loads and validates).
#if defined(__SANITIZE_ADDRESS__)
const char* kDrawn = "AgQ@&8?sWix%";
#else
const char* kDrawn = "ascii";
#endif

constexpr double kSizePx = 16;
constexpr double kMaxMeanRmse = 15;
constexpr double kMaxGlyphRmse = 40;

}  // namespace

TEST(FontCorpus, EveryFontDrawsItsAsciiWithEveryMethod) {
    GS_REQUIRE_GPU();
    gs::OffscreenTarget target;
    for (const char* name : kCorpus) {
        std::string path = findFont(name);
        ASSERT_FALSE(path.empty()) << name << " is not installed (scripts/setup-common.sh lists its package)";
        auto loaded = gs::Font::load(path);
        ASSERT_TRUE(loaded.ok()) << loaded.error();
        std::shared_ptr<const gs::Font> font = loaded.value();
        gs::GlyphSet set = gs::protocolGlyphs(*font, "ascii");
        EXPECT_TRUE(set.skipped.empty()) << name << " lost " << set.skipped.size() << " ASCII glyphs";
        for (const auto& g : set.glyphs) {
            auto glyph = font->glyph(g.glyph);
            ASSERT_TRUE(glyph.ok()) << glyph.error();
            ASSERT_TRUE(glyph.value()->outline.validate(name).ok());
        }
        gs::GlyphSet drawn = gs::protocolGlyphs(*font, kDrawn);
        ASSERT_TRUE(drawn.skipped.empty()) << name;
        gs::ReferenceCache refs;
        for (const auto& m : gs::methodList()) {
            auto renderer = gs::createRenderer(m.id, gs::Settings{});
            ASSERT_TRUE(renderer.ok()) << m.id << ": " << renderer.error();
            auto run = gs::runQuality(*renderer.value(), font, drawn, kSizePx, refs, target);
            ASSERT_TRUE(run.ok()) << name << ", " << m.id << ": " << run.error();
            const gs::QualityRun& q = run.value();
            ASSERT_EQ(q.glyphs.size(), drawn.glyphs.size()) << name << ", " << m.id;
            EXPECT_TRUE(std::isfinite(q.rmse.mean) && std::isfinite(q.rmse.max)) << name << ", " << m.id;
            EXPECT_LT(q.rmse.mean, kMaxMeanRmse) << name << ", " << m.id;
            for (const auto& g : q.glyphs)
                EXPECT_LT(g.error.rmse, kMaxGlyphRmse)
                    << name << ", " << m.id << ", U+" << std::hex << static_cast<uint32_t>(g.glyph.codepoint);
            std::printf("  %-28s %-16s mean %6.3f  max %6.3f\n", name, m.id.c_str(), q.rmse.mean, q.rmse.max);
        }
    }
}
