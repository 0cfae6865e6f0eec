// The exact reference against FreeType's anti-aliased rasterizer at 16× the size, box-filtered
// down (FreeType at 1× flattens curves coarsely; at 16× it converges — docs/protocols.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "reference_rasterizer.h"
#include "test_helpers.h"

using namespace gs;

namespace {

struct Compared {
    double rmse = 0, maxAbs = 0;
};

// Renders glyph `index` both ways with the pen at `pen` (fractional, multiples of 1/16 px): the
// reference draws `outline`, FreeType the font's glyph.
Compared compareGlyph(const Font& font, uint32_t index, const Outline& outline, double sizePx, Vec2 pen) {
    Box b = outline.bounds();
    int x0 = static_cast<int>(std::floor(pen.x + b.lo.x * sizePx)) - 2;
    int y0 = static_cast<int>(std::floor(pen.y - b.hi.y * sizePx)) - 2;
    int x1 = static_cast<int>(std::ceil(pen.x + b.hi.x * sizePx)) + 2;
    int y1 = static_cast<int>(std::ceil(pen.y - b.lo.y * sizePx)) + 2;
    int W = x1 - x0, H = y1 - y0;
    CoverageImage exact(W, H);
    rasterizeReference(outline, placeGlyph(pen - Vec2(x0, y0), sizePx), sizePx, exact);
    // FreeType at k ≥ 16×, finer where the bitmap stays small (its curve flattening error shrinks
    // with k: measured, '.' of Linux Libertine at 192 px needs 64×, its 'Q' and '@' at 400 px
    // differ by up to 3.2 grey levels at 16× and 1.1 at 32×); k is a multiple of 16 so the pen
    // (a multiple of 1/16 px) lands on the fine grid.
    double dimPx = std::max(W, H);
    int k = dimPx <= 64 ? 64 : dimPx <= 400 ? 32 : 16;
    auto ft = font.renderFreeType(index, sizePx * k, false, Vec2(0.0));
    EXPECT_TRUE(ft.ok()) << ft.error();
    const FreeTypeBitmap& bm = ft.value();
    long penX = std::lround((pen.x - x0) * k), penY = std::lround((pen.y - y0) * k);
    std::vector<double> fine(static_cast<std::size_t>(W) * H, 0.0);
    for (int y = 0; y < bm.height; ++y)
        for (int x = 0; x < bm.width; ++x) {
            long fx = penX + bm.left + x, fy = penY + bm.top + y;
            if (fx < 0 || fy < 0 || fx >= static_cast<long>(W) * k || fy >= static_cast<long>(H) * k) continue;
            fine[static_cast<std::size_t>(fy / k) * W + fx / k] += bm.pixels[static_cast<std::size_t>(y) * bm.width + x] / 255.0;
        }
    Compared c;
    double sum2 = 0;
    for (int i = 0; i < W * H; ++i) {
        double d = 255.0 * (exact.coverage[i] - fine[i] / (k * k));
        sum2 += d * d;
        c.maxAbs = std::max(c.maxAbs, std::abs(d));
    }
    c.rmse = std::sqrt(sum2 / (W * H));
    return c;
}

Vec2 penAt(double sizePx) { return Vec2(3.3125, 2.0 + std::floor(1.1 * sizePx) + 0.6875); }

// Checks every printable ASCII glyph the font has at each size, or only those of `chars`.
void checkFont(const std::string& path, const std::vector<double>& sizes,
               double cubicTolEm = kAutoCubicToleranceEm, const std::u32string& chars = U"") {
    auto font = Font::load(path, 0, cubicTolEm);
    ASSERT_TRUE(font.ok()) << font.error();
    const Font& f = *font.value();
    std::u32string set = chars;
    if (set.empty())
        for (char32_t c = 33; c <= 126; ++c) set.push_back(c);
    double worstRmse = 0, worstMax = 0;
    for (double size : sizes)
        for (char32_t c : set) {
            uint32_t g = f.glyphIndex(c);
            if (!g || f.glyph(g).value()->outline.empty()) continue;
            Compared r = compareGlyph(f, g, f.glyph(g).value()->outline, size, penAt(size));
            worstRmse = std::max(worstRmse, r.rmse);
            worstMax = std::max(worstMax, r.maxAbs);
            EXPECT_LE(r.rmse, 0.15) << path << " '" << static_cast<char>(c) << "' at " << size << " px";
            EXPECT_LE(r.maxAbs, 2.0) << path << " '" << static_cast<char>(c) << "' at " << size << " px";
        }
    std::printf("%s (cubics split within %g em): worst RMSE %.3f, worst pixel %.2f grey levels\n",
                std::filesystem::path(path).filename().c_str(), cubicTolEm, worstRmse, worstMax);
}

}  // namespace

