// MSDF on the CPU: edge colouring, channel distances against analytic values, corner sharpness
// and false edges against the exact reference, reconstructed as the shader does (bilinear
// channels, median, linear step). The boundary it measures to: test_overlap_removal.cpp.
#include "msdf_generator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coverage_image.h"
#include "curve_math.h"
#include "edge_coloring.h"
#include "overlap_removal.h"
#include "parallel.h"
#include "quality_metrics.h"
#include "quality_protocol.h"
#include "reference_rasterizer.h"
#include "sdf_generator.h"
#include "test_helpers.h"

using namespace gs;

namespace {

int channelCount(uint8_t c) { return (c & 1) + (c >> 1 & 1) + (c >> 2 & 1); }

double decode(uint8_t b, double spread) { return (b / 255.0 - 0.5) * 2.0 * spread; }

// Signed distance in texels from p to the line through a → b, positive on its left.
double lineDistance(Vec2 a, Vec2 b, Vec2 p, double res) {
    Vec2 d = glm::normalize(b - a);
    return (d.x * (p.y - a.y) - d.y * (p.x - a.x)) * res;
}

// The shader's image of one glyph: pixel centres mapped to em, the field reconstructed, the
// linear step of field_common.glsl over one pixel (res / size texels).
GreyImage renderOnCpu(const DistanceField& f, Vec2 penPx, double sizePx, int w, int h) {
    GreyImage img(w, h);
    double texelsPerPixel = f.grid.res / sizePx;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Vec2 em((x + 0.5 - penPx.x) / sizePx, (penPx.y - (y + 0.5)) / sizePx);
            double d = reconstructTexels(f, em);
            img.pixels[static_cast<std::size_t>(y) * w + x] = coverageToGrey(std::clamp(d / texelsPerPixel + 0.5, 0.0, 1.0));
        }
    return img;
}

ImageError errorOnCpu(const DistanceField& f, const Outline& o, Vec2 penPx, double sizePx, int w, int h) {
    CoverageImage ref(w, h);
    rasterizeReference(o, placeGlyph(penPx, sizePx), sizePx, ref);
    return compareToReference(renderOnCpu(f, penPx, sizePx, w, h), 0, 0, ref);
}

Contour reversedContour(Contour c) {
    std::vector<QuadCurve> r;
    for (auto it = c.curves.rbegin(); it != c.curves.rend(); ++it) r.push_back({it->p2, it->p1, it->p0});
    return {r};
}

}  // namespace

// [SECTION] corners and colouring

TEST(EdgeColoring, CornerConventionIsEquation51) {
    Vec2 east(1, 0);
    EXPECT_TRUE(isCorner(east, Vec2(0, 1), 171.9));    // 90°
    EXPECT_FALSE(isCorner(east, east, 171.9));         // straight on: 180°
    // A turn of 9° leaves 171° between the two vectors of eq. 5.1: a corner; 7° does not.
    auto turned = [](double deg) { return Vec2(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)); };
    EXPECT_TRUE(isCorner(east, turned(9), 171.9));
    EXPECT_FALSE(isCorner(east, turned(7), 171.9));
    EXPECT_FALSE(isCorner(east, turned(9), 170.0));    // hybrid.theta_max's default is stricter
}

TEST(EdgeColoring, CornersSeparateTwoChannelColours) {
    Outline sq = test::square(0, 0, 1);
    auto cs = colorEdges({sq.contours[0].curves}, 171.9, 0.0);
    ASSERT_EQ(cs.size(), 1u);
    ASSERT_EQ(cs[0].corners.size(), 4u);
    const auto& e = cs[0].edges;
    for (std::size_t i = 0; i < e.size(); ++i) {
        uint8_t a = e[i].channels, b = e[(i + 1) % e.size()].channels;
        EXPECT_EQ(channelCount(a), 2);
        // Two different two-channel colours share exactly one channel: they differ in two.
        EXPECT_NE(a, b);
        EXPECT_EQ(channelCount(a & b), 1);
    }
}

