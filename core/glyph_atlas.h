// Packs glyph images (coverage bitmaps or distance fields) into one atlas texture: shelves
// sorted by height, 1024 wide unless a glyph is wider, widening towards a square (up to the
// side limit it is given) when the shelves grow taller than wide.
// It does not make the images (the generators do) and does not touch GL.
#pragma once
#include <cstdint>
#include <vector>

#include "font_loader.h"
#include "result.h"

namespace gs {

struct AtlasRect {
    int x = 0, y = 0, w = 0, h = 0;
};

struct AtlasPacking {
    int width = 0, height = 0;
    std::vector<AtlasRect> rects;  // same order as the requested sizes
};

/// The smallest GL_MAX_TEXTURE_SIZE OpenGL 4.5 allows: the side every GL 4.5 GPU takes.
constexpr int kMinGlTextureSide = 16384;

/// Places rectangles of the given sizes with `padding` texels between them. The atlas is at least
/// `minSide` square; when the shelves grow taller than wide it widens towards a square, to at most
/// `maxSide` (pass the GPU's GL_MAX_TEXTURE_SIZE). What still does not fit comes back wider or
/// taller than `maxSide`: the caller refuses it with the sizes.
AtlasPacking packAtlas(const std::vector<AtlasRect>& sizes, int padding = 1, int minSide = 1024,
                       int maxSide = kMinGlTextureSide);

/// Texels a glyph atlas may hold in all, whatever the GPU takes: 2^28 (one 16384² texture). It
/// also bounds what rasterizing them costs on the way (8 bytes a texel of double coverage).
constexpr double kMaxAtlasTexels = 268435456.0;

/// Refuses, before anything is rasterized, coverage bitmaps of `glyphs` at `sizePx` px per em
/// (outline bounds rounded out plus a pixel each side) that no `maxSide` texture could hold: one
/// wider or taller than it, or all together past its area or kMaxAtlasTexels. The sentence names
/// the font, the largest glyph, its size and the limit. Glyphs that do not load are not checked.
Result<void> checkAtlasBitmaps(const Font& font, const std::vector<uint32_t>& glyphs, double sizePx, int maxSide);

}  // namespace gs
