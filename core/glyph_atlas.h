// Packs glyph images (coverage bitmaps or distance fields) into one atlas texture: shelves
// sorted by height, 1024 wide unless a glyph is wider, growing in height as needed.
// It does not make the images (the generators do) and does not touch GL.
#pragma once
#include <vector>

namespace gs {

struct AtlasRect {
    int x = 0, y = 0, w = 0, h = 0;
};

struct AtlasPacking {
    int width = 0, height = 0;
    std::vector<AtlasRect> rects;  // same order as the requested sizes
};

/// Places rectangles of the given sizes with `padding` texels between them; the atlas is at
/// least `minSide` square and grows (height first) when they do not fit.
AtlasPacking packAtlas(const std::vector<AtlasRect>& sizes, int padding = 1, int minSide = 1024);

}  // namespace gs
