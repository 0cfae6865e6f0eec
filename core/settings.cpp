#include "settings.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace gs {

namespace {

const std::vector<std::string> kSdfUsers = {"sdf"};
const std::vector<std::string> kHybrids = {"hybrid-stencil", "hybrid-tiles", "hybrid-combined", "hybrid-error"};

Result<double> parseNumber(const std::string& key, const std::string& v, double lo, double hi) {
    double x = 0;
    auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    if (ec != std::errc() || ptr != v.data() + v.size() || !std::isfinite(x))
        return makeError(key + ": '" + v + "' is not a number.");
    if (x < lo || x > hi) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s: %s is out of range [%g, %g].", key.c_str(), v.c_str(), lo, hi);
        return makeError(buf);
    }
    return x;
}

Result<int> parseInt(const std::string& key, const std::string& v, int lo, int hi) {
    auto x = parseNumber(key, v, lo, hi);
    if (!x.ok()) return makeError(x.error());
    if (x.value() != std::floor(x.value())) return makeError(key + ": '" + v + "' is not a whole number.");
    return static_cast<int>(x.value());
}

std::string fmt(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

ParamSpec real(std::string key, std::string def, std::string units, double lo, double hi, std::string meaning,
               std::vector<std::string> methods, double& (*field)(Settings&)) {
    ParamSpec p;
    p.key = key;
    p.defaultValue = def;
    p.units = units;
    p.range = fmt(lo) + "–" + fmt(hi);
    p.meaning = meaning;
    p.methods = methods;
    p.set = [key, lo, hi, field](Settings& s, const std::string& v) -> Result<void> {
        auto x = parseNumber(key, v, lo, hi);
        if (!x.ok()) return makeError(x.error());
        field(s) = x.value();
        return {};
    };
    p.get = [field](const Settings& s) { return fmt(field(const_cast<Settings&>(s))); };
    return p;
}

ParamSpec integer(std::string key, std::string def, std::string units, int lo, int hi, std::string meaning,
                  std::vector<std::string> methods, int& (*field)(Settings&)) {
    ParamSpec p;
    p.key = key;
    p.defaultValue = def;
    p.units = units;
    p.range = std::to_string(lo) + "–" + std::to_string(hi);
    p.meaning = meaning;
    p.methods = methods;
    p.set = [key, lo, hi, field](Settings& s, const std::string& v) -> Result<void> {
        auto x = parseInt(key, v, lo, hi);
        if (!x.ok()) return makeError(x.error());
        field(s) = x.value();
        return {};
    };
    p.get = [field](const Settings& s) { return std::to_string(field(const_cast<Settings&>(s))); };
    return p;
}

// An enumeration: names[i] ↔ value i of the field read and written through get/set lambdas.
ParamSpec choice(std::string key, std::string def, std::vector<std::string> names, std::string meaning,
                 std::vector<std::string> methods, std::function<int(const Settings&)> get,
                 std::function<void(Settings&, int)> set) {
    ParamSpec p;
    p.key = key;
    p.defaultValue = def;
    p.numeric = false;
    std::string range;
    for (std::size_t i = 0; i < names.size(); ++i) range += (i ? "|" : "") + names[i];
    p.range = range;
    p.meaning = meaning;
    p.methods = methods;
    p.set = [key, names, range, set](Settings& s, const std::string& v) -> Result<void> {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == v) {
                set(s, static_cast<int>(i));
                return {};
            }
        return makeError(key + ": '" + v + "' is not one of " + range + ".");
    };
    p.get = [names, get](const Settings& s) { return names[get(s)]; };
    return p;
}

