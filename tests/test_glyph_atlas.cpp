// packAtlas: rectangles inside the atlas, padded apart, none overlapping; 1024 wide for a text's
// worth of small glyphs, widening towards a square up to the side limit for large fields, and
// past the limit (for the caller's error) only when they cannot fit.
#include "glyph_atlas.h"

#include <gtest/gtest.h>

#include <random>

#include "test_helpers.h"

namespace gs {
namespace {

void expectValid(const std::vector<AtlasRect>& sizes, const AtlasPacking& p, int padding) {
    ASSERT_EQ(p.rects.size(), sizes.size());
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        const AtlasRect& r = p.rects[i];
        EXPECT_EQ(r.w, sizes[i].w);
        EXPECT_EQ(r.h, sizes[i].h);
        EXPECT_GE(r.x, padding);
        EXPECT_GE(r.y, padding);
        EXPECT_LE(r.x + r.w + padding, p.width) << i;
        EXPECT_LE(r.y + r.h + padding, p.height) << i;
    }
    for (std::size_t i = 0; i < sizes.size(); ++i)
        for (std::size_t j = i + 1; j < sizes.size(); ++j) {
            const AtlasRect &a = p.rects[i], &b = p.rects[j];
            bool apart = a.x + a.w + padding <= b.x || b.x + b.w + padding <= a.x || a.y + a.h + padding <= b.y ||
                         b.y + b.h + padding <= a.y;
            EXPECT_TRUE(apart) << i << " and " << j << " overlap or touch";
        }
}

TEST(GlyphAtlas, SmallGlyphsStayInOne1024Square) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> side(4, 60);
    std::vector<AtlasRect> sizes;
    for (int i = 0; i < 94; ++i) sizes.push_back({0, 0, side(rng), side(rng)});
    AtlasPacking p = packAtlas(sizes);
    EXPECT_EQ(p.width, 1024);
    EXPECT_EQ(p.height, 1024);
    expectValid(sizes, p, 1);
}

TEST(GlyphAtlas, LargeFieldsWidenTowardsASquareWithinTheLimit) {
    // 94 fields of ~700 × 1100 texels (sdf.res=1024 on ASCII): 1024 wide they would stack
    // 100,000 texels tall, past any GPU; ~8,500 square they fit a 16384 limit.
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> w(300, 900), h(900, 1200);
    std::vector<AtlasRect> sizes;
    long area = 0;
    for (int i = 0; i < 94; ++i) {
        sizes.push_back({0, 0, w(rng), h(rng)});
        area += static_cast<long>(sizes.back().w) * sizes.back().h;
    }
    AtlasPacking p = packAtlas(sizes, 1, 1024, 16384);
    expectValid(sizes, p, 1);
    EXPECT_LE(p.width, 16384);
    EXPECT_LE(p.height, 16384);
    EXPECT_LE(p.height, p.width + 1200) << "about square: no taller than wide by more than a shelf";
    EXPECT_LT(static_cast<double>(p.width) * p.height, 1.6 * area) << "shelves waste under 60%";
    // A lower limit is respected: the width stops there and the height takes the rest.
    AtlasPacking narrow = packAtlas(sizes, 1, 1024, 4096);
    expectValid(sizes, narrow, 1);
    EXPECT_EQ(narrow.width, 4096);
    EXPECT_GT(narrow.height, 4096);
}

TEST(GlyphAtlas, WhatCannotFitComesBackPastTheLimit) {
    // Too much area: 40 fields of 4000 × 4000 need 640 M texels, a 16384 square holds 268 M.
    std::vector<AtlasRect> many(40, AtlasRect{0, 0, 4000, 4000});
    AtlasPacking p = packAtlas(many, 1, 1024, 16384);
    expectValid(many, p, 1);
    EXPECT_EQ(p.width, 16384);
    EXPECT_GT(p.height, 16384);
    // One field wider than the limit: the atlas is that wide.
    std::vector<AtlasRect> wide = {{0, 0, 20000, 10}, {0, 0, 10, 10}};
    AtlasPacking q = packAtlas(wide, 1, 1024, 16384);
    expectValid(wide, q, 1);
    EXPECT_GT(q.width, 16384);
    // A height that fits exactly is not rounded past a limit that is no multiple of 64.
    std::vector<AtlasRect> tall = {{0, 0, 100, 5000}};
    AtlasPacking t = packAtlas(tall, 1, 16, 5010);
    EXPECT_LE(t.height, 5010);
    EXPECT_EQ(t.width, 102) << "one tall field gets no wider: widening cannot make it shorter";
    expectValid(tall, t, 1);
}

TEST(GlyphAtlas, BitmapsPastTheLimitAreRefusedBeforeRasterizing) {
    auto font = test::loadFont("OpenSans-Regular.ttf");
    ASSERT_TRUE(font);
    std::vector<uint32_t> text;
    for (char32_t c : U"Hamburg") text.push_back(font->glyphIndex(c));
    EXPECT_TRUE(checkAtlasBitmaps(*font, text, 48, 16384).ok());
    EXPECT_TRUE(checkAtlasBitmaps(*font, text, 4000, 16384).ok());
    // One glyph past the side: named with its size and the limit.
    auto w = checkAtlasBitmaps(*font, {font->glyphIndex('W')}, 100000, 16384);
    ASSERT_FALSE(w.ok());
    for (const char* part : {"OpenSans-Regular.ttf", "glyph 'W'", "100000 px per em", "16384"})
        EXPECT_NE(w.error().find(part), std::string::npos) << part << ": " << w.error();
    // A lower limit refuses what a larger one takes.
    EXPECT_FALSE(checkAtlasBitmaps(*font, {font->glyphIndex('W')}, 4000, 2048).ok());
    // Every side within the limit, the area past one texture: refused too.
    auto area = checkAtlasBitmaps(*font, text, 20000, 16384);
    ASSERT_FALSE(area.ok());
    EXPECT_NE(area.error().find("atlas"), std::string::npos) << area.error();
    // Blank glyphs (the space) need no bitmap.
    EXPECT_TRUE(checkAtlasBitmaps(*font, {font->glyphIndex(' ')}, 100000, 16384).ok());
}

}  // namespace
}  // namespace gs
