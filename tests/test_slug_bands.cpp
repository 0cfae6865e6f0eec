// Slug's CPU data (core/slug_bands): half floats, the curve texture layout, band lists, and a
// CPU walk of the textures exactly as the shader walks them, against the exact winding number.
#include "slug_bands.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "test_helpers.h"

using namespace gs;

namespace {

// The curve at texel index `loc` of the curve texture, decoded (relative to the glyph's curve origin).
QuadCurve curveAt(const SlugData& d, uint32_t loc) {
    auto value = [&](std::size_t i) {
        return d.precision == 32 ? d.curveFloat[i] : floatFromHalf(d.curveHalf[i]);
    };
    std::size_t t = static_cast<std::size_t>(loc) * 4;
    return {Vec2(value(t), value(t + 1)), Vec2(value(t + 2), value(t + 3)), Vec2(value(t + 4), value(t + 5))};
}

uint32_t bandTexel(const SlugData& d, uint32_t i, int c) { return d.bandTexels[static_cast<std::size_t>(i) * 2 + c]; }

// Crossing count of the shader's rule for the ray from p towards +x (vertical: +y), integer
// version (pixels infinitely small), through the band the shader would pick, in float maths.
int shaderWinding(const SlugData& d, const SlugGlyphInfo& g, Vec2 p, bool vertical, int* evaluated = nullptr) {
    // The shader's em coordinate is relative to the curve origin, as the vertex gives it.
    float px = static_cast<float>(p.x - g.originEm.x), py = static_cast<float>(p.y - g.originEm.y);
    int band = vertical ? static_cast<int>(std::floor(px * g.bandScaleX + g.bandOffsetX))
                        : static_cast<int>(std::floor(py * g.bandScaleY + g.bandOffsetY));
    int n = vertical ? g.vbands : g.hbands;
    band = std::clamp(band, 0, n - 1);
    uint32_t header = g.bandStart + (vertical ? g.hbands : 0) + band;
    uint32_t count = bandTexel(d, header, 0), offset = bandTexel(d, header, 1);
    int w = 0;
    for (uint32_t i = 0; i < count; ++i) {
        uint32_t e = g.bandStart + offset + i;
        uint32_t loc = bandTexel(d, e, 0) + bandTexel(d, e, 1) * kSlugTextureWidth;
        QuadCurve c = curveAt(d, loc);
        auto sw = [vertical](Vec2 v) { return vertical ? Vec2(v.y, v.x) : v; };
        float x0 = float(sw(c.p0).x) - (vertical ? py : px), y0 = float(sw(c.p0).y) - (vertical ? px : py);
        float x1 = float(sw(c.p1).x) - (vertical ? py : px), y1 = float(sw(c.p1).y) - (vertical ? px : py);
        float x2 = float(sw(c.p2).x) - (vertical ? py : px), y2 = float(sw(c.p2).y) - (vertical ? px : py);
        if (std::max({x0, x1, x2}) < 0.0f) break;  // the early exit with an infinitely small pixel
        if (evaluated) ++*evaluated;
        unsigned shift = (y0 > 0 ? 2u : 0u) + (y1 > 0 ? 4u : 0u) + (y2 > 0 ? 8u : 0u);
        unsigned code = (0x2E74u >> shift) & 3u;
        if (!code) continue;
        float a = y0 - 2 * y1 + y2, b = y0 - y1, cc = y0, t1, t2;
        if (std::abs(a) <= 1e-6f * std::abs(b)) {
            t1 = t2 = cc / (2 * b);
        } else if (b * b - a * cc <= 0.0f) {
            t1 = t2 = b / a;
        } else {
            float dd = std::sqrt(b * b - a * cc);
            if (b >= 0) {
                t1 = cc / (b + dd);
                t2 = (b + dd) / a;
            } else {
                t1 = (b - dd) / a;
                t2 = cc / (b - dd);
            }
        }
        float ax = x0 - 2 * x1 + x2, bx = x0 - x1;
        float r1 = (ax * t1 - 2 * bx) * t1 + x0, r2 = (ax * t2 - 2 * bx) * t2 + x0;
        if ((code & 1u) && r1 > 0) w -= 1;
        if ((code & 2u) && r2 > 0) w += 1;
    }
    return vertical ? -w : w;  // the swizzled frame is mirrored
}

// Whether p lies on a straight axis-aligned curve (on the boundary, where either answer is right).
bool onAxisLine(const Outline& o, Vec2 p) {
    for (const auto& k : o.contours)
        for (const auto& c : k.curves) {
            if (c.p0.y == p.y && c.p1.y == p.y && c.p2.y == p.y && p.x >= std::min(c.p0.x, c.p2.x) &&
                p.x <= std::max(c.p0.x, c.p2.x))
                return true;
            if (c.p0.x == p.x && c.p1.x == p.x && c.p2.x == p.x && p.y >= std::min(c.p0.y, c.p2.y) &&
                p.y <= std::max(c.p0.y, c.p2.y))
                return true;
        }
    return false;
}

Outline quantisedOutline(const Outline& o, int precision) {
    Outline q;
    for (auto& c : quantiseOutline(o, precision)) q.contours.push_back({c});
    return q;
}

}  // namespace

