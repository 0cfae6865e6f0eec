// Shaping: our layout against `hb-shape` (libharfbuzz-bin) for the same font, text and features;
// bidirectional lines against FriBidi's visual order; GPOS kerning and GSUB ligatures against the
// unshaped layout; line breaking at spaces.
#include <gtest/gtest.h>

#include <fribidi.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "test_helpers.h"
#include "text_layout.h"

using namespace gs;

namespace {

constexpr double kSize = 48;             // px per em of every layout here
constexpr double kTolerancePx = 1.0 / 64;  // the bound on positions

struct HbGlyph {
    uint32_t glyph = 0, cluster = 0;
    Vec2 penPx{0.0};  // the glyph's origin (pen plus offset), image space, pen starting at 0
};

/// hb-shape's glyphs of `text` at kSize, in its visual order, its pen starting at (0, 0). It
/// shapes at 64 units per font unit (--font-size), as our shaper does, so nothing is rounded.
std::vector<HbGlyph> hbShape(const Font& font, const std::string& text, const std::string& options) {
    // One file per process: ctest runs these tests in parallel processes.
    const std::string textFile =
        std::string(GS_BINARY_DIR) + "/hb-shape-input-" + std::to_string(getpid()) + ".txt";
    std::ofstream(textFile) << text;
    const double scale = 64 * font.unitsPerEm();
    std::string cmd = "LANG=C hb-shape --output-format=json --no-glyph-names --font-size=" +
                      std::to_string(static_cast<int>(scale)) + " " + options + " '" + font.path() +
                      "' --text-file='" + textFile + "' 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (p && fgets(buf, sizeof buf, p)) out += buf;
    int rc = p ? pclose(p) : -1;
    std::remove(textFile.c_str());
    EXPECT_EQ(rc, 0) << cmd << "\n" << out << "(hb-shape comes with libharfbuzz-bin)";
    std::vector<HbGlyph> glyphs;
    if (rc != 0) return glyphs;
    auto j = nlohmann::json::parse(out, nullptr, false);
    EXPECT_TRUE(j.is_array()) << out;
    double x = 0;
    for (const auto& g : j) {
        double dx = g["dx"].get<double>(), dy = g["dy"].get<double>();
        glyphs.push_back({g["g"].get<uint32_t>(), g["cl"].get<uint32_t>(),
                          Vec2((x + dx) / scale * kSize, -dy / scale * kSize)});
        x += g["ax"].get<double>();
    }
    return glyphs;
}

/// Compares a one-line layout (origin 0) with hb-shape's glyphs that have ink (the layout keeps
/// blank glyphs only as advances).
void expectSameAsHbShape(const std::string& fontName, const std::string& text, const ShapingOptions& o,
                         const std::string& hbOptions) {
    SCOPED_TRACE(fontName + ": " + text + " [" + hbOptions + "]");
    auto font = test::loadFont(fontName);
    ASSERT_TRUE(font);
    ASSERT_TRUE(validateShaping(o).ok());
    auto layout = layoutText(*font, decodeUtf8(text), kSize, Vec2(0.0), 0, o);
    ASSERT_TRUE(layout.ok()) << layout.error();
    EXPECT_TRUE(layout.value().shaped);
    std::vector<HbGlyph> want;
    for (const auto& g : hbShape(*font, text, hbOptions))
        if (!font->glyph(g.glyph).value()->outline.empty()) want.push_back(g);
    const auto& got = layout.value().glyphs;
    ASSERT_EQ(got.size(), want.size());
    ASSERT_GE(got.size(), 3u);
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].glyph, want[i].glyph) << "glyph " << i;
        EXPECT_EQ(got[i].cluster, want[i].cluster) << "glyph " << i;
        EXPECT_NEAR(got[i].penPx.x, want[i].penPx.x, kTolerancePx) << "glyph " << i;
        EXPECT_NEAR(got[i].penPx.y, want[i].penPx.y, kTolerancePx) << "glyph " << i;
    }
}

ShapingOptions withFeatures(const std::string& f) {
    ShapingOptions o;
    o.features = f;
    return o;
}

}  // namespace

