#include "method_table.h"

#include <algorithm>

namespace gs {

namespace {

std::string res(int r) { return " (" + std::to_string(r) + " × " + std::to_string(r) + ")"; }

std::string slugLabel(SlugAa aa) {
    return aa == SlugAa::Avg ? "Slug" : aa == SlugAa::Ss ? "Slug + SS" : aa == SlugAa::Wa ? "Slug + WA" : "Slug + exact";
}

// One row per method: id, thesis, description, family, the keys it reads, its corner threshold,
// its debug views, its field views, its label.
std::vector<MethodInfo> builtInMethods() {
    using F = MethodFamily;
    using D = DebugView;
    return {
        {"atlas", "1.4.1", "pre-rasterized coverage bitmaps in an atlas, bilinear", F::Atlas,
         {"atlas.px", "atlas.source", "atlas.mipmaps"}, "hybrid.theta_max", {}, FieldViews::None,
         [](const Settings&) { return std::string("Pre-rasterized"); }},
        {"sdf", "3, 3.3", "single-channel signed distance field atlas", F::DistanceField,
         {"sdf.res", "sdf.spread", "sdf.step", "sdf.bits"}, "hybrid.theta_max", {}, FieldViews::Field,
         [](const Settings& s) { return "SDF" + res(s.sdf.res); }},
        {"msdf", "3.2", "multi-channel SDF (Chlumsky): edge colouring + median, overlap-safe, error-corrected",
         F::DistanceField,
         {"sdf.step", "msdf.res", "msdf.spread", "msdf.angle", "msdf.correction", "msdf.mode", "msdf.bits", "msdf.filter"},
         "msdf.angle", {}, FieldViews::Field,
         [](const Settings& s) { return (s.msdf.mtsdf ? "MSDF + true distance" : "MSDF") + res(s.msdf.res); }},
        {"mtsdf", "3.2, 9.1 (ours)",
         "MSDF + true distance in alpha, 16-bit, one filtered fetch: median magnified, distance minified", F::DistanceField,
         {"msdf.angle", "msdf.correction", "mtsdf.res", "mtsdf.spread", "mtsdf.bits", "mtsdf.filter", "mtsdf.step",
          "mtsdf.footprint_from", "mtsdf.blend_from", "mtsdf.blend_width"},
         "msdf.angle", {}, FieldViews::Field, [](const Settings& s) { return "MTSDF" + res(s.mtsdf.res); }},
        {"slug", "4", "winding number from quadratic curves in the pixel shader, banded", F::Slug,
         {"slug.hbands", "slug.vbands", "slug.aa", "slug.ss_min_px", "slug.precision", "slug.fill"}, "hybrid.theta_max",
         {D::Cost, D::Bands}, FieldViews::None, [](const Settings& s) { return slugLabel(s.slug.aa); }},
        {"hybrid-stencil", "5.2", "Slug in corner triangles marked in the stencil buffer, SDF elsewhere", F::Hybrid,
         {"sdf.step", "hybrid.sdf_res", "hybrid.slug_aa", "hybrid.theta_max", "hybrid.side_texels"}, "hybrid.theta_max",
         {D::Regions}, FieldViews::Field, [](const Settings&) { return std::string("Stencil"); }},
        {"hybrid-tiles", "5.3", "glyph cut into tiles, corner tiles drawn with Slug, merged by largest rectangle",
         F::Hybrid,
         {"sdf.step", "hybrid.sdf_res", "hybrid.slug_aa", "hybrid.theta_max", "hybrid.corner_square_texels",
          "hybrid.min_tile_px"},
         "hybrid.theta_max", {D::Regions}, FieldViews::Field, [](const Settings&) { return std::string("Tiling"); }},
        {"hybrid-combined", "5.4", "one quad; a second field (distance to corners) picks SDF or Slug per pixel",
         F::Hybrid,
         {"sdf.step", "hybrid.sdf_res", "hybrid.slug_aa", "hybrid.theta_max", "hybrid.corner_radius_texels"},
         "hybrid.theta_max", {D::Regions}, FieldViews::FieldAndSelector,
         [](const Settings&) { return std::string("Combined shading"); }},
        // hybrid-error's regions come from measured error, not corners: no hybrid.theta_max.
        {"hybrid-error", "9.2 (ours)", "as combined, but the Slug region comes from measured SDF error", F::Hybrid,
         {"sdf.step", "hybrid.sdf_res", "hybrid.slug_aa", "hybrid.max_error"}, "hybrid.theta_max", {D::Regions},
         FieldViews::FieldAndSelector, [](const Settings&) { return std::string("Error-driven hybrid"); }},
    };
}

std::vector<MethodInfo>& table() {
    static std::vector<MethodInfo> t = builtInMethods();
    return t;
}

}  // namespace

std::string familyName(MethodFamily f) {
    switch (f) {
        case MethodFamily::Atlas: return "atlas";
        case MethodFamily::DistanceField: return "distance-field";
        case MethodFamily::Slug: return "slug";
        case MethodFamily::Hybrid: return "hybrid";
    }
    return "?";
}

std::string debugViewName(DebugView v) {
    switch (v) {
        case DebugView::None: return "none";
        case DebugView::Regions: return "regions";
        case DebugView::Cost: return "cost";
        case DebugView::Bands: return "bands";
    }
    return "none";
}

std::string fieldViewsName(FieldViews v) {
    switch (v) {
        case FieldViews::None: return "none";
        case FieldViews::Field: return "field";
        case FieldViews::FieldAndSelector: return "field-and-selector";
    }
    return "none";
}

bool MethodInfo::hasDebugView(DebugView v) const {
    return v == DebugView::None || std::find(debugViews.begin(), debugViews.end(), v) != debugViews.end();
}

const std::vector<MethodInfo>& methodList() { return table(); }

const MethodInfo* findMethod(const std::string& id) {
    for (const auto& m : table())
        if (m.id == id) return &m;
    return nullptr;
}

bool isMethod(const std::string& id) { return findMethod(id) != nullptr; }

const std::vector<std::string>& everyMethodParams() {
    static const std::vector<std::string> keys = {"font.cubic_tolerance_em"};
    return keys;
}

std::vector<std::string> paramsOf(const std::string& method) {
    const MethodInfo* m = findMethod(method);
    auto listed = [&](const std::string& key) {
        const auto& every = everyMethodParams();
        return std::find(every.begin(), every.end(), key) != every.end() ||
               (m && std::find(m->params.begin(), m->params.end(), key) != m->params.end());
    };
    std::vector<std::string> keys;
    for (const auto& p : paramRegistry())
        if (listed(p.key)) keys.push_back(p.key);
    return keys;
}

std::vector<std::string> usersOf(const std::string& key) {
    std::vector<std::string> users;
    const auto& every = everyMethodParams();
    if (std::find(every.begin(), every.end(), key) != every.end()) return users;
    for (const auto& m : table())
        if (std::find(m.params.begin(), m.params.end(), key) != m.params.end()) users.push_back(m.id);
    return users;
}

std::string methodLabel(const std::string& method, const Settings& s) {
    const MethodInfo* m = findMethod(method);
    return m && m->label ? m->label(s) : method;
}

ScopedMethodRow::ScopedMethodRow(MethodInfo row) : id_(row.id) { table().push_back(std::move(row)); }

ScopedMethodRow::~ScopedMethodRow() {
    auto& t = table();
    t.erase(std::remove_if(t.begin(), t.end(), [&](const MethodInfo& m) { return m.id == id_; }), t.end());
}

}  // namespace gs
