// The method table: one row per rendering method — its id, label rule, thesis section, family,
// the parameters it reads, the corner threshold its corners overlay uses, and the debug and
// field views it has. The CLI, the inspector, the reports and the renderer factory's own
// table (core/gl/renderer_factory.cpp) read these rows; nothing else decides by method id.
// It builds and draws nothing.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "settings.h"

namespace gs {

enum class MethodFamily { Atlas, DistanceField, Slug, Hybrid };

/// Debug outputs a renderer may draw instead of its image (docs/cli.md `--overlay`).
enum class DebugView { None, Regions, Cost, Bands };

/// Which of a method's CPU-side fields the inspector can show texel by texel.
enum class FieldViews {
    None,
    Field,             // its distance field (SDF, MSDF, the hybrids' SDF)
    FieldAndSelector,  // and a selector channel (combined shading, hybrid-error)
};

struct MethodInfo {
    std::string id;                     // e.g. "hybrid-stencil"
    std::string thesis;                 // section
    std::string description;
    MethodFamily family = MethodFamily::DistanceField;
    std::vector<std::string> params;    // keys it reads besides the outline's (everyMethodParams)
    std::string cornerKey;              // the threshold the corners overlay uses for it
    std::vector<DebugView> debugViews;  // besides None
    FieldViews fieldViews = FieldViews::None;
    std::function<std::string(const Settings&)> label;  // as the thesis's tables write it

    bool hasDebugView(DebugView v) const;
};

std::string familyName(MethodFamily f);       // "atlas", "distance-field", "slug", "hybrid"
std::string debugViewName(DebugView v);        // "none", "regions", "cost", "bands"
std::string fieldViewsName(FieldViews v);      // "none", "field", "field-and-selector"

/// The methods of this build, in table order.
const std::vector<MethodInfo>& methodList();
/// The row of `id`, or null.
const MethodInfo* findMethod(const std::string& id);
bool isMethod(const std::string& id);

/// The method every `relative_to_atlas` figure divides by (with atlas.px = auto).
inline const char* baselineMethod() { return "atlas"; }

/// Keys every method reads (the outline's); `methods --json` lists no users for them.
const std::vector<std::string>& everyMethodParams();
/// Keys the method reads, in registry order.
std::vector<std::string> paramsOf(const std::string& method);
/// Methods that read `key`, table order; empty for the keys every method reads.
std::vector<std::string> usersOf(const std::string& key);

/// Table label as the thesis writes it: "SDF (64 × 64)", "Slug + WA", "Stencil", ...
std::string methodLabel(const std::string& method, const Settings& s);

/// Tests only: adds `row` to the table until the returned guard is destroyed (a dummy method
/// proves that a row is all the CLI, inspector and reports need). Not thread-safe.
class ScopedMethodRow {
public:
    explicit ScopedMethodRow(MethodInfo row);
    ~ScopedMethodRow();
    ScopedMethodRow(const ScopedMethodRow&) = delete;
    ScopedMethodRow& operator=(const ScopedMethodRow&) = delete;

private:
    std::string id_;
};

}  // namespace gs