TEST(TextLayout, OpenSansMatchesHbShape) {
    expectSameAsHbShape("OpenSans-Regular.ttf", "AVATAR Tower office 0123", {}, "");
    expectSameAsHbShape("OpenSans-Regular.ttf", "AVATAR Tower office", withFeatures("kern=0,liga=0"),
                        "--features=kern=0,liga=0");
}

TEST(TextLayout, LinuxLibertineMatchesHbShape) {
    // Kerning only through GPOS; fi, ffi and ffl ligatures through GSUB; small capitals.
    expectSameAsHbShape("LinLibertine_R.otf", "AVATAR Tower office affluent fjord", {}, "");
    expectSameAsHbShape("LinLibertine_R.otf", "Small Caps 1234", withFeatures("smcp,onum"), "--features=smcp,onum");
    expectSameAsHbShape("LinLibertine_R.otf", "AVATAR office", withFeatures("kern=0"), "--features=kern=0");
}

TEST(TextLayout, ArabicMatchesHbShape) {
    // Joining forms, right to left, and vowel marks positioned over their bases.
    expectSameAsHbShape("NotoNaskhArabic-Regular.ttf", "بِسْمِ اللّٰهِ السلام عليكم", {}, "");
    ShapingOptions ar;
    ar.language = "ar";
    ar.script = "arab";
    expectSameAsHbShape("NotoNaskhArabic-Regular.ttf", "مرحبا بالعالم", ar, "--language=ar --script=Arab");
}

TEST(TextLayout, DevanagariMatchesHbShape) {
    // The i-matra reordered before its consonant, conjuncts through half forms, marks.
    expectSameAsHbShape("Lohit-Devanagari.ttf", "हिन्दी किताब संस्कृत क्षत्रिय", {}, "");
    expectSameAsHbShape("Lohit-Devanagari.ttf", "हिन्दी", withFeatures("half=0"), "--features=half=0");
}

TEST(TextLayout, DirectionOverrideShapesTheWholeTextThatWay) {
    ShapingOptions rtl;
    rtl.direction = TextDirection::Rtl;
    expectSameAsHbShape("OpenSans-Regular.ttf", "AVATAR office", rtl, "--direction=rtl");
}

TEST(TextLayout, ArabicRunsAreRightToLeftAndJoined) {
    auto font = test::loadFont("NotoNaskhArabic-Regular.ttf");
    ASSERT_TRUE(font);
    const std::u32string text = decodeUtf8("سلام");
    auto layout = layoutText(*font, text, kSize, Vec2(0.0));
    ASSERT_TRUE(layout.ok()) << layout.error();
    const auto& g = layout.value().glyphs;
    ASSERT_EQ(g.size(), 4u);
    // Right to left: the first character is drawn right-most.
    for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g[i].cluster, 3 - i);
    // Joined: the initial and medial forms are other glyphs than the isolated letters.
    EXPECT_NE(g[3].glyph, font->glyphIndex(text[0]));
    EXPECT_NE(g[2].glyph, font->glyphIndex(text[1]));
}

TEST(TextLayout, MixedDirectionLineComesOutInFriBidiVisualOrder) {
    auto font = test::loadFont("NotoNaskhArabic-Regular.ttf");
    ASSERT_TRUE(font);
    // Latin (drawn as .notdef by this font), Arabic, European digits after Arabic (which the
    // algorithm reads as Arabic numbers, left to right inside the right-to-left run), Latin again.
    const std::string utf8 = "abc سلام 123 def";
    const std::u32string text = decodeUtf8(utf8);
    auto layout = layoutText(*font, text, kSize, Vec2(0.0));
    ASSERT_TRUE(layout.ok()) << layout.error();
    std::vector<uint32_t> clusters;
    for (const auto& g : layout.value().glyphs) clusters.push_back(g.cluster);
    // Written out by hand: abc, then 123, then سلام mirrored, then def.
    const std::vector<uint32_t> expected = {0, 1, 2, 9, 10, 11, 7, 6, 5, 4, 13, 14, 15};
    EXPECT_EQ(clusters, expected);
    // FriBidi's own order of the characters (fribidi_log2vis), blank characters dropped.
    std::vector<FriBidiStrIndex> v2l(text.size());
    std::vector<FriBidiChar> visual(text.size());
    FriBidiParType base = FRIBIDI_PAR_ON;
    ASSERT_NE(fribidi_log2vis(reinterpret_cast<const FriBidiChar*>(text.data()), static_cast<FriBidiStrIndex>(text.size()),
                              &base, visual.data(), nullptr, v2l.data(), nullptr),
              0);
    std::vector<uint32_t> fribidi;
    for (FriBidiStrIndex l : v2l)
        if (text[static_cast<std::size_t>(l)] != U' ') fribidi.push_back(static_cast<uint32_t>(l));
    EXPECT_EQ(clusters, fribidi);
    // Pens never move left along the visual order (a joining alef has no advance of its own).
    for (std::size_t i = 1; i < layout.value().glyphs.size(); ++i)
        EXPECT_GE(layout.value().glyphs[i].penPx.x, layout.value().glyphs[i - 1].penPx.x) << i;
}

