#include "glyph_atlas.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

namespace gs {

namespace {

// Shelf packing at a fixed width, tallest first; returns the height used (with padding).
int packShelves(const std::vector<AtlasRect>& sizes, const std::vector<std::size_t>& order, int width, int padding,
                std::vector<AtlasRect>& rects) {
    int x = padding, y = padding, shelf = 0;
    for (std::size_t i : order) {
        const AtlasRect& s = sizes[i];
        if (x + s.w + padding > width) {
            x = padding;
            y += shelf + padding;
            shelf = 0;
        }
        rects[i] = {x, y, s.w, s.h};
        x += s.w + padding;
        shelf = std::max(shelf, s.h);
    }
    return y + shelf + padding;
}

int roundUp64(double v) { return static_cast<int>(std::ceil(v / 64.0)) * 64; }

}  // namespace

AtlasPacking packAtlas(const std::vector<AtlasRect>& sizes, int padding, int minSide, int maxSide) {
    AtlasPacking out;
    out.rects.resize(sizes.size());
    int widest = 0;
    for (const auto& s : sizes) widest = std::max(widest, s.w + 2 * padding);
    std::vector<std::size_t> order(sizes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sizes[a].h > sizes[b].h; });
    out.width = std::max(minSide, widest);
    int used = packShelves(sizes, order, out.width, padding, out.rects);
    // Taller than wide: widen to the side of the square of the same area, within maxSide, while
    // that makes it shorter (one tall field does not get shorter). Shelves waste some height, so
    // this may take a few rounds; each widens by at least one 64-texel step.
    std::vector<AtlasRect> trial(sizes.size());
    while (used > out.width && out.width < maxSide) {
        int next = std::max(roundUp64(std::sqrt(static_cast<double>(out.width) * used)), out.width + 64);
        next = std::min(next, maxSide);
        int trialUsed = packShelves(sizes, order, next, padding, trial);
        if (trialUsed >= used) break;
        out.width = next;
        used = trialUsed;
        out.rects.swap(trial);
    }
    out.height = std::max(minSide, used);
    // Keep the height a multiple of 64 so growth is in coarse steps.
    out.height = (out.height + 63) / 64 * 64;
    if (out.height > maxSide && used <= maxSide) out.height = maxSide;  // the step must not refuse what fits
    return out;
}

Result<void> checkAtlasBitmaps(const Font& font, const std::vector<uint32_t>& glyphs, double sizePx, int maxSide) {
    // In doubles: at absurd sizes the texel counts overflow int long before they are refused.
    double total = 0, biggest = 0;
    std::string biggestName;
    double bigW = 0, bigH = 0;
    for (uint32_t g : std::set<uint32_t>(glyphs.begin(), glyphs.end())) {
        auto glyph = font.glyph(g);
        if (!glyph.ok()) continue;
        Box b = glyph.value()->outline.bounds();
        if (b.empty()) continue;
        double w = std::ceil(b.hi.x * sizePx) - std::floor(b.lo.x * sizePx) + 2;
        double h = std::ceil(b.hi.y * sizePx) - std::floor(b.lo.y * sizePx) + 2;
        total += (w + 1) * (h + 1);  // with the packer's padding
        if (std::max(w, h) > biggest) biggest = std::max(w, h), biggestName = glyph.value()->name, bigW = w, bigH = h;
    }
    const double area = std::min(static_cast<double>(maxSide) * maxSide, kMaxAtlasTexels);
    char size[32], dims[64];
    std::snprintf(size, sizeof size, "%g", sizePx);
    std::snprintf(dims, sizeof dims, "%.0f×%.0f", bigW, bigH);
    if (biggest > maxSide)
        return makeError(font.fileName() + ", glyph '" + biggestName + "': at " + size + " px per em its bitmap is " + dims +
                         " texels, past this GPU's limit of " + std::to_string(maxSide) +
                         "; lower the size or set atlas.px.");
    if (total > area) {
        char need[64];
        std::snprintf(need, sizeof need, "%.3g texels, more than the %.3g", total, area);
        return makeError(font.fileName() + ": at " + size + " px per em the glyph atlas needs " + need +
                         " one atlas texture may hold; lower the size, set atlas.px or draw fewer glyphs.");
    }
    return {};
}

}  // namespace gs
