// Every tunable of every method as plain structs with in-class defaults, and the one
// registry that maps docs/cli.md's `--set key=value` keys onto them (units, ranges, users).
// It does not build anything; generators and renderers read these structs.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "result.h"

namespace gs {

enum class SlugAa { Avg, Ss, Wa, Exact };  // Exact: the area inside the pixel (shaders/slug_exact.glsl)
enum class AtlasSource { Reference, FreeType, FreeTypeHinted };

struct FontSettings {
    double cubicToleranceEm = 0.001;  // em, (0, 0.1]: max deviation when splitting cubics
};
struct AtlasSettings {
    double px = 0;                    // px per em, 4–1024; 0 = auto (rasterize at the display size)
    AtlasSource source = AtlasSource::Reference;
    bool mipmaps = false;             // mipmapped minification
};
struct SdfSettings {
    int res = 64;                     // samples per em, 4–1024
    double spreadTexels = 4;          // distance clamp, texels, 0.5–64
    bool smoothStep = false;          // false = linear step (thesis 3.3), true = smoothstep
};
struct MsdfSettings {
    int res = 64;                     // samples per em, 4–1024
    double spreadTexels = 4;          // texels, 0.5–64
    double angleDeg = 171.9;          // corner threshold, degrees, 0–180 (msdfgen's 3 rad)
    bool correction = true;           // error correction of channel clashes
    bool mtsdf = false;               // true distance in a fourth channel
};
struct SlugSettings {
    int hbands = 16, vbands = 16;     // 1–32; 0 = auto
    SlugAa aa = SlugAa::Avg;
    double ssMinPx = 12;              // smallest size drawn with ss (and exact's one-band walk), px per em, 1–1000
    int precision = 16;               // curve texture float bits, 16 or 32
    bool evenOdd = false;             // fill rule
};
struct HybridSettings {
    int sdfRes = 64;                  // the hybrids' SDF, samples per em, 4–1024
    SlugAa slugAa = SlugAa::Wa;       // the hybrids' Slug AA
    double thetaMaxDeg = 170;         // corner threshold, degrees, 0–180
    double sideTexels = 2;            // stencil triangle side, SDF texels, 0.25–16
    double cornerSquareTexels = 4;    // tiles: square side, SDF texels, 0.25–32
    double minTilePx = 2;             // tiles: smallest tile, px, 0.5–64
    double cornerRadiusTexels = 2;    // combined: Slug radius, SDF texels, 0.25–16
    double maxErrorGrey = 2;          // error: grey levels, 0.1–128
};

struct Settings {
    FontSettings font;
    AtlasSettings atlas;
    SdfSettings sdf;
    MsdfSettings msdf;
    SlugSettings slug;
    HybridSettings hybrid;
};

struct MethodInfo {
    std::string id;           // docs/cli.md id, e.g. "hybrid-stencil"
    std::string thesis;       // section
    std::string description;
};
/// The methods this build implements, in table order.
const std::vector<MethodInfo>& methodList();
bool isMethod(const std::string& id);

struct ParamSpec {
    std::string key;          // e.g. "sdf.res"
    std::string defaultValue; // as typed on the command line
    std::string units;        // "px/em", "texels", "degrees", "" for enums
    std::string range;        // human-readable, e.g. "4–1024" or "avg|ss|wa"
    std::string meaning;
    std::vector<std::string> methods;  // method ids that read it (empty: every method)
    bool numeric = true;      // JSON: number or string
    std::function<Result<void>(Settings&, const std::string&)> set;
    std::function<std::string(const Settings&)> get;
};
const std::vector<ParamSpec>& paramRegistry();
const ParamSpec* findParam(const std::string& key);

/// Keys the method reads, in registry order.
std::vector<std::string> paramsOf(const std::string& method);

/// Table label as the thesis writes it: "SDF (64 × 64)", "Slug + WA", "Stencil", ...
std::string methodLabel(const std::string& method, const Settings& s);

/// Applies "key=value"; the error names the key and the allowed range.
Result<void> applySetting(Settings& s, const std::string& assignment);

std::string toString(SlugAa aa);

}  // namespace gs