TEST(SlugHalf, RoundTripsEveryHalfAndRoundsToNearestEven) {
    for (uint32_t h = 0; h < 0x10000u; ++h) {
        uint16_t v = static_cast<uint16_t>(h);
        if ((v & 0x7C00u) == 0x7C00u && (v & 0x3FFu)) continue;  // NaN
        ASSERT_EQ(halfFromFloat(floatFromHalf(v)), v) << std::hex << h;
    }
    EXPECT_EQ(floatFromHalf(halfFromFloat(1.0f + 1.0f / 2048)), 1.0f);               // tie → even
    EXPECT_EQ(floatFromHalf(halfFromFloat(1.0f + 3.0f / 2048)), 1.0f + 2.0f / 1024);  // tie → even
    EXPECT_EQ(floatFromHalf(halfFromFloat(1.0f + 1.1f / 2048)), 1.0f + 1.0f / 1024);
    EXPECT_EQ(floatFromHalf(halfFromFloat(3e-6f)), std::ldexp(50.0f, -24));  // subnormal: 3e-6 = 50.33 · 2^-24
    EXPECT_EQ(floatFromHalf(halfFromFloat(70000.0f)), INFINITY);
    // Open Sans' coordinates are font units / 2048: exact in half floats up to ±1 em.
    EXPECT_EQ(quantiseSlug(1234.0 / 2048.0, 16), static_cast<float>(1234.0 / 2048.0));
}

TEST(SlugHalf, CurvesRelativeToTheBoxCentreKeepOpenSansHalfUnitsExactly) {
    // TrueType's implied on-curve points fall on half units (k / 4096 em for Open Sans). A half
    // float holds them only below 0.5 em (step 2^-12 em); from 0.5 em on its step is a whole
    // unit. Relative to the box centre (a multiple of 1/64 em), every point of a glyph whose
    // box is at most 1 em each way lies within 0.5 em: 16-bit curves are then the font's own.
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    int exact = 0, wouldRound = 0, small = 0;
    for (char32_t ch = 33; ch < 127; ++ch) {
        const Outline& o = font->glyph(font->glyphIndex(ch)).value()->outline;
        const Box b = o.bounds();
        const Vec2 origin = slugCurveOrigin(o);
        EXPECT_EQ(origin * 64.0, glm::round(origin * 64.0));
        bool inside = true, absoluteRounds = false;
        for (const auto& k : o.contours)
            for (const auto& c : k.curves)
                for (Vec2 p : {c.p0, c.p1}) {
                    inside = inside && std::abs(p.x - origin.x) < 0.5 && std::abs(p.y - origin.y) < 0.5;
                    absoluteRounds = absoluteRounds || quantiseSlug(p.x, 16) != p.x || quantiseSlug(p.y, 16) != p.y;
                }
        if (!inside) continue;
        ++small;
        wouldRound += absoluteRounds;
        std::size_t i = 0;
        bool same = true;
        auto q = quantiseOutline(o, 16);
        for (const auto& k : o.contours) {
            std::vector<QuadCurve> kept;
            for (const auto& c : k.curves)
                if (!(c.p0 == c.p1 && c.p1 == c.p2)) kept.push_back(c);
            same = same && i < q.size() && q[i].size() == kept.size();
            for (std::size_t j = 0; same && j < kept.size(); ++j)
                same = q[i][j].p0 == kept[j].p0 && q[i][j].p1 == kept[j].p1 && q[i][j].p2 == kept[j].p2;
            i += !kept.empty();
        }
        exact += same;
        EXPECT_TRUE(same) << "glyph U+" << std::hex << static_cast<uint32_t>(ch) << " box " << b.size().x << " × " << b.size().y;
    }
    std::printf("%d of 94 ASCII glyphs lie within 0.5 em of their curve origin; all exact at 16 bits, where %d of "
                "them would round in absolute em\n", small, wouldRound);
    EXPECT_GE(small, 80);
    EXPECT_GE(wouldRound, 10);  // the absolute coordinates were not exact for these: the origin is what keeps them
    EXPECT_EQ(exact, small);
}

