// The per-glyph results a renderer keeps between scenes (the atlas's bitmaps, the field methods'
// fields, the hybrids' glyph data) with the font, and size, they belong to; and the part of
// prepare() and upload() every such renderer shares: which glyphs a scene lacks, making those
// through the BuildCache in parallel, merging them in. It knows nothing of what a glyph's result
// is and makes no GL call.
#pragma once
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "build_cache.h"
#include "method_renderer.h"

namespace gs {

/// The distinct glyphs of `scene`, ascending.
inline std::set<uint32_t> distinctGlyphs(const Scene& scene) {
    std::set<uint32_t> glyphs;
    for (const auto& g : scene.glyphs) glyphs.insert(g.glyph);
    return glyphs;
}

/// What prepare() made for a GlyphStore; upload() merges it.
template <class V>
struct GlyphsMade {
    std::vector<std::pair<uint32_t, std::shared_ptr<const V>>> glyphs;  // those the store lacked
    int built = 0;             // of `glyphs`, those built (the rest came from the BuildCache)
    bool reusesStore = false;  // the scene's other glyphs are expected in the store
};

/// How GlyphStore::makeMissing makes the glyphs a store lacks.
struct GlyphBuild {
    std::string method;             // the renderer's id, for the cancellation's error
    const char* stage = "";         // reported to `progress`, e.g. "fields"
    BuildProgress* progress = nullptr;
    BuildCache* cache = nullptr;    // null: nothing is looked up or stored
    std::string keyPrefix;          // a glyph's cache key: keyPrefix + its index
};

template <class V>
class GlyphStore {
public:
    /// Whether the store's glyphs are those of `font` at `sizePx` (0 for results that do not
    /// depend on the size): glyph indices are per font, and another font's or size's reuse nothing.
    bool holds(const std::shared_ptr<const Font>& font, double sizePx = 0) const {
        return font == font_ && sizePx == sizePx_;
    }
    /// Of `wanted`, the glyphs the store lacks for `font` at `sizePx` (all of them where it holds another's).
    std::vector<uint32_t> missing(const std::set<uint32_t>& wanted, const std::shared_ptr<const Font>& font,
                                  double sizePx = 0) const {
        const bool reuse = holds(font, sizePx);
        std::vector<uint32_t> out;
        for (uint32_t g : wanted)
            if (!reuse || !items_.count(g)) out.push_back(g);
        return out;
    }
    /// For prepare(): the missing() glyphs, each shared from `how.cache` where it holds one under
    /// its key, the rest made by `build(glyph)` (a Result<V>) in parallel and stored in the cache
    /// with `bytes(value)` as their size. The error of the first glyph (in index order) that
    /// failed, or "<method>: the build was cancelled.".
    template <class Build, class Bytes>
    Result<GlyphsMade<V>> makeMissing(const std::set<uint32_t>& wanted, const std::shared_ptr<const Font>& font,
                                      double sizePx, const GlyphBuild& how, Build&& build, Bytes&& bytes) const;
    /// For upload(): adds prepare()'s `made` for `font` at `sizePx`, first dropping the glyphs of
    /// another font or size. False, changing nothing, where prepare() counted on glyphs the store
    /// has dropped since: then the scene is to be built again, whole.
    bool merge(GlyphsMade<V>&& made, const std::shared_ptr<const Font>& font, double sizePx = 0) {
        if (!holds(font, sizePx)) {
            if (made.reusesStore) return false;
            items_.clear();
            font_ = font;
            sizePx_ = sizePx;
        }
        for (auto& [g, value] : made.glyphs) items_[g] = std::move(value);
        made.glyphs.clear();
        return true;
    }

    /// A glyph's result, or null when the store lacks it.
    const V* find(uint32_t glyph) const {
        auto it = items_.find(glyph);
        return it == items_.end() ? nullptr : it->second.get();
    }
    const std::map<uint32_t, std::shared_ptr<const V>>& all() const { return items_; }
    /// The size the store's glyphs were made at: -1 before the first merge.
    double sizePx() const { return sizePx_; }

private:
    std::map<uint32_t, std::shared_ptr<const V>> items_;
    std::shared_ptr<const Font> font_;
    double sizePx_ = -1;
};

template <class V>
template <class Build, class Bytes>
Result<GlyphsMade<V>> GlyphStore<V>::makeMissing(const std::set<uint32_t>& wanted,
                                                 const std::shared_ptr<const Font>& font, double sizePx,
                                                 const GlyphBuild& how, Build&& build, Bytes&& bytes) const {
    const std::vector<uint32_t> glyphs = missing(wanted, font, sizePx);
    auto key = [&](std::size_t i) { return how.keyPrefix + std::to_string(glyphs[i]); };
    std::vector<std::shared_ptr<const V>> made(glyphs.size());
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < glyphs.size(); ++i)
        if (!how.cache || !(made[i] = how.cache->find<V>(key(i)))) todo.push_back(i);
    std::vector<std::string> errors(glyphs.size());
    bool finished = parallelForWithProgress(todo.size(), how.progress, how.stage, [&](std::size_t t) {
        const std::size_t i = todo[t];
        Result<V> value = build(glyphs[i]);
        if (value.ok()) made[i] = std::make_shared<const V>(std::move(value.value()));
        else errors[i] = value.error();
    });
    if (!finished) return makeError(how.method + ": the build was cancelled.");
    for (const auto& e : errors)
        if (!e.empty()) return makeError(e);
    if (how.cache)
        for (std::size_t i : todo) how.cache->store(key(i), made[i], bytes(*made[i]), font);
    GlyphsMade<V> out;
    out.reusesStore = holds(font, sizePx);
    out.built = static_cast<int>(todo.size());
    for (std::size_t i = 0; i < glyphs.size(); ++i) out.glyphs.emplace_back(glyphs[i], std::move(made[i]));
    return out;
}

}  // namespace gs