TEST(EdgeColoring, TeardropAndCircleContours) {
    // One curve closing on a corner, and two curves meeting in a corner and a smooth joint.
    Contour one{{{{0, 0}, {1, 1}, {0, 0}}}};
    Contour two{{{{0, 0}, {1, 0}, {1, 0.5}}, {{1, 0.5}, {1, 1}, {0, 0}}}};
    for (const Contour& c : {one, two}) {
        auto cs = colorEdges({c.curves}, 171.9, 0.0);
        ASSERT_EQ(cs.size(), 1u);
        const auto& e = cs[0].edges;
        ASSERT_GE(e.size(), 3u) << "a one-corner contour is split into three edges";
        // The two-arc teardrop keeps its one corner; the one-curve needle folds back at its
        // tip, which the split makes a second corner.
        ASSERT_GE(cs[0].corners.size(), 1u);
        for (int k : cs[0].corners) EXPECT_NE(e[k].channels, e[(k + e.size() - 1) % e.size()].channels);
        for (std::size_t i = 0; i < e.size(); ++i)
            EXPECT_LT(glm::length(e[i].curve.p2 - e[(i + 1) % e.size()].curve.p0), 1e-12) << "still closed";
    }
    // A smooth circle has no corner: every edge still gets two channels; one of two arcs is
    // split to three edges too.
    auto cs = colorEdges({test::circle({0.5, 0.5}, 0.4).contours[0].curves}, 171.9, 0.0);
    EXPECT_TRUE(cs[0].corners.empty());
    for (const auto& e : cs[0].edges) EXPECT_EQ(channelCount(e.channels), 2);
    Contour lens{{{{0, 0}, {0.5, 0.5}, {1, 0}}, {{1, 0}, {0.5, -0.5}, {0, 0}}}};
    cs = colorEdges({lens.curves}, 171.9, 0.0);
    EXPECT_GE(cs[0].edges.size(), 3u);
    EXPECT_EQ(cs[0].corners.size(), 2u);
}

TEST(EdgeColoring, ShortEdgeBetweenCornersKeepsItsNeighboursApart) {
    // A notch with a flat tip 0.3 texels wide (Open Sans 'B' has one): the two long sides of
    // the notch meet the tip at corners and must differ, or the notch fills in.
    const double res = 64;
    Contour c = test::polygon({{0, 0}, {0.6, 0}, {0.6, 0.3}, {0.3, 0.375}, {0.3, 0.38}, {0.6, 0.45}, {0.6, 0.7}, {0, 0.7}});
    for (int rotation = 0; rotation < 8; ++rotation) {
        std::vector<QuadCurve> curves = c.curves;
        std::rotate(curves.begin(), curves.begin() + rotation, curves.end());
        auto cs = colorEdges({curves}, 171.9, 2.5 / res);
        const auto& e = cs[0].edges;
        int lower = -1, upper = -1;
        for (std::size_t i = 0; i < e.size(); ++i) {
            if (glm::length(e[i].curve.p2 - Vec2(0.3, 0.375)) < 1e-12) lower = static_cast<int>(i);
            if (glm::length(e[i].curve.p0 - Vec2(0.3, 0.38)) < 1e-12) upper = static_cast<int>(i);
        }
        ASSERT_GE(lower, 0);
        ASSERT_GE(upper, 0);
        EXPECT_NE(e[lower].channels, e[upper].channels) << "rotation " << rotation;
    }
}

// [SECTION] distances

TEST(MsdfGenerator, SquareChannelsMatchTheEdgeLines) {
    Outline sq = test::square(0, 0, 1);
    MsdfSettings s;
    s.res = 16;
    DistanceField f = generateMsdf(sq, s);
    ASSERT_EQ(f.grid.channels, 3);
    const Vec2 corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    // 8-bit codes are 8/255 texels apart; refinement moves a texel by at most two codes.
    const double tol = 2.5 * 8.0 / 255.0;
    int checked = 0;
    for (int v = 0; v < f.grid.height; ++v)
        for (int u = 0; u < f.grid.width; ++u) {
            Vec2 p = f.grid.texelCenterEm(u, v);
            double truth = signedDistance(sq, p) * s.res;
            double c[3];
            for (int k = 0; k < 3; ++k) c[k] = decode(f.at(u, v, k), s.spreadTexels);
            if (std::abs(truth) >= s.spreadTexels - 0.1) continue;
            // Beside an edge, away from the corners: two channels hold that edge's distance.
            for (int e = 0; e < 4; ++e) {
                Vec2 a = corner[e], b = corner[(e + 1) % 4];
                double along = glm::dot(p - a, glm::normalize(b - a));
                if (along < 0.3 || along > 0.7) continue;
                double d = lineDistance(a, b, p, s.res);
                if (std::abs(d) > 3) continue;
                int agree = 0;
                for (double x : c) agree += std::abs(x - d) <= tol;
                EXPECT_GE(agree, 2) << p.x << "," << p.y;
                EXPECT_NEAR(median3(c[0], c[1], c[2]), d, tol);
                ++checked;
            }
        }
    EXPECT_GT(checked, 40);
}