TEST(SlugBands, CurveTextureSharesEndPointsAndNeverSplitsACurve) {
    // A contour of 5000 curves must wrap: no curve may start in a row's last texel.
    Outline o;
    Contour c;
    const int n = 5000;
    for (int i = 0; i < n; ++i) {
        double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
        c.curves.push_back(test::line({0.5 + 0.4 * std::cos(a0), 0.5 + 0.4 * std::sin(a0)},
                                      {0.5 + 0.4 * std::cos(a1), 0.5 + 0.4 * std::sin(a1)}));
    }
    o.contours.push_back(c);
    o.contours.push_back(test::square(0.1, 0.1, 0.2).contours[0]);
    for (int precision : {16, 32}) {
        SlugSettings opt;
        opt.precision = precision;
        auto d = buildSlugData({&o}, {7}, opt, "synthetic");
        ASSERT_TRUE(d.ok()) << d.error();
        const SlugData& data = d.value();
        EXPECT_EQ(data.curveRows, 2);
        ASSERT_EQ(data.glyphs.size(), 1u);
        const SlugGlyphInfo& g = data.glyphs[0];
        // Every listed curve: both texels in one row, and its decoded points the quantised outline's.
        auto q = quantiseOutline(o, precision);
        ASSERT_EQ(q.size(), 2u);
        std::size_t stored = q[0].size() + q[1].size();
        EXPECT_EQ(g.curves, static_cast<int>(stored));
        EXPECT_GT(stored, static_cast<std::size_t>(n) - 100);  // half floats merge a few tiny segments
        std::set<std::pair<double, double>> starts;
        for (const auto& k : q)
            for (const auto& cv : k) starts.insert({cv.p0.x, cv.p0.y});
        int listed = 0;
        for (int h = 0; h < g.hbands + g.vbands; ++h) {
            uint32_t count = bandTexel(data, g.bandStart + h, 0), off = bandTexel(data, g.bandStart + h, 1);
            for (uint32_t i = 0; i < count; ++i, ++listed) {
                uint32_t x = bandTexel(data, g.bandStart + off + i, 0);
                ASSERT_LT(x, static_cast<uint32_t>(kSlugTextureWidth - 1));
                QuadCurve cv = curveAt(data, x + bandTexel(data, g.bandStart + off + i, 1) * kSlugTextureWidth);
                const Vec2 a = cv.p0 + g.originEm, b = cv.p2 + g.originEm;
                EXPECT_TRUE(starts.count({a.x, a.y}));
                EXPECT_TRUE(starts.count({b.x, b.y}));  // closed contours: every end is a start
            }
        }
        EXPECT_GT(listed, n);
        // Sharing: a contour of m curves takes m + 1 texels, plus the one left at the end of
        // row 0 by the long contour — nothing is stored past that.
        for (std::size_t t = stored + 3; t < static_cast<std::size_t>(data.curveRows) * kSlugTextureWidth; ++t)
            for (int k = 0; k < 4; ++k) {
                float v = precision == 32 ? data.curveFloat[t * 4 + k] : floatFromHalf(data.curveHalf[t * 4 + k]);
                ASSERT_EQ(v, 0.0f) << t;
            }
    }
}