TEST(TextLayout, RightToLeftParagraphPutsItsFirstWordRightMost) {
    auto font = test::loadFont("NotoNaskhArabic-Regular.ttf");
    ASSERT_TRUE(font);
    // An Arabic paragraph with a Latin word inside: the paragraph is right to left, so the Latin
    // word sits between the two Arabic words, the first Arabic word right-most.
    const std::u32string text = decodeUtf8("سلام abc عليكم");
    auto layout = layoutText(*font, text, kSize, Vec2(0.0));
    ASSERT_TRUE(layout.ok()) << layout.error();
    const auto& g = layout.value().glyphs;
    ASSERT_FALSE(g.empty());
    EXPECT_EQ(g.back().cluster, 0u);   // the first letter, right-most
    EXPECT_EQ(g.front().cluster, 13u);  // the last letter, left-most
    std::vector<uint32_t> latin;
    for (const auto& x : g)
        if (x.cluster >= 5 && x.cluster <= 7) latin.push_back(x.cluster);
    EXPECT_EQ(latin, (std::vector<uint32_t>{5, 6, 7}));  // left to right inside
}

TEST(TextLayout, KerningAndLigaturesDifferFromTheUnshapedLayoutWhereTheFontSays) {
    // "AVATAR office" in Linux Libertine, which kerns only through GPOS: the shaped layout is the
    // unshaped one (a glyph per character, hmtx advances) with each pen moved by the kerning
    // hb-shape reports (its advances with kern on minus with kern off) and f, f, i as f_f_i.
    auto font = test::loadFont("LinLibertine_R.otf");
    ASSERT_TRUE(font);
    const std::string utf8 = "AVATAR office";
    const std::u32string text = decodeUtf8(utf8);
    auto shaped = layoutText(*font, text, kSize, Vec2(0.0));
    ASSERT_TRUE(shaped.ok()) << shaped.error();
    auto kerned = hbShape(*font, utf8, "");
    auto unkerned = hbShape(*font, utf8, "--features=kern=0");
    ASSERT_EQ(kerned.size(), unkerned.size());
    // The unshaped pens.
    std::vector<double> plainPen;
    double x = 0;
    for (char32_t c : text) {
        plainPen.push_back(x);
        x += font->glyph(font->glyphIndex(c)).value()->advanceEm * kSize;
    }
    const auto& g = shaped.value().glyphs;
    ASSERT_EQ(g.size(), 10u);  // 13 characters less the space, ffi as one glyph
    // Each pen: the unshaped one, plus the kerning before it, plus what a ligature before it
    // advances unlike its characters (its own advance against theirs).
    double shift = 0;
    int kernedPairs = 0;
    std::size_t k = 0;
    auto plainAdvance = [&](char32_t c) { return font->glyph(font->glyphIndex(c)).value()->advanceEm * kSize; };
    for (std::size_t i = 0; i < kerned.size(); ++i) {
        double kern = i + 1 < kerned.size() ? (kerned[i + 1].penPx.x - kerned[i].penPx.x) -
                                                  (unkerned[i + 1].penPx.x - unkerned[i].penPx.x)
                                            : 0.0;
        kernedPairs += std::abs(kern) > 0.01;
        if (!font->glyph(kerned[i].glyph).value()->outline.empty()) {
            EXPECT_NEAR(g[k].penPx.x, plainPen[g[k].cluster] + shift, kTolerancePx) << "glyph " << k;
            std::u32string chars = clusterText(shaped.value(), g[k].cluster);
            double own = font->glyph(g[k].glyph).value()->advanceEm * kSize, theirs = 0;
            for (char32_t c : chars) theirs += plainAdvance(c);
            shift += own - theirs;
            ++k;
        }
        shift += kern;
    }
    EXPECT_GE(kernedPairs, 4);  // A-V, V-A, A-T, T-A at least
    // The ligature: one glyph, named so by the font, for the three characters of its cluster.
    const PlacedGlyph& ffi = g[7];
    EXPECT_EQ(font->glyph(ffi.glyph).value()->name, "f_f_i");
    EXPECT_EQ(ffi.cluster, 8u);
    EXPECT_EQ(clusterText(shaped.value(), ffi.cluster), U"ffi");
    // Without liga and kern the layout is the unshaped one.
    auto plain = layoutText(*font, text, kSize, Vec2(0.0), 0, withFeatures("kern=0,liga=0"));
    ASSERT_TRUE(plain.ok());
    ASSERT_EQ(plain.value().glyphs.size(), 12u);
    for (const auto& p : plain.value().glyphs) {
        EXPECT_EQ(p.glyph, font->glyphIndex(p.codepoint));
        EXPECT_NEAR(p.penPx.x, plainPen[p.cluster], kTolerancePx);
    }
}

