// What a window keeps between builds so that a parameter change rebuilds only the stages whose
// inputs it changed (the method table names each stage's keys): compiled programs by their text
// and defines, and each CPU stage's results (bitmaps, fields, hybrid SDFs and regions, Slug
// bands) by the font object, the glyphs and the exact inputs of that stage. Renderers made
// without one build everything, as the commands do (their build_ms is a whole build). It builds
// nothing itself; docs/architecture.md ("Data flow") describes it.
#pragma once
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gl_objects.h"
#include "method_renderer.h"
#include "slug_bands.h"

namespace gs {

class BuildCache {
public:
    /// `budgetBytes`: the CPU stage results kept, least recently used dropped first.
    explicit BuildCache(std::size_t budgetBytes = std::size_t(512) << 20) : budget_(budgetBytes) {}

    /// The program of these files and defines, compiled once: kept by the text the driver
    /// compiles (each file with its includes resolved) and the defines (GL thread; the cache's
    /// context). `reused` says whether it was compiled before.
    Result<std::shared_ptr<const Program>> program(const std::string& vertFile, const std::string& fragFile,
                                                   const std::vector<std::string>& defines, bool& reused);

    /// A stage's stored result under `key`, or null. Any thread.
    template <class T>
    std::shared_ptr<const T> find(const std::string& key) const {
        return std::static_pointer_cast<const T>(findAny(key));
    }
    /// Stores a stage's result of about `bytes` bytes under `key` (a key names its type: keys
    /// start with the stage's name), keeping `owner` (the font the key names) alive with it, so
    /// its address in the key is not reused. Any thread.
    void store(const std::string& key, std::shared_ptr<const void> value, std::size_t bytes,
               std::shared_ptr<const void> owner);

    std::size_t bytes() const;
    std::size_t entries() const;

private:
    std::shared_ptr<const void> findAny(const std::string& key) const;
    struct Entry {
        std::shared_ptr<const void> value, owner;
        std::size_t bytes = 0;
        std::list<std::string>::iterator age;
    };
    mutable std::mutex mutex_;
    mutable std::list<std::string> ages_;  // most recently used first
    std::map<std::string, Entry> entries_;
    std::size_t bytes_ = 0, budget_;
    std::map<std::string, std::shared_ptr<const Program>> programs_;  // GL thread only
};

/// A program through `cache`, or built afresh when it is null; notes the compile or the reuse
/// in `log` (stage "program").
Result<std::shared_ptr<const Program>> cachedProgram(BuildCache* cache, const std::string& vertFile,
                                                     const std::string& fragFile,
                                                     const std::vector<std::string>& defines, StageLog& log);

/// The Slug data of `glyphs` (in that order) of `font` for `settings`, through `cache` when it
/// is not null: the key is what buildSlugData reads (slugDataKey: band counts, precision, the
/// band growth of ss and exact, exact's overlap removal under the fill rule, the auto budget; so
/// slug.aa between avg and wa reuses it) with the font and the glyphs.
Result<std::shared_ptr<const SlugData>> cachedSlugData(BuildCache* cache, const std::shared_ptr<const Font>& font,
                                                       const std::vector<uint32_t>& glyphs,
                                                       const SlugSettings& settings, double autoBudget, bool& reused);

/// "font@0x…|path|face|tol=…|coords|": the part of a stage key that names the font object (glyph
/// indices and outlines are per font; a variable font's instance and the cubic tolerance are
/// each their own Font; the entries keep their font alive, so an address is not reused while it
/// is a key).
std::string fontKey(const Font* font);

/// The values of the keys a method's build stage reads, from the method table's row:
/// "stage|key=value|…" (the empty string when the row has no such stage).
std::string stageKey(const std::string& method, const std::string& stage, const Settings& s);
/// A field method's FieldMethod::fieldKey: "method:" + its "fields" stage key ("" when its row
/// has no such stage: then its fields are not cached).
std::string fieldStageKey(const std::string& method, const Settings& s);

}  // namespace gs