TEST(SlugBands, ListsAreSortedAndSkipStraightLinesAlongTheRay) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    std::vector<uint32_t> glyphs;
    for (char32_t ch : U"HEmoB%@8") glyphs.push_back(font->glyphIndex(ch));
    glyphs.pop_back();  // the terminating 0
    auto d = buildSlugData(*font, glyphs, {});
    ASSERT_TRUE(d.ok()) << d.error();
    int straight = 0;
    for (const auto& g : d.value().glyphs) {
        ASSERT_FALSE(g.empty);
        for (int b = 0; b < g.hbands + g.vbands; ++b) {
            bool vertical = b >= g.hbands;
            uint32_t count = bandTexel(d.value(), g.bandStart + b, 0), off = bandTexel(d.value(), g.bandStart + b, 1);
            double prev = INFINITY;
            for (uint32_t i = 0; i < count; ++i) {
                uint32_t e = g.bandStart + off + i;
                QuadCurve c = curveAt(d.value(), bandTexel(d.value(), e, 0) + bandTexel(d.value(), e, 1) * kSlugTextureWidth);
                double key = vertical ? std::max({c.p0.y, c.p1.y, c.p2.y}) : std::max({c.p0.x, c.p1.x, c.p2.x});
                EXPECT_LE(key, prev);
                prev = key;
                bool flat = vertical ? (c.p0.x == c.p1.x && c.p1.x == c.p2.x) : (c.p0.y == c.p1.y && c.p1.y == c.p2.y);
                EXPECT_FALSE(flat) << "a straight line along the ray is listed";
            }
        }
        for (const auto& k : quantiseOutline(font->glyph(g.glyph).value()->outline, 16))
            for (const auto& c : k) straight += c.p0.y == c.p1.y && c.p1.y == c.p2.y;
    }
    EXPECT_GT(straight, 10);  // 'H', 'E' and 'm' have many: the rule above was exercised
}

TEST(SlugBands, ShaderWalkMatchesExactWindingEverywhere) {
    // The texture walk of the shader, integer version, against the winding number of the
    // quantised outline at random points and at points on curve end points' rows and columns.
    for (const char* file : {"OpenSans-Regular.ttf", "Blankenburg_UNZ1A.ttf", "EBGaramond-Initials.ttf"}) {
        auto font = test::loadFont(file);
        ASSERT_TRUE(font) << file;
        std::vector<uint32_t> glyphs;
        for (char32_t ch : std::u32string(U"AGQagk&%")) {
            uint32_t gi = font->glyphIndex(ch);
            if (gi) glyphs.push_back(gi);
        }
        for (int bands : {16, 0, 3}) {
            SlugSettings opt;
            opt.hbands = opt.vbands = bands;
            auto d = buildSlugData(*font, glyphs, opt);
            ASSERT_TRUE(d.ok()) << d.error();
            std::mt19937 rng(7);
            int wrong = 0, tested = 0;
            for (const auto& g : d.value().glyphs) {
                Outline q = quantisedOutline(font->glyph(g.glyph).value()->outline, 16);
                std::vector<Vec2> pts;
                std::uniform_real_distribution<double> ux(g.emBox.lo.x - 0.05, g.emBox.hi.x + 0.05),
                    uy(g.emBox.lo.y - 0.05, g.emBox.hi.y + 0.05);
                for (int i = 0; i < 400; ++i) pts.push_back({ux(rng), uy(rng)});
                for (const auto& k : q.contours)
                    for (const auto& c : k.curves) {
                        pts.push_back({ux(rng), c.p0.y});  // on an end point's row
                        pts.push_back({c.p0.x, uy(rng)});  // and column
                    }
                for (Vec2 p : pts) {
                    Vec2 pf(static_cast<float>(p.x), static_cast<float>(p.y));
                    if (onAxisLine(q, pf)) continue;
                    int exactH = windingNumber(q, pf);
                    int h = shaderWinding(d.value(), g, pf, false), v = shaderWinding(d.value(), g, pf, true);
                    ++tested;
                    if (h != exactH || v != exactH) ++wrong;
                }
            }
            EXPECT_EQ(wrong, 0) << file << " bands " << bands << ": " << wrong << " of " << tested;
        }
    }
}

TEST(SlugBands, AutoCountsLowerTheLargestBand) {
    auto font = test::loadFont("EBGaramond-Initials.ttf");
    ASSERT_TRUE(font);
    std::vector<uint32_t> glyphs;
    for (char32_t ch : std::u32string(U"ADGQ")) glyphs.push_back(font->glyphIndex(ch));
    SlugSettings fixed, automatic;
    automatic.hbands = automatic.vbands = 0;
    auto a = buildSlugData(*font, glyphs, fixed), b = buildSlugData(*font, glyphs, automatic);
    ASSERT_TRUE(a.ok() && b.ok());
    for (std::size_t i = 0; i < glyphs.size(); ++i) {
        const auto &f = a.value().glyphs[i], &t = b.value().glyphs[i];
        EXPECT_GE(t.hbands, 1);
        EXPECT_LE(t.hbands, kSlugMaxBands);
        // 16 bands fit the budget for these glyphs, so auto can only do as well or better.
        EXPECT_LE(t.hMaxCurves, f.hMaxCurves);
        EXPECT_LE(t.vMaxCurves, f.vMaxCurves);
    }
}