TEST(TextLayout, WrapsAtSpacesAndKeepsEveryGlyph) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    const std::u32string text = U"one two three four five six";
    auto oneLine = layoutText(*font, text, 20, Vec2(8, 30));
    auto wrapped = layoutText(*font, text, 20, Vec2(8, 30), 100);
    ASSERT_TRUE(oneLine.ok() && wrapped.ok());
    EXPECT_EQ(wrapped.value().glyphs.size(), oneLine.value().glyphs.size());
    EXPECT_GT(wrapped.value().lastBaselinePx, oneLine.value().lastBaselinePx);
    // Every line starts at the origin, and a word never straddles two lines.
    for (const auto& g : wrapped.value().glyphs) EXPECT_LE(g.penPx.x, 8 + 100);
    int lineStarts = 0;
    for (const auto& g : wrapped.value().glyphs) lineStarts += std::abs(g.penPx.x - 8) < 1e-9;
    EXPECT_EQ(lineStarts, static_cast<int>(std::round((wrapped.value().lastBaselinePx - 30) /
                                                      (font->lineHeightEm() * 20))) + 1);
}

TEST(TextLayout, SyntheticFontsLayOutOneGlyphPerCharacter) {
    auto font = Font::synthetic("boxes.ttf", {{0, "a", test::square(0, 0, 0.5), 0.6}, {0, "b", test::square(0, 0, 0.4), 0.5}},
                                {'a', 'b'});
    auto layout = layoutText(*font, U"abba", 10, Vec2(0.0));
    ASSERT_TRUE(layout.ok()) << layout.error();
    EXPECT_FALSE(layout.value().shaped);
    ASSERT_EQ(layout.value().glyphs.size(), 4u);
    EXPECT_DOUBLE_EQ(layout.value().glyphs[3].penPx.x, 6 + 5 + 5);
}

TEST(ShapingOptions, BadValuesAreErrorsNamingThem) {
    ShapingOptions o;
    o.features = "kern=0,smpc";
    auto r = validateShaping(o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("'smpc'"), std::string::npos) << r.error();
    o.features = "kern=0,liga=0,smcp,+ss03,cv12=2";
    EXPECT_TRUE(validateShaping(o).ok());
    o.features = "kern==";
    EXPECT_FALSE(validateShaping(o).ok());
    o = {};
    o.script = "Xyzw";
    r = validateShaping(o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("Xyzw"), std::string::npos);
    o.script = "deva";
    EXPECT_TRUE(validateShaping(o).ok());
    EXPECT_EQ(canonicalScript("deva"), "Deva");
    o = {};
    o.language = "not a tag";
    EXPECT_FALSE(validateShaping(o).ok());
    o.language = "hi-IN";
    EXPECT_TRUE(validateShaping(o).ok());
    EXPECT_FALSE(parseDirection("ttb").ok());
    EXPECT_FALSE(parseDirection("sideways").ok());
    EXPECT_EQ(parseDirection("rtl").value(), TextDirection::Rtl);
}