TEST(MsdfGenerator, SharpCornerChannelsAreTheTwoEdgeLines) {
    // A 30° spike: outside its tip every texel's channels include the distance to each of the
    // two edge lines (the pseudo-distance), and the median is the sharp corner's distance,
    // min of the two, where plain distance would round the tip.
    const Vec2 tip(0.9, 0.5), lower(0.1, 0.5 - 0.8 * std::tan(M_PI / 12)), upper(0.1, 0.5 + 0.8 * std::tan(M_PI / 12));
    Outline tri;
    tri.contours.push_back(test::polygon({lower, tip, upper}));
    MsdfSettings s;
    s.res = 32;
    DistanceField f = generateMsdf(tri, s);
    const double tol = 2.5 * 8.0 / 255.0;
    int checked = 0;
    for (int v = 0; v < f.grid.height; ++v)
        for (int u = 0; u < f.grid.width; ++u) {
            Vec2 p = f.grid.texelCenterEm(u, v);
            double dA = lineDistance(lower, tip, p, s.res), dB = lineDistance(tip, upper, p, s.res);
            // Beyond the tip: past the end of both edges, within two texels of the sharp corner.
            bool beyond = glm::dot(p - tip, glm::normalize(tip - lower)) > 0 && glm::dot(p - tip, glm::normalize(tip - upper)) > 0;
            double sharp = std::min(dA, dB), fromTip = glm::length(p - tip) * s.res;
            if (!beyond || fromTip > s.spreadTexels - 0.5) continue;
            double c[3];
            for (int k = 0; k < 3; ++k) c[k] = decode(f.at(u, v, k), s.spreadTexels);
            if (fromTip > 2.0) {
                // Past the cells the edges pass through, every channel holds the true distance.
                for (double x : c) EXPECT_NEAR(x, -fromTip, tol);
                continue;
            }
            bool hasA = false, hasB = false;
            for (double x : c) {
                hasA = hasA || std::abs(x - dA) <= tol;
                hasB = hasB || std::abs(x - dB) <= tol;
            }
            EXPECT_TRUE(hasA && hasB) << p.x << "," << p.y << ": " << c[0] << " " << c[1] << " " << c[2] << " vs " << dA << " " << dB;
            EXPECT_NEAR(median3(c[0], c[1], c[2]), sharp, tol) << p.x << "," << p.y;
            ++checked;
        }
    EXPECT_GE(checked, 4);
}

TEST(MsdfGenerator, MedianKeepsTheSquareCornerSharpAtEightTimes) {
    // 16 texels per em drawn at 128 px: 8 px per texel. A 6 × 6 texel window on the corner.
    Outline sq = test::square(0, 0, 1);
    MsdfSettings ms;
    ms.res = 16;
    SdfSettings ss;
    ss.res = 16;
    DistanceField msdf = generateMsdf(sq, ms), sdf = generateSdf(sq, ss);
    const double size = 128;
    // Pen so that em (1, 1), the top-right corner, lands at pixel (24, 24) of a 48 × 48 window.
    Vec2 pen(24 - size, 24 + size);
    ImageError em = errorOnCpu(msdf, sq, pen, size, 48, 48);
    ImageError es = errorOnCpu(sdf, sq, pen, size, 48, 48);
    // Measured: MSDF 0.82 grey (8-bit steps on the edges), SDF 13.0 with 6 speckles (the
    // rounded corner).
    EXPECT_LT(em.rmse, 3.0);
    EXPECT_LT(em.rmse * 5, es.rmse);
    EXPECT_EQ(em.speckles, 0);
    EXPECT_GT(es.speckles, 3);
}

