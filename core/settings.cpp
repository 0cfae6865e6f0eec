#include "settings.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

namespace gs {

Result<double> parseNumber(const std::string& name, const std::string& text, double lo, double hi) {
    double x = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(x))
        return makeError(name + ": '" + text + "' is not a number.");
    if (x < lo || x > hi) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s: %s is out of range [%g, %g].", name.c_str(), text.c_str(), lo, hi);
        return makeError(buf);
    }
    return x;
}

Result<int> parseInteger(const std::string& name, const std::string& text, int lo, int hi) {
    auto x = parseNumber(name, text, lo, hi);
    if (!x.ok()) return makeError(x.error());
    if (x.value() != std::floor(x.value())) return makeError(name + ": '" + text + "' is not a whole number.");
    return static_cast<int>(x.value());
}

namespace {

std::string fmt(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

bool isNumberText(const std::string& t) {
    double x = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
    return !t.empty() && ec == std::errc() && ptr == t.data() + t.size();
}

}  // namespace

// [SECTION] ParamSpec: values from text and back

Result<double> ParamSpec::parse(const std::string& text) const {
    if (kind == ParamKind::Choice) {
        for (std::size_t i = 0; i < choices.size(); ++i)
            if (choices[i] == text) return static_cast<double>(i);
        return makeError(key + ": '" + text + "' is not one of " + rangeText() + ".");
    }
    if (orAuto && text == "auto") return 0.0;
    bool whole = kind == ParamKind::Integer;
    Result<double> x = whole ? [&]() -> Result<double> {
        auto i = parseInteger(key, text, static_cast<int>(lo), static_cast<int>(hi));
        if (!i.ok()) return makeError(i.error());
        return static_cast<double>(i.value());
    }()
                             : parseNumber(key, text, lo, hi);
    if (!x.ok() && orAuto) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s: '%s' must be a %s in [%g, %g] or auto.", key.c_str(), text.c_str(),
                      whole ? "whole number" : "number", lo, hi);
        return makeError(buf);
    }
    return x;
}

Result<void> ParamSpec::set(Settings& s, const std::string& text) const {
    auto v = parse(text);
    if (!v.ok()) return makeError(v.error());
    write(s, v.value());
    return {};
}

std::string ParamSpec::format(double value) const {
    if (kind == ParamKind::Choice) {
        auto i = static_cast<std::size_t>(value);
        return i < choices.size() ? choices[i] : "?";
    }
    if (isAuto(value)) return "auto";
    return kind == ParamKind::Integer ? std::to_string(static_cast<long>(std::lround(value))) : fmt(value);
}

std::string ParamSpec::rangeText() const {
    std::string r;
    if (kind == ParamKind::Choice) {
        for (std::size_t i = 0; i < choices.size(); ++i) r += (i ? "|" : "") + choices[i];
        return r;
    }
    r = kind == ParamKind::Integer ? std::to_string(static_cast<long>(lo)) + "–" + std::to_string(static_cast<long>(hi))
                                   : fmt(lo) + "–" + fmt(hi);
    return orAuto ? r + "|auto" : r;
}

std::string ParamSpec::kindName() const {
    if (kind == ParamKind::Choice) return "choice";
    std::string base = kind == ParamKind::Integer ? "integer" : "number";
    return orAuto ? base + "-or-auto" : base;
}

bool ParamSpec::jsonNumber() const {
    if (kind != ParamKind::Choice) return !orAuto;
    for (const auto& c : choices)
        if (!isNumberText(c)) return false;
    return !choices.empty();
}

// [SECTION] The registry: one row per key