// The reference draws a CFF font's own cubics, not the quadratics the methods draw
// (font.cubic_tolerance_em), so it matches FreeType, which draws the cubics too, at any tolerance.

TEST(ReferenceVsFreeType, OpenSansAsciiAt12_48_192) {
    checkFont(test::fontPath("OpenSans-Regular.ttf"), {12, 48, 192});
}

TEST(ReferenceVsFreeType, LinuxLibertineCffAsciiAt12_48_192) {
    checkFont(test::fontPath("LinLibertine_R.otf"), {12, 48, 192});
}

TEST(ReferenceVsFreeType, CffCurvesAt150To400PxWhateverTheCubicTolerance) {
    // Where the methods' quadratics stray by 0.15–0.4 px (10⁻³ em, twice the default) or by
    // 1.5–4 px (0.01 em), the reference still draws the font's cubics.
    checkFont(test::fontPath("LinLibertine_R.otf"), {150}, 0.001, U"QSg@");
    checkFont(test::fontPath("LinLibertine_R.otf"), {400}, 0.001, U"Q@");
    checkFont(test::fontPath("LinLibertine_R.otf"), {256}, 0.01, U"S");
}

TEST(ReferenceVsFreeType, CffBoundsCatchTheQuadraticApproximation) {
    // The bounds above can fail: the same glyphs drawn from the methods' quadratics (cubics
    // dropped) exceed them, at the old default 10⁻³ em at 150 and 400 px and at 0.01 em.
    struct Case { double tolEm, sizePx; char32_t c; };
    for (Case k : {Case{0.001, 150, U'Q'}, Case{0.001, 400, U'@'}, Case{0.01, 256, U'S'}}) {
        auto font = Font::load(test::fontPath("LinLibertine_R.otf"), 0, k.tolEm);
        ASSERT_TRUE(font.ok()) << font.error();
        uint32_t g = font.value()->glyphIndex(k.c);
        Outline quadratics = font.value()->glyph(g).value()->outline;
        ASSERT_FALSE(quadratics.cubicContours.empty());
        quadratics.cubicContours.clear();
        Compared r = compareGlyph(*font.value(), g, quadratics, k.sizePx, penAt(k.sizePx));
        std::printf("'%c' at %g px, quadratics within %g em: RMSE %.3f, worst pixel %.2f grey levels\n",
                    static_cast<char>(k.c), k.sizePx, k.tolEm, r.rmse, r.maxAbs);
        EXPECT_GT(r.maxAbs, 2.0) << static_cast<char>(k.c) << " at " << k.sizePx << " px";
    }
}

TEST(ReferenceVsFreeType, UntunedFontsHoldTheSameBounds) {
    // Fonts the reference was not developed on, installed by test.sh from Debian packages.
    for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                          "/usr/share/fonts/truetype/liberation2/LiberationSerif-Italic.ttf",
                          "/usr/share/fonts/opentype/urw-base35/NimbusRoman-Regular.otf",
                          "/usr/share/fonts/opentype/cantarell/Cantarell-Regular.otf"}) {
        ASSERT_TRUE(std::filesystem::exists(p)) << p << " missing: test.sh installs it";
        checkFont(p, {48});
    }
}