TEST(MsdfGenerator, MedianSignFollowsTheWindingNumber) {
    // Overlapping, nested, reversed and self-crossing contours: every texel's median is on
    // the side the nonzero rule says.
    Outline o = test::square(0, 0, 0.6);
    o.contours.push_back(test::square(0.3, 0.2, 0.6).contours[0]);
    o.contours.push_back(test::square(0.1, 0.1, 0.2).contours[0]);
    o.contours.push_back(reversedContour(test::circle({0.45, 0.45}, 0.1).contours[0]));
    o.contours.push_back(test::polygon({{0.0, 0.9}, {0.4, 1.2}, {0.4, 0.9}, {0.0, 1.2}}));
    MsdfSettings s;
    s.res = 48;
    MsdfStats st;
    DistanceField f = generateMsdf(o, s, &st);
    std::vector<int8_t> mask = insideMask(o, f.grid);
    for (int v = 0; v < f.grid.height; ++v)
        for (int u = 0; u < f.grid.width; ++u) {
            double m = median3(decode(f.at(u, v, 0), 4), decode(f.at(u, v, 1), 4), decode(f.at(u, v, 2), 4));
            if (std::abs(m) < 0.05) continue;  // on the edge, within an 8-bit step
            EXPECT_EQ(m > 0, mask[static_cast<std::size_t>(v) * f.grid.width + u] > 0) << u << "," << v;
        }
    // Drawn at 12 px per texel the overlaps show no seam or speckle, except right at the bow
    // tie's pinch, where four edges meet in one point and three channels cannot keep all
    // four sides apart (measured: 12 pixels, all within half a texel of it).
    const double size = 576;
    const Vec2 pen(10, 10 + 1.3 * size), pinch(0.2, 1.05);
    CoverageImage ref(760, 760);
    rasterizeReference(o, placeGlyph(pen, size), size, ref);
    GreyImage img = renderOnCpu(f, pen, size, 760, 760);
    ImageError e = compareToReference(img, 0, 0, ref);
    int farSpeckles = 0;
    for (int y = 0; y < 760; ++y)
        for (int x = 0; x < 760; ++x) {
            Vec2 em((x + 0.5 - pen.x) / size, (pen.y - (y + 0.5)) / size);
            if (std::abs(img.at(x, y) - 255.0 * (1.0 - ref.at(x, y))) > 127.5 && glm::length(em - pinch) * s.res > 1.0)
                ++farSpeckles;
        }
    EXPECT_EQ(farSpeckles, 0);
    EXPECT_LE(e.speckles, 30);
    EXPECT_LT(e.rmse, 3.0);
}

TEST(MsdfGenerator, MtsdfKeepsTrueDistanceInAlpha) {
    Outline o = test::square(0, 0, 1);
    o.contours.push_back(test::circle({0.8, 0.8}, 0.3).contours[0]);
    MsdfSettings s;
    s.res = 32;
    s.mtsdf = true;
    DistanceField f = generateMsdf(o, s);
    ASSERT_EQ(f.grid.channels, 4);
    std::vector<int8_t> mask = insideMask(o, f.grid);
    auto boundary = filledBoundary(o);
    for (int v = 0; v < f.grid.height; v += 3)
        for (int u = 0; u < f.grid.width; u += 3) {
            Vec2 p = f.grid.texelCenterEm(u, v);
            double best = 1e9;
            for (const auto& c : boundary)
                for (const auto& q : c) best = std::min(best, distanceToCurve(q, p).distance);
            double d = mask[static_cast<std::size_t>(v) * f.grid.width + u] * best * s.res;
            EXPECT_NEAR(decode(f.at(u, v, 3), 4), std::clamp(d, -4.0, 4.0), 0.5 * 8 / 255.0 + 1e-9) << u << "," << v;
        }
}

TEST(MsdfGenerator, SixteenBitCodesAreTheEightBitFieldWithoutItsStep) {
    // A 16-bit field keeps its 8-bit view (`texels`) at the nearest 8-bit code of each 16-bit
    // code, and its refinement goes to the error parabola's minimum instead of one 8-bit step:
    // reconstructed as the shader does (linear step), it is nearer the exact coverage at 192 px.
    // Measured: 'R' 0.63 against 0.94 grey RMSE, 'a' 0.94 against 1.07, 'W' 0.73 against 0.97.
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    double sum8 = 0, sum16 = 0;
    for (char c : {'R', 'a', 'W'}) {
        const Outline& o = font->glyph(font->glyphIndex(static_cast<char32_t>(c))).value()->outline;
        MsdfSettings s;
        s.mtsdf = true;
        DistanceField narrow = generateMsdf(o, s);
        s.bits = 16;
        DistanceField wide = generateMsdf(o, s);
        ASSERT_TRUE(wide.is16Bit());
        EXPECT_FALSE(narrow.is16Bit());
        ASSERT_EQ(wide.texels.size(), wide.texels16.size());
        for (std::size_t i = 0; i < wide.texels.size(); ++i)
            ASSERT_EQ(wide.texels[i], std::lround(wide.texels16[i] * 255.0 / 65535.0)) << i;
        const double size = 192;
        const int w = 200, h = 230;
        double e8 = errorOnCpu(narrow, o, {10, 200}, size, w, h).rmse, e16 = errorOnCpu(wide, o, {10, 200}, size, w, h).rmse;
        EXPECT_LT(e16, 0.92 * e8) << c;
        sum8 += e8;
        sum16 += e16;
    }
    EXPECT_LT(sum16, 0.85 * sum8);
}