// A band count: 1–32 or "auto" (stored as 0).
ParamSpec bandCount(std::string key, std::string meaning, int& (*field)(Settings&)) {
    ParamSpec p;
    p.key = key;
    p.defaultValue = "16";
    p.range = "1–32|auto";
    p.meaning = meaning;
    p.methods = {"slug"};
    p.numeric = false;
    p.set = [key, field](Settings& s, const std::string& v) -> Result<void> {
        if (v == "auto") {
            field(s) = 0;
            return {};
        }
        auto x = parseInt(key, v, 1, 32);
        if (!x.ok()) return makeError(key + ": '" + v + "' must be a whole number in [1, 32] or auto.");
        field(s) = x.value();
        return {};
    };
    p.get = [field](const Settings& s) {
        int n = field(const_cast<Settings&>(s));
        return n == 0 ? std::string("auto") : std::to_string(n);
    };
    return p;
}

std::vector<ParamSpec> buildRegistry() {
    std::vector<ParamSpec> r;
    r.push_back(real("font.cubic_tolerance_em", "0.001", "em", 1e-6, 0.1,
                     "max deviation when splitting cubics into quadratics", {},
                     [](Settings& s) -> double& { return s.font.cubicToleranceEm; }));
    {
        ParamSpec p;
        p.key = "atlas.px";
        p.defaultValue = "auto";
        p.units = "px/em";
        p.range = "4–1024|auto";
        p.meaning = "raster size; auto = the display size (a glyph cache)";
        p.methods = {"atlas"};
        p.numeric = false;
        p.set = [](Settings& s, const std::string& v) -> Result<void> {
            if (v == "auto") {
                s.atlas.px = 0;
                return {};
            }
            auto x = parseNumber("atlas.px", v, 4, 1024);
            if (!x.ok()) return makeError("atlas.px: '" + v + "' must be a number in [4, 1024] or auto.");
            s.atlas.px = x.value();
            return {};
        };
        p.get = [](const Settings& s) { return s.atlas.px == 0 ? std::string("auto") : fmt(s.atlas.px); };
        r.push_back(p);
    }
    r.push_back(choice("atlas.source", "reference", {"reference", "freetype", "freetype-hinted"},
                       "who rasterizes the atlas: our exact reference, FreeType unhinted or hinted", {"atlas"},
                       [](const Settings& s) { return static_cast<int>(s.atlas.source); },
                       [](Settings& s, int v) { s.atlas.source = static_cast<AtlasSource>(v); }));
    r.push_back(choice("atlas.mipmaps", "off", {"off", "on"}, "mipmapped minification", {"atlas"},
                       [](const Settings& s) { return s.atlas.mipmaps ? 1 : 0; },
                       [](Settings& s, int v) { s.atlas.mipmaps = v == 1; }));
    r.push_back(integer("sdf.res", "64", "samples/em", 4, 1024, "SDF samples per em", kSdfUsers,
                        [](Settings& s) -> int& { return s.sdf.res; }));
    r.push_back(real("sdf.spread", "4", "texels", 0.5, 64, "distance clamp (thesis 3.3 spread)", kSdfUsers,
                     [](Settings& s) -> double& { return s.sdf.spreadTexels; }));
    r.push_back(choice("sdf.step", "linear", {"linear", "smooth"}, "step function (thesis 3.3, Fig. 3.2)",
                       {"sdf", "msdf", "hybrid-stencil", "hybrid-tiles", "hybrid-combined", "hybrid-error"},
                       [](const Settings& s) { return s.sdf.smoothStep ? 1 : 0; },
                       [](Settings& s, int v) { s.sdf.smoothStep = v == 1; }));
    r.push_back(integer("msdf.res", "64", "samples/em", 4, 1024, "MSDF samples per em", {"msdf"},
                        [](Settings& s) -> int& { return s.msdf.res; }));
    r.push_back(real("msdf.spread", "4", "texels", 0.5, 64, "MSDF distance clamp", {"msdf"},
                     [](Settings& s) -> double& { return s.msdf.spreadTexels; }));
    r.push_back(real("msdf.angle", "171.9", "degrees", 0, 180,
                     "corner threshold, the convention of hybrid.theta_max (msdfgen's 3 rad)", {"msdf"},
                     [](Settings& s) -> double& { return s.msdf.angleDeg; }));
    r.push_back(choice("msdf.correction", "on", {"off", "on"}, "error correction of channel clashes", {"msdf"},
                       [](const Settings& s) { return s.msdf.correction ? 1 : 0; },
                       [](Settings& s, int v) { s.msdf.correction = v == 1; }));
    r.push_back(choice("msdf.mode", "msdf", {"msdf", "mtsdf"}, "mtsdf: true distance in alpha", {"msdf"},
                       [](const Settings& s) { return s.msdf.mtsdf ? 1 : 0; },
                       [](Settings& s, int v) { s.msdf.mtsdf = v == 1; }));
    r.push_back(bandCount("slug.hbands", "horizontal bands per glyph", [](Settings& s) -> int& { return s.slug.hbands; }));
    r.push_back(bandCount("slug.vbands", "vertical bands per glyph", [](Settings& s) -> int& { return s.slug.vbands; }));
    r.push_back(choice("slug.aa", "avg", {"avg", "ss", "wa", "exact"}, "anti-aliasing (thesis 4.2.1; exact: the pixel's area, ours)", {"slug"},
                       [](const Settings& s) { return static_cast<int>(s.slug.aa); },
                       [](Settings& s, int v) { s.slug.aa = static_cast<SlugAa>(v); }));
    r.push_back(real("slug.ss_min_px", "12", "px/em", 1, 1000, "smallest size drawn; ss and exact bands widen by half its pixel",
                     {"slug"}, [](Settings& s) -> double& { return s.slug.ssMinPx; }));
    r.push_back(choice("slug.precision", "16", {"16", "32"}, "curve texture float bits", {"slug"},
                       [](const Settings& s) { return s.slug.precision == 32 ? 1 : 0; },
                       [](Settings& s, int v) { s.slug.precision = v == 1 ? 32 : 16; }));
    r.back().numeric = true;
    r.push_back(choice("slug.fill", "nonzero", {"nonzero", "evenodd"}, "fill rule", {"slug"},
                       [](const Settings& s) { return s.slug.evenOdd ? 1 : 0; },
                       [](Settings& s, int v) { s.slug.evenOdd = v == 1; }));
    r.push_back(integer("hybrid.sdf_res", "64", "samples/em", 4, 1024, "the hybrids' SDF (thesis 5: 64)", kHybrids,
                        [](Settings& s) -> int& { return s.hybrid.sdfRes; }));
    r.push_back(choice("hybrid.slug_aa", "wa", {"avg", "ss", "wa", "exact"}, "the hybrids' Slug AA (thesis 5: WA)", kHybrids,
                       [](const Settings& s) { return static_cast<int>(s.hybrid.slugAa); },
                       [](Settings& s, int v) { s.hybrid.slugAa = static_cast<SlugAa>(v); }));
    r.push_back(real("hybrid.theta_max", "170", "degrees", 0, 180,
                     "a joint is a corner when its angle is below this (eq. 5.1); smooth = 180",
                     {"hybrid-stencil", "hybrid-tiles", "hybrid-combined"},  // hybrid-error's regions come from measured error
                     [](Settings& s) -> double& { return s.hybrid.thetaMaxDeg; }));
    r.push_back(real("hybrid.side_texels", "2", "texels", 0.25, 16, "stencil: side of a corner triangle (5.2)",
                     {"hybrid-stencil"}, [](Settings& s) -> double& { return s.hybrid.sideTexels; }));
    r.push_back(real("hybrid.corner_square_texels", "4", "texels", 0.25, 32,
                     "tiles: side of the square centred on a corner (5.3)", {"hybrid-tiles"},
                     [](Settings& s) -> double& { return s.hybrid.cornerSquareTexels; }));
    r.push_back(real("hybrid.min_tile_px", "2", "px", 0.5, 64, "tiles: smallest tile at the intended size",
                     {"hybrid-tiles"}, [](Settings& s) -> double& { return s.hybrid.minTilePx; }));
    r.push_back(real("hybrid.corner_radius_texels", "2", "texels", 0.25, 16, "combined: Slug within this of a corner",
                     {"hybrid-combined"}, [](Settings& s) -> double& { return s.hybrid.cornerRadiusTexels; }));
    r.push_back(real("hybrid.max_error", "2", "grey levels", 0.1, 128, "error: texels above this go to Slug",
                     {"hybrid-error"}, [](Settings& s) -> double& { return s.hybrid.maxErrorGrey; }));
    return r;
}

}  // namespace

