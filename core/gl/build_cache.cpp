#include "build_cache.h"

#include <chrono>
#include <cstdio>

#include "shader_source.h"
#include "stopwatch.h"

namespace gs {

Result<std::shared_ptr<const Program>> BuildCache::program(const std::string& vertFile, const std::string& fragFile,
                                                           const std::vector<std::string>& defines, bool& reused) {
    // The key is what the driver compiles: each stage's text with its includes resolved (the
    // embedded shaders/ files) and the defines.
    std::string key;
    for (const std::string* file : {&vertFile, &fragFile}) {
        auto text = shaderWithIncludes(*file);
        if (!text.ok()) return makeError(text.error());
        key += "\n#stage " + *file + "\n" + text.value();
    }
    for (const auto& d : defines) key += "\n#define " + d;
    auto it = programs_.find(key);
    reused = it != programs_.end();
    if (reused) return it->second;
    auto p = buildProgram(vertFile, fragFile, defines);
    if (!p.ok()) return makeError(p.error());
    auto shared = std::make_shared<const Program>(std::move(p.value()));
    programs_[key] = shared;
    return shared;
}

std::shared_ptr<const void> BuildCache::findAny(const std::string& key) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(key);
    if (it == entries_.end()) return nullptr;
    ages_.splice(ages_.begin(), ages_, it->second.age);
    return it->second.value;
}

void BuildCache::store(const std::string& key, std::shared_ptr<const void> value, std::size_t bytes,
                       std::shared_ptr<const void> owner) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(key);
    if (it != entries_.end()) {
        bytes_ -= it->second.bytes;
        ages_.erase(it->second.age);
        entries_.erase(it);
    }
    ages_.push_front(key);
    entries_[key] = Entry{std::move(value), std::move(owner), bytes, ages_.begin()};
    bytes_ += bytes;
    // Oldest first, never the entry just stored.
    while (bytes_ > budget_ && ages_.size() > 1) {
        auto old = entries_.find(ages_.back());
        bytes_ -= old->second.bytes;
        entries_.erase(old);
        ages_.pop_back();
    }
}

std::size_t BuildCache::bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return bytes_;
}

std::size_t BuildCache::entries() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
}

Result<std::shared_ptr<const Program>> cachedProgram(BuildCache* cache, const std::string& vertFile,
                                                     const std::string& fragFile,
                                                     const std::vector<std::string>& defines, StageLog& log) {
    auto start = std::chrono::steady_clock::now();
    bool reused = false;
    Result<std::shared_ptr<const Program>> out = makeError("");
    if (cache) {
        out = cache->program(vertFile, fragFile, defines, reused);
    } else {
        auto p = buildProgram(vertFile, fragFile, defines);
        if (p.ok()) out = std::make_shared<const Program>(std::move(p.value()));
        else out = makeError(p.error());
    }
    if (out.ok()) noteStage(log, "program", reused ? 0 : 1, reused ? 1 : 0, msSince(start));
    return out;
}

Result<std::shared_ptr<const SlugData>> cachedSlugData(BuildCache* cache, const std::shared_ptr<const Font>& font,
                                                       const std::vector<uint32_t>& glyphs,
                                                       const SlugSettings& settings, double autoBudget, bool& reused) {
    reused = false;
    // Refused settings stay refused, cached or not.
    if (auto valid = checkSlugSettings(settings); !valid.ok()) return makeError(font->fileName() + ": " + valid.error());
    std::string key = "bands|" + fontKey(font.get()) + slugDataKey(settings, autoBudget) + "|glyphs=";
    for (uint32_t g : glyphs) key += std::to_string(g) + ",";
    if (cache)
        if (auto hit = cache->find<SlugData>(key)) {
            reused = true;
            return hit;
        }
    auto built = buildSlugData(*font, glyphs, settings, autoBudget);
    if (!built.ok()) return makeError(built.error());
    auto shared = std::make_shared<const SlugData>(std::move(built.value()));
    if (cache) cache->store(key, shared, shared->gpuBytes() + 64, font);
    return shared;
}

std::string fontKey(const Font* font) {
    // The address names the object (an instance of a variable font, a cubic tolerance: each is
    // its own Font; the entries keep theirs alive, so it is not reused while it is a key); the
    // rest says which font that is, for a reader of the keys.
    char head[64];
    std::snprintf(head, sizeof head, "font@%p|", static_cast<const void*>(font));
    if (!font) return head;
    char tol[40];
    std::snprintf(tol, sizeof tol, "|%d|tol=%.9g|", font->face(), font->cubicToleranceEm());
    std::string k = head + font->path() + tol;
    for (double c : font->designCoords()) k += std::to_string(c) + ",";
    return k + "|";
}

std::string stageKey(const std::string& method, const std::string& stage, const Settings& s) {
    const MethodInfo* m = findMethod(method);
    if (!m) return "";
    for (const auto& st : m->stages)
        if (st.name == stage) {
            std::string k = stage;
            for (const auto& key : st.params)
                if (const ParamSpec* p = findParam(key)) k += "|" + key + "=" + p->get(s);
            return k;
        }
    return "";
}

std::string fieldStageKey(const std::string& method, const Settings& s) {
    std::string k = stageKey(method, "fields", s);
    return k.empty() ? k : method + ":" + k;
}

}  // namespace gs