namespace {

// The field `member` of the group `group` of Settings (e.g. &Settings::sdf, &SdfSettings::res).
template <class G, class T>
struct Field {
    G Settings::*group;
    T G::*member;
    T& operator()(Settings& s) const { return s.*group.*member; }
    const T& operator()(const Settings& s) const { return s.*group.*member; }
};

template <class G, class T>
ParamSpec numeric(ParamKind kind, bool orAuto, std::string key, std::string unit, double lo, double hi,
                  std::string meaning, G Settings::*group, T G::*member) {
    ParamSpec p;
    p.key = std::move(key);
    p.kind = kind;
    p.lo = lo;
    p.hi = hi;
    p.orAuto = orAuto;
    p.unit = std::move(unit);
    p.meaning = std::move(meaning);
    Field<G, T> f{group, member};
    p.read = [f](const Settings& s) { return static_cast<double>(f(s)); };
    p.write = [f](Settings& s, double v) { f(s) = static_cast<T>(v); };
    return p;
}

template <class G>
ParamSpec number(std::string key, std::string unit, double lo, double hi, std::string meaning,
                 G Settings::*group, double G::*member) {
    return numeric(ParamKind::Number, false, key, unit, lo, hi, meaning, group, member);
}
template <class G>
ParamSpec integer(std::string key, std::string unit, int lo, int hi, std::string meaning,
                  G Settings::*group, int G::*member) {
    return numeric(ParamKind::Integer, false, key, unit, lo, hi, meaning, group, member);
}
template <class G>
ParamSpec numberOrAuto(std::string key, std::string unit, double lo, double hi, std::string meaning,
                       G Settings::*group, double G::*member) {
    return numeric(ParamKind::Number, true, key, unit, lo, hi, meaning, group, member);
}
template <class G>
ParamSpec integerOrAuto(std::string key, std::string unit, int lo, int hi, std::string meaning,
                        G Settings::*group, int G::*member) {
    return numeric(ParamKind::Integer, true, key, unit, lo, hi, meaning, group, member);
}

// An enumeration: the i-th name stands for the i-th value of the field (an enum, a bool, a count).
template <class G, class T>
ParamSpec choice(std::string key, std::vector<std::pair<std::string, T>> names, std::string meaning,
                 G Settings::*group, T G::*member) {
    ParamSpec p;
    p.key = std::move(key);
    p.kind = ParamKind::Choice;
    for (const auto& n : names) p.choices.push_back(n.first);
    p.meaning = std::move(meaning);
    Field<G, T> f{group, member};
    std::vector<T> values;
    for (const auto& n : names) values.push_back(n.second);
    p.read = [f, values](const Settings& s) {
        for (std::size_t i = 0; i < values.size(); ++i)
            if (values[i] == f(s)) return static_cast<double>(i);
        return 0.0;
    };
    p.write = [f, values](Settings& s, double i) { f(s) = values[static_cast<std::size_t>(i)]; };
    return p;
}

const std::vector<std::pair<std::string, bool>> kOffOn = {{"off", false}, {"on", true}};
const std::vector<std::pair<std::string, SlugAa>> kSlugAa = {
    {"avg", SlugAa::Avg}, {"ss", SlugAa::Ss}, {"wa", SlugAa::Wa}, {"exact", SlugAa::Exact}};
const std::vector<std::pair<std::string, int>> kBits = {{"8", 8}, {"16", 16}};
const std::vector<std::pair<std::string, FieldFilter>> kFilter = {{"gather", FieldFilter::Gather},
                                                                  {"hardware", FieldFilter::Hardware}};
const char* kFilterMeaning = "who filters: the shader in float from textureGather, or the texture unit in one fetch";

std::vector<ParamSpec> buildRegistry() {
    using S = Settings;
    // One row per key: key, unit, range or choices, meaning, field. Which methods read a key is
    // the method table's (method_table.cpp).
    std::vector<ParamSpec> r;
    // font
    r.push_back(numberOrAuto("font.cubic_tolerance_em", "em", 1e-6, 0.1,
                             "max deviation when splitting cubics into quadratics; auto = 5e-4, and for Slug's "
                             "exact coverage 1e-4 (16-bit curves) or 5e-5 (32-bit)",
                             &S::font, &FontSettings::cubicToleranceEm));
    // atlas
    r.push_back(numberOrAuto("atlas.px", "px/em", 4, 1024, "raster size; auto = the display size (a glyph cache)",
                             &S::atlas, &AtlasSettings::px));
    r.push_back(choice("atlas.source",
                       std::vector<std::pair<std::string, AtlasSource>>{{"reference", AtlasSource::Reference},
                                                                        {"freetype", AtlasSource::FreeType},
                                                                        {"freetype-hinted", AtlasSource::FreeTypeHinted}},
                       "who rasterizes the atlas: our exact reference, FreeType unhinted or hinted", &S::atlas,
                       &AtlasSettings::source));
    r.push_back(choice("atlas.mipmaps", kOffOn, "mipmapped minification", &S::atlas, &AtlasSettings::mipmaps));
    // sdf
    r.push_back(integer("sdf.res", "samples/em", 4, 1024, "SDF samples per em", &S::sdf, &SdfSettings::res));
    r.push_back(number("sdf.spread", "texels", 0.5, 64, "distance clamp (thesis 3.3 spread)", &S::sdf,
                       &SdfSettings::spreadTexels));
    r.push_back(choice("sdf.step", std::vector<std::pair<std::string, bool>>{{"linear", false}, {"smooth", true}},
                       "step function (thesis 3.3, Fig. 3.2)", &S::sdf, &SdfSettings::smoothStep));
    r.push_back(choice("sdf.bits", kBits, "bits a distance: 8 (R8, thesis 3.3) or 16 (R16)", &S::sdf, &SdfSettings::bits));
    // msdf
    r.push_back(integer("msdf.res", "samples/em", 4, 1024, "MSDF samples per em", &S::msdf, &MsdfSettings::res));
    r.push_back(number("msdf.spread", "texels", 0.5, 64, "MSDF distance clamp", &S::msdf, &MsdfSettings::spreadTexels));
    r.push_back(number("msdf.angle", "degrees", 0, 180,
                       "corner threshold, the convention of hybrid.theta_max (msdfgen's 3 rad)", &S::msdf,
                       &MsdfSettings::angleDeg));
    r.push_back(choice("msdf.correction", kOffOn, "error correction of channel clashes", &S::msdf,
                       &MsdfSettings::correction));
    r.push_back(choice("msdf.mode", std::vector<std::pair<std::string, bool>>{{"msdf", false}, {"mtsdf", true}},
                       "mtsdf: true distance in alpha", &S::msdf, &MsdfSettings::mtsdf));
    r.push_back(choice("msdf.bits", kBits, "bits a channel: 8 (RGBA8) or 16 (RGBA16)", &S::msdf, &MsdfSettings::bits));
    r.push_back(choice("msdf.filter", kFilter, kFilterMeaning, &S::msdf, &MsdfSettings::filter));
    // mtsdf (ours); it reads msdf.angle and msdf.correction too
    r.push_back(integer("mtsdf.res", "samples/em", 4, 1024, "MTSDF samples per em", &S::mtsdf, &MtsdfSettings::res));
    r.push_back(number("mtsdf.spread", "texels", 0.5, 64, "MTSDF distance clamp", &S::mtsdf,
                       &MtsdfSettings::spreadTexels));
    r.push_back(choice("mtsdf.bits", kBits, "bits a channel: 8 (RGBA8) or 16 (RGBA16)", &S::mtsdf, &MtsdfSettings::bits));
    r.push_back(choice("mtsdf.filter", kFilter, kFilterMeaning, &S::mtsdf, &MtsdfSettings::filter));
    r.push_back(choice("mtsdf.step",
                       std::vector<std::pair<std::string, FieldStep>>{
                           {"linear", FieldStep::Linear}, {"smooth", FieldStep::Smooth}, {"box", FieldStep::Box}},
                       "coverage from distance: step over a pixel, or the pixel square's area inside the edge",
                       &S::mtsdf, &MtsdfSettings::step));
    r.push_back(number("mtsdf.footprint_from", "texels/px", 0, 64,
                       "texels per pixel from which a pixel takes 2 × 2 samples (mtsdf.step=box); 0: never", &S::mtsdf,
                       &MtsdfSettings::footprintFromTexels));
    r.push_back(number("mtsdf.blend_from", "texels/px", 0, 16,
                       "texels per pixel where the true distance (alpha) starts to take over from the median",
                       &S::mtsdf, &MtsdfSettings::blendFromTexels));
    r.push_back(number("mtsdf.blend_width", "texels/px", 0, 16, "texels per pixel over which it takes over (0: a switch)",
                       &S::mtsdf, &MtsdfSettings::blendWidthTexels));
    // slug
    r.push_back(integerOrAuto("slug.hbands", "", 1, 32, "horizontal bands per glyph", &S::slug, &SlugSettings::hbands));
    r.push_back(integerOrAuto("slug.vbands", "", 1, 32, "vertical bands per glyph", &S::slug, &SlugSettings::vbands));
    r.push_back(choice("slug.aa", kSlugAa, "anti-aliasing (thesis 4.2.1; exact: the pixel's area, ours)", &S::slug,
                       &SlugSettings::aa));
    r.push_back(number("slug.ss_min_px", "px/em", 1, 1000, "smallest size drawn; ss and exact bands widen by half its pixel",
                       &S::slug, &SlugSettings::ssMinPx));
    r.push_back(choice("slug.precision", std::vector<std::pair<std::string, int>>{{"16", 16}, {"32", 32}},
                       "curve texture float bits", &S::slug, &SlugSettings::precision));
    r.push_back(choice("slug.fill", std::vector<std::pair<std::string, bool>>{{"nonzero", false}, {"evenodd", true}},
                       "fill rule", &S::slug, &SlugSettings::evenOdd));
    // hybrid
    r.push_back(integer("hybrid.sdf_res", "samples/em", 4, 1024, "the hybrids' SDF (thesis 5: 64)", &S::hybrid,
                        &HybridSettings::sdfRes));
    r.push_back(choice("hybrid.slug_aa", kSlugAa, "the hybrids' Slug AA (thesis 5: WA)", &S::hybrid,
                       &HybridSettings::slugAa));
    r.push_back(number("hybrid.theta_max", "degrees", 0, 180,
                       "a joint is a corner when its angle is below this (eq. 5.1); smooth = 180", &S::hybrid,
                       &HybridSettings::thetaMaxDeg));
    r.push_back(number("hybrid.side_texels", "texels", 0.25, 16, "stencil: side of a corner triangle (5.2)", &S::hybrid,
                       &HybridSettings::sideTexels));
    r.push_back(number("hybrid.corner_square_texels", "texels", 0.25, 32,
                       "tiles: side of the square centred on a corner (5.3)", &S::hybrid,
                       &HybridSettings::cornerSquareTexels));
    r.push_back(number("hybrid.min_tile_px", "px", 0.5, 64, "tiles: smallest tile at the intended size", &S::hybrid,
                       &HybridSettings::minTilePx));
    r.push_back(number("hybrid.corner_radius_texels", "texels", 0.25, 16, "combined: Slug within this of a corner",
                       &S::hybrid, &HybridSettings::cornerRadiusTexels));
    r.push_back(number("hybrid.max_error", "grey levels", 0.1, 128, "error: texels above this go to Slug", &S::hybrid,
                       &HybridSettings::maxErrorGrey));
    // The defaults are the structs' own, read once.
    const Settings defaults;
    for (auto& p : r) p.defaultValue = p.get(defaults);
    return r;
}

}  // namespace

// [SECTION] Lookup

const std::vector<ParamSpec>& paramRegistry() {
    static const std::vector<ParamSpec> r = buildRegistry();
    return r;
}

const ParamSpec* findParam(const std::string& key) {
    for (const auto& p : paramRegistry())
        if (p.key == key) return &p;
    return nullptr;
}

MsdfSettings mtsdfGeneratorSettings(const Settings& s) {
    MsdfSettings m = s.msdf;
    m.res = s.mtsdf.res;
    m.spreadTexels = s.mtsdf.spreadTexels;
    m.bits = s.mtsdf.bits;
    m.filter = s.mtsdf.filter;
    m.mtsdf = true;
    return m;
}

std::string toString(SlugAa aa) {
    for (const auto& [name, value] : kSlugAa)
        if (value == aa) return name;
    return "?";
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
