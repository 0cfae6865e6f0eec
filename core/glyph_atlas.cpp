#include "glyph_atlas.h"

#include <algorithm>
#include <numeric>

namespace gs {

AtlasPacking packAtlas(const std::vector<AtlasRect>& sizes, int padding, int minSide) {
    AtlasPacking out;
    out.rects.resize(sizes.size());
    int widest = 0;
    for (const auto& s : sizes) widest = std::max(widest, s.w + 2 * padding);
    out.width = std::max(minSide, widest);
    std::vector<std::size_t> order(sizes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sizes[a].h > sizes[b].h; });
    int x = padding, y = padding, shelf = 0;
    for (std::size_t i : order) {
        const AtlasRect& s = sizes[i];
        if (x + s.w + padding > out.width) {
            x = padding;
            y += shelf + padding;
            shelf = 0;
        }
        out.rects[i] = {x, y, s.w, s.h};
        x += s.w + padding;
        shelf = std::max(shelf, s.h);
    }
    int used = y + shelf + padding;
    out.height = std::max(minSide, used);
    // Keep the height a multiple of 64 so growth is in coarse steps.
    out.height = (out.height + 63) / 64 * 64;
    return out;
}

}  // namespace gs