TEST(MsdfGenerator, EmptyAndTinyOutlines) {
    DistanceField empty = generateMsdf(Outline{}, MsdfSettings{});
    EXPECT_EQ(empty.grid.channels, 3);
    for (uint8_t b : empty.texels) EXPECT_EQ(b, 0);
    Outline speck = test::square(0.3, 0.3, 0.001);  // far below a texel
    DistanceField f = generateMsdf(speck, MsdfSettings{});
    for (uint8_t b : f.texels) EXPECT_LT(b, 128) << "a speck below a texel draws nothing solid";
}

// [SECTION] the three fonts

namespace {

struct FontSpeckles {
    int msdf = 0, sdf = 0, glyphs = 0;
    double msdfRmse = 0, sdfRmse = 0;
};

FontSpeckles specklesAt(const std::string& fontName, int res, double size, bool correction = true) {
    FontSpeckles out;
    auto font = test::loadFont(fontName);
    EXPECT_TRUE(font);
    if (!font) return out;
    GlyphSet set = protocolGlyphs(*font, "");
    QualityCanvas canvas = qualityCanvas(*font, set, size);
    std::vector<ImageError> em(set.glyphs.size()), es(set.glyphs.size());
    parallelFor(set.glyphs.size(), [&](std::size_t i) {
        const Outline& o = font->glyph(set.glyphs[i].glyph).value()->outline;
        MsdfSettings ms;
        ms.res = res;
        ms.correction = correction;
        SdfSettings ss;
        ss.res = res;
        CoverageImage ref(canvas.width, canvas.height);
        rasterizeReference(o, placeGlyph(canvas.penPx, size), size, ref);
        em[i] = compareToReference(renderOnCpu(generateMsdf(o, ms), canvas.penPx, size, canvas.width, canvas.height), 0, 0, ref);
        es[i] = compareToReference(renderOnCpu(generateSdf(o, ss), canvas.penPx, size, canvas.width, canvas.height), 0, 0, ref);
    });
    for (std::size_t i = 0; i < em.size(); ++i) {
        out.msdf += em[i].speckles;
        out.sdf += es[i].speckles;
        out.msdfRmse += em[i].rmse / em.size();
        out.sdfRmse += es[i].rmse / es.size();
    }
    out.glyphs = static_cast<int>(em.size());
    return out;
}

}  // namespace

TEST(MsdfGenerator, NoFalseEdgesOnTheThreeFontsAt192Px) {
    // Pixels off by more than half coverage, summed over every glyph of the protocol set.
    // Measured: Open Sans 1 (SDF 560), Blankenburg 25 (SDF 890), initials 20 (SDF 135): what
    // MSDF keeps are sub-texel slivers (hairline junctions, notch tips), not false edges.
    struct Case {
        const char* font;
        int res;
        int bound;
    } cases[] = {{"OpenSans-Regular.ttf", 64, 10}, {"Blankenburg_UNZ1A.ttf", 64, 45}, {"EBGaramond-Initials.ttf", 128, 40}};
    for (const auto& c : cases) {
        FontSpeckles s = specklesAt(c.font, c.res, 192);
        EXPECT_GT(s.glyphs, 10) << c.font;
        EXPECT_LE(s.msdf, c.bound) << c.font;
        EXPECT_LT(s.msdf * 5, s.sdf) << c.font;
        EXPECT_LT(s.msdfRmse, s.sdfRmse) << c.font;
    }
}

TEST(MsdfGenerator, ErrorCorrectionHelpsOnBlankenburg) {
    // Measured at 96 px: 1.38 grey with correction, 1.44 without; speckles at 192 px 25 / 30.
    FontSpeckles on = specklesAt("Blankenburg_UNZ1A.ttf", 64, 96, true);
    FontSpeckles off = specklesAt("Blankenburg_UNZ1A.ttf", 64, 96, false);
    EXPECT_LT(on.msdfRmse, off.msdfRmse - 0.02);
    EXPECT_LE(on.msdf, off.msdf);
}