const std::vector<MethodInfo>& methodList() {
    static const std::vector<MethodInfo> m = {
        {"atlas", "1.4.1", "pre-rasterized coverage bitmaps in an atlas, bilinear"},
        {"sdf", "3, 3.3", "single-channel signed distance field atlas"},
        {"msdf", "3.2", "multi-channel SDF (Chlumsky): edge colouring + median, overlap-safe, error-corrected"},
        {"slug", "4", "winding number from quadratic curves in the pixel shader, banded"},
        {"hybrid-stencil", "5.2", "Slug in corner triangles marked in the stencil buffer, SDF elsewhere"},
        {"hybrid-tiles", "5.3", "glyph cut into tiles, corner tiles drawn with Slug, merged by largest rectangle"},
        {"hybrid-combined", "5.4", "one quad; a second field (distance to corners) picks SDF or Slug per pixel"},
        {"hybrid-error", "9.2 (ours)", "as combined, but the Slug region comes from measured SDF error"},
    };
    return m;
}

bool isMethod(const std::string& id) {
    for (const auto& m : methodList())
        if (m.id == id) return true;
    return false;
}

const std::vector<ParamSpec>& paramRegistry() {
    static const std::vector<ParamSpec> r = buildRegistry();
    return r;
}

const ParamSpec* findParam(const std::string& key) {
    for (const auto& p : paramRegistry())
        if (p.key == key) return &p;
    return nullptr;
}

