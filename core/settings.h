// Every tunable of every method as plain structs with in-class defaults, and the one
// registry of typed parameters that maps docs/cli.md's `--set key=value` keys onto them (kind,
// range, choices, unit; the default is the struct's). It builds nothing; generators and
// renderers read these structs.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "result.h"

namespace gs {

enum class SlugAa { Avg, Ss, Wa, Exact };  // Exact: the area inside the pixel (shaders/slug_exact.glsl)
enum class AtlasSource { Reference, FreeType, FreeTypeHinted };
// Who filters a multi-channel field: the shader, in float, from textureGather of each channel
// (the median needs unrounded channels), or the texture unit, in one fetch.
enum class FieldFilter { Gather, Hardware };
// Coverage from a distance: a linear or smooth step over one pixel (thesis 3.3), or the area of
// the pixel square inside a straight edge along the distance's screen-space gradient.
enum class FieldStep { Linear, Smooth, Box };

struct FontSettings {
    // em, 1e-6–0.1: max deviation when splitting cubics into the methods' quadratics; 0 = auto
    // (outlineToleranceEm, exactCurveToleranceEm). A TrueType font has no cubics: no effect.
    double cubicToleranceEm = 0;
};
/// font.cubic_tolerance_em=auto, by measurement (RESULTS.md, "Cubic tolerance"; Linux Libertine):
/// 5·10⁻⁴ em, the largest tolerance that adds at most 0.05 grey levels to Slug's RMSE at 192 px;
/// Slug's exact coverage (slug.aa=exact, hybrid.slug_aa=exact) has no AA error to hide the split
/// under, and the same rule on its own table gives 10⁻⁴ em with 16-bit curves, 5·10⁻⁵ with 32-bit.
inline constexpr double kAutoCubicToleranceEm = 5e-4;
/// The tolerance of the outlines every method draws (the font as loaded).
inline double outlineToleranceEm(const FontSettings& f) {
    return f.cubicToleranceEm > 0 ? f.cubicToleranceEm : kAutoCubicToleranceEm;
}
/// The tolerance of the curves Slug's exact coverage draws with `precisionBits`-bit curves.
inline double exactCurveToleranceEm(const FontSettings& f, int precisionBits) {
    if (f.cubicToleranceEm > 0) return f.cubicToleranceEm;
    return precisionBits >= 32 ? 5e-5 : 1e-4;
}
struct AtlasSettings {
    double px = 0;                    // px per em, 4–1024; 0 = auto (rasterize at the display size)
    AtlasSource source = AtlasSource::Reference;
    bool mipmaps = false;             // mipmapped minification
};
struct SdfSettings {
    int res = 64;                     // samples per em, 4–1024
    double spreadTexels = 4;          // distance clamp, texels, 0.5–64
    bool smoothStep = false;          // false = linear step (thesis 3.3), true = smoothstep
    int bits = 8;                     // bits a distance, 8 (R8, thesis 3.3) or 16 (R16)
};
struct MsdfSettings {
    int res = 64;                     // samples per em, 4–1024
    double spreadTexels = 4;          // texels, 0.5–64
    double angleDeg = 171.9;          // corner threshold, degrees, 0–180 (msdfgen's 3 rad)
    bool correction = true;           // error correction of channel clashes
    bool mtsdf = false;               // true distance in a fourth channel
    int bits = 8;                     // bits a channel, 8 (RGBA8) or 16 (RGBA16)
    FieldFilter filter = FieldFilter::Gather;
};
// `mtsdf` (ours): the MSDF generator's four channels (msdf.angle, msdf.correction apply), drawn
// with the median where a texel covers a pixel or more and the true distance where a pixel covers
// several texels.
struct MtsdfSettings {
    int res = 64;                     // samples per em, 4–1024
    double spreadTexels = 6;          // texels, 0.5–64 (tilted views minify far past 12 px)
    int bits = 16;                    // 8 or 16
    FieldFilter filter = FieldFilter::Hardware;
    double blendFromTexels = 0.25;    // texels per pixel where the true distance starts to take over, 0–16
    double blendWidthTexels = 1.5;    // texels per pixel over which it takes over, 0–16 (0: a switch)
    FieldStep step = FieldStep::Box;
    double footprintFromTexels = 1.5; // texels per pixel from which a pixel takes 2 × 2 samples (box step), 0–64; 0: never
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
    MtsdfSettings mtsdf;
    SlugSettings slug;
    HybridSettings hybrid;
};

/// A number from the whole of `text` (no spaces, no hex), finite and within [lo, hi]; the
/// error names `name` (an option or a key) and the range. The one number parser of the CLI too.
Result<double> parseNumber(const std::string& name, const std::string& text, double lo, double hi);
/// As parseNumber, and a whole number.
Result<int> parseInteger(const std::string& name, const std::string& text, int lo, int hi);

enum class ParamKind { Number, Integer, Choice };

/// One `--set` key: what it accepts as values (typed) and where it lives in Settings. Which
/// methods read it is the method table's (method_table.h).
struct ParamSpec {
    std::string key;                   // e.g. "sdf.res"
    ParamKind kind = ParamKind::Number;
    double lo = 0, hi = 0;             // Number, Integer: the closed interval allowed
    bool orAuto = false;               // Number, Integer: "auto" is allowed too, stored as 0
    std::vector<std::string> choices;  // Choice: the names, in the order of their index
    std::string unit;                  // "px/em", "texels", "degrees", "" for choices
    std::string meaning;
    std::string defaultValue;          // the value of a default-constructed Settings, as typed

    /// The field as a number: Number and Integer its value (0 = auto), Choice the index.
    std::function<double(const Settings&)> read;
    /// Stores a value `read` could return (parse() checked it); never fails.
    std::function<void(Settings&, double)> write;

    /// A value of this key from text: the number, or the choice's index (auto: 0).
    Result<double> parse(const std::string& text) const;
    /// parse() then write(); the error names the key and what it allows.
    Result<void> set(Settings& s, const std::string& text) const;
    /// The value in `s` as typed on the command line ("64", "auto", "wa").
    std::string get(const Settings& s) const { return format(read(s)); }
    std::string format(double value) const;
    bool isAuto(double value) const { return orAuto && value == 0; }
    /// Human-readable: "4–1024", "1–32|auto", "avg|ss|wa".
    std::string rangeText() const;
    /// "number", "integer", "choice", "number-or-auto" or "integer-or-auto".
    std::string kindName() const;
    /// Whether reports write the value as a JSON number: numbers and integers without auto,
    /// and choices whose names are all numbers (slug.precision).
    bool jsonNumber() const;
};
const std::vector<ParamSpec>& paramRegistry();
const ParamSpec* findParam(const std::string& key);

/// Applies "key=value"; the error names the key and the allowed range.
Result<void> applySetting(Settings& s, const std::string& assignment);

std::string toString(SlugAa aa);

/// The MSDF generator's settings for the `mtsdf` method: its own resolution, spread and bits,
/// msdf.angle and msdf.correction, four channels.
MsdfSettings mtsdfGeneratorSettings(const Settings& s);

}  // namespace gs