TEST(SlugBands, SettingsOutsideTheirRangesAreRefusedWithOneSentence) {
    Outline o = test::square(0, 0, 1);
    struct Case {
        SlugSettings s;
        std::string mention;
    } cases[4];
    cases[0].s.hbands = 33, cases[0].mention = "33 bands";
    cases[1].s.vbands = -1, cases[1].mention = "-1 bands";
    cases[2].s.precision = 24, cases[2].mention = "precision 24";
    cases[3].s.ssMinPx = 0, cases[3].mention = "ss_min_px";
    for (const auto& c : cases) {
        auto d = buildSlugData({&o}, {1}, c.s, "synthetic");
        ASSERT_FALSE(d.ok()) << c.mention;
        EXPECT_EQ(d.error().rfind("synthetic: Slug: ", 0), 0u) << d.error();
        EXPECT_NE(d.error().find(c.mention), std::string::npos) << d.error();
    }
    SlugSettings automatic;
    automatic.hbands = 0, automatic.vbands = 32, automatic.precision = 32;
    EXPECT_TRUE(buildSlugData({&o}, {1}, automatic, "synthetic").ok());
}

TEST(SlugBands, EmptyGlyphHasNoQuad) {
    Outline empty;
    auto d = buildSlugData({&empty}, {3}, {}, "synthetic");
    ASSERT_TRUE(d.ok());
    EXPECT_TRUE(d.value().glyphs[0].empty);
    EXPECT_GE(d.value().curveRows, 1);
    EXPECT_GE(d.value().bandRows, 1);
}

TEST(SlugBands, ListsHoldExactlyTheCurvesMeetingTheGrownBand) {
    // Brute force: band b spans [(b − offset)/scale, (b + 1 − offset)/scale] (the end bands to
    // infinity) grown by the overlap and the ss expansion; a curve belongs iff its control-point
    // range meets it and it is not a straight line along the ray.
    auto font = test::loadFont("Blankenburg_UNZ1A.ttf");
    ASSERT_TRUE(font);
    for (char32_t ch : std::u32string(U"gQ&")) {
        std::vector<QuadCurve> flat;
        for (const auto& k : quantiseOutline(font->glyph(font->glyphIndex(ch)).value()->outline, 16))
            flat.insert(flat.end(), k.begin(), k.end());
        Box box;
        for (const auto& c : flat) box.add(curveBounds(c));
        for (int n : {1, 5, 16, 32})
            for (double expand : {0.0, 0.5 / 12}) {
                float sx, sy, ox, oy;
                SlugGlyphBands b = buildGlyphBands(flat, box, n, n, expand, sx, sy, ox, oy);
                for (int vertical = 0; vertical < 2; ++vertical)
                    for (int band = 0; band < n; ++band) {
                        float scale = vertical ? sx : sy, offset = vertical ? ox : oy;
                        double grow = kSlugBandOverlapEm + expand;
                        double lo = band == 0 ? -INFINITY : (band - double(offset)) / scale - grow;
                        double hi = band == n - 1 ? INFINITY : (band + 1 - double(offset)) / scale + grow;
                        std::set<int> want;
                        for (std::size_t i = 0; i < flat.size(); ++i) {
                            const QuadCurve& c = flat[i];
                            auto a = [vertical](Vec2 p) { return vertical ? p.x : p.y; };
                            double cmin = std::min({a(c.p0), a(c.p1), a(c.p2)}), cmax = std::max({a(c.p0), a(c.p1), a(c.p2)});
                            if (cmin == cmax) continue;
                            if (cmax >= lo && cmin <= hi) want.insert(static_cast<int>(i));
                        }
                        const auto& list = vertical ? b.v[band] : b.h[band];
                        EXPECT_EQ(std::set<int>(list.begin(), list.end()), want) << "band " << band << " of " << n;
                        EXPECT_EQ(list.size(), want.size());
                    }
            }
    }
}