std::vector<std::string> paramsOf(const std::string& method) {
    std::vector<std::string> keys;
    for (const auto& p : paramRegistry()) {
        bool uses = p.methods.empty();
        for (const auto& m : p.methods) uses = uses || m == method;
        if (uses) keys.push_back(p.key);
    }
    return keys;
}

std::string toString(SlugAa aa) {
    return aa == SlugAa::Avg ? "avg" : aa == SlugAa::Ss ? "ss" : aa == SlugAa::Wa ? "wa" : "exact";
}

std::string methodLabel(const std::string& method, const Settings& s) {
    auto res = [](int r) { return " (" + std::to_string(r) + " × " + std::to_string(r) + ")"; };
    if (method == "atlas") return "Pre-rasterized";
    if (method == "sdf") return "SDF" + res(s.sdf.res);
    if (method == "msdf") return (s.msdf.mtsdf ? "MTSDF" : "MSDF") + res(s.msdf.res);
    if (method == "slug")
        return s.slug.aa == SlugAa::Avg  ? "Slug"
               : s.slug.aa == SlugAa::Ss ? "Slug + SS"
               : s.slug.aa == SlugAa::Wa ? "Slug + WA"
                                         : "Slug + exact";
    if (method == "hybrid-stencil") return "Stencil";
    if (method == "hybrid-tiles") return "Tiling";
    if (method == "hybrid-combined") return "Combined shading";
    if (method == "hybrid-error") return "Error-driven hybrid";
    return method;
}

Result<void> applySetting(Settings& s, const std::string& assignment) {
    auto eq = assignment.find('=');
    if (eq == std::string::npos) return makeError("--set '" + assignment + "': expected key=value.");
    std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
    const ParamSpec* p = findParam(key);
    if (!p) return makeError("--set: unknown key '" + key + "' (glyphscope methods lists them).");
    return p->set(s, value);
}

}  // namespace gs
