// Tests (1)–(3) of `stability`: a short text under sub-pixel translation, rotation and a
// perspective tilt, each shot against the exact reference of the same transform.
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "quality_protocol.h"
#include "stability_tests.h"
#include "text_layout.h"

namespace gs::cli {

namespace {

constexpr double kMarginPx = 8;
constexpr double kTextBudgetPx = 256;     // the motion text is the prefix of kMotionText that fits this
constexpr std::size_t kCurveBudget = 3000;  // ... and whose glyphs have at most this many curves in all

constexpr const char32_t* kMotionText = U"Hamburgefonstiv";

bool hasOutline(const Font& font, char32_t c) {
    uint32_t g = font.glyphIndex(c);
    if (g == 0) return false;
    auto glyph = font.glyph(g);
    return glyph.ok() && !glyph.value()->outline.empty();
}

/// The characters of kMotionText the font has, or (a font of capitals only) those of its protocol
/// set; then the longest prefix (at least two characters) within kTextBudgetPx and kCurveBudget.
std::u32string motionText(const Font& font, double sizePx) {
    std::u32string chars;
    for (const char32_t* p = kMotionText; *p; ++p)
        if (hasOutline(font, *p)) chars.push_back(*p);
    if (chars.size() < 4) {
        chars.clear();
        for (const auto& g : protocolGlyphs(font, "").glyphs)
            if (chars.size() < 15) chars.push_back(g.codepoint);
    }
    std::u32string out;
    double x = 0;
    std::size_t curves = 0;
    for (char32_t c : chars) {
        const Glyph* g = font.glyph(font.glyphIndex(c)).value();
        double adv = g->advanceEm * sizePx;
        if (out.size() >= 2 && (x + adv > kTextBudgetPx || curves + g->outline.curveCount() > kCurveBudget)) break;
        out.push_back(c);
        x += adv;
        curves += g->outline.curveCount();
    }
    return out;
}

struct Framed {
    Scene scene;
    Box ink;  // layout px, after the shift
    int width = 0, height = 0;
    std::string text;
};

std::string utf8(const std::u32string& s) {
    std::string out;
    for (char32_t c : s) out += encodeUtf8(c);
    return out;
}

/// Lays out `text` and frames it: `square` centres the ink in a square whose side is the ink's
/// diagonal (rotation) or its longer side (tilt) plus margins; otherwise the ink starts at the margin.
/// Pens are shifted by whole pixels only, so the text keeps its integer origin.
Result<Framed> frameText(const std::shared_ptr<const Font>& font, const std::u32string& text, double sizePx,
                         bool square, bool diagonal, const ShapingOptions& shaping) {
    auto layout = layoutText(*font, text, sizePx, Vec2(0.0, 0.0), 0, shaping);
    if (!layout.ok()) return makeError(layout.error());
    Box ink = layout.value().inkPx;
    if (ink.empty()) return makeError(font->fileName() + ": the stability text has no ink.");
    Vec2 size = ink.size();
    Vec2 shift;
    Framed f;
    if (!square) {
        shift = Vec2(std::ceil(kMarginPx - ink.lo.x), std::ceil(kMarginPx - ink.lo.y));
        // One extra pixel on each axis for the sub-pixel offsets.
        f.width = static_cast<int>(std::ceil(ink.hi.x + shift.x + kMarginPx)) + 1;
        f.height = static_cast<int>(std::ceil(ink.hi.y + shift.y + kMarginPx)) + 1;
    } else {
        double side = diagonal ? std::hypot(size.x, size.y) : std::max(size.x, size.y);
        int D = static_cast<int>(std::ceil(side + 2 * kMarginPx));
        f.width = f.height = D;
        Vec2 centre = 0.5 * (ink.lo + ink.hi);
        shift = Vec2(std::round(0.5 * D - centre.x), std::round(0.5 * D - centre.y));
    }
    f.scene.font = font;
    f.scene.sizePx = sizePx;
    for (const auto& g : layout.value().glyphs) f.scene.glyphs.push_back({g.glyph, g.penPx + shift});
    f.ink = ink;
    f.ink.lo += shift;
    f.ink.hi += shift;
    f.text = utf8(text);
    return f;
}

/// Measures one shot set and appends one result per method: `base` fields, the aggregate and samples.
/// `inkInvariant`: the transforms keep the reference ink (translation, rotation), so its spread is shimmer.
Result<void> measureAndAppend(StabilityRun& run, const ShotSet& set, const std::string& test, const nlohmann::json& base,
                              const std::string& what, bool inkInvariant) {
    auto measured = measureShots(set, run.methods, run.targets);
    if (!measured.ok()) return makeError(measured.error());
    for (std::size_t m = 0; m < run.methods.size(); ++m) {
        const ShotResults& r = measured.value()[m];
        nlohmann::json j = resultBase(run.methods[m], test, r);
        j.update(base);
        if (r.failure.empty()) {
            j.update(aggregateJson(r.errors, inkInvariant));
            nlohmann::json samples = nlohmann::json::array();
            for (std::size_t i = 0; i < set.shots.size(); ++i) samples.push_back(sampleJson(r.errors[i], set.shots[i].tag));
            j["samples"] = samples;
        }
        printProgress(j, what);
        run.results.push_back(j);
    }
    return {};
}

nlohmann::json frameJson(const Framed& f, double sizePx) {
    return {{"size_px", sizePx}, {"text", f.text}, {"image", {f.width, f.height}}};
}

std::string sizeText(double sizePx) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g px", sizePx);
    return buf;
}

}  // namespace

Result<void> testShimmer(StabilityRun& run, double sizePx) {
    auto framed = frameText(run.font, motionText(*run.font, sizePx), sizePx, false, false, run.options.shaping);
    if (!framed.ok()) return makeError(framed.error());
    const Framed& f = framed.value();
    ShotSet set;
    set.scenes.push_back(f.scene);
    // The whole text moves by the offset through the transform, as when scrolling: the methods see
    // the same scene, only where its pixels fall changes.
    const std::vector<double> steps = run.options.quick ? std::vector<double>{0, 0.5} : std::vector<double>{0, 0.25, 0.5, 0.75};
    for (double dy : steps)
        for (double dx : steps) {
            Shot s;
            s.width = f.width;
            s.height = f.height;
            s.transform = imageTransform(f.width, f.height) *
                          glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(dx), static_cast<float>(dy), 0.0f));
            s.tag = {{"dx", dx}, {"dy", dy}};
            set.shots.push_back(s);
        }
    nlohmann::json base = frameJson(f, sizePx);
    base["offsets"] = static_cast<int>(set.shots.size());
    return measureAndAppend(run, set, "shimmer", base, sizeText(sizePx), true);
}

Result<void> testRotation(StabilityRun& run, double sizePx) {
    auto framed = frameText(run.font, motionText(*run.font, sizePx), sizePx, true, true, run.options.shaping);
    if (!framed.ok()) return makeError(framed.error());
    const Framed& f = framed.value();
    ShotSet set;
    set.scenes.push_back(f.scene);
    std::vector<double> angles;
    if (run.options.quick) angles = {0, 22.5, 45};
    else
        for (int k = 0; k <= 12; ++k) angles.push_back(7.5 * k);
    for (double deg : angles) {
        Shot s;
        s.width = f.width;
        s.height = f.height;
        s.transform = imageTransform(f.width, f.height, deg);
        s.tag = {{"angle_deg", deg}};
        set.shots.push_back(s);
    }
    return measureAndAppend(run, set, "rotation", frameJson(f, sizePx), sizeText(sizePx), true);
}

Result<void> testTilt(StabilityRun& run, double sizePx) {
    // A block of lines about as tall as it is wide, so the tilted plane keeps filling the square.
    std::u32string line = motionText(*run.font, sizePx);
    auto one = layoutText(*run.font, line, sizePx, Vec2(0.0), 0, run.options.shaping);
    if (!one.ok()) return makeError(one.error());
    double lineH = run.font->lineHeightEm() * sizePx;
    int lines = std::clamp(static_cast<int>(std::round(one.value().inkPx.size().x / lineH)), 1, 6);
    std::u32string block = line;
    for (int i = 1; i < lines; ++i) block += U"\n" + line;
    auto framed = frameText(run.font, block, sizePx, true, false, run.options.shaping);
    if (!framed.ok()) return makeError(framed.error());
    const Framed& f = framed.value();
    ShotSet set;
    set.scenes.push_back(f.scene);
    std::vector<std::pair<double, double>> views = {{0, 0}};  // (yaw, pitch)
    std::vector<double> tilts = run.options.quick ? std::vector<double>{60} : std::vector<double>{15, 30, 45, 60, 75};
    for (double t : tilts) views.push_back({0, t});
    for (double t : tilts) views.push_back({t, 0});
    for (auto [yaw, pitch] : views) {
        Shot s;
        s.width = f.width;
        s.height = f.height;
        s.transform = cameraTransform(f.width, f.height, yaw, pitch, run.options.tiltDistance);
        s.maxScale = estimateMaxScale(s.transform, f.width, f.height, f.ink);
        s.tag = {{"yaw_deg", yaw}, {"pitch_deg", pitch}};
        set.shots.push_back(s);
    }
    nlohmann::json base = frameJson(f, sizePx);
    base["lines"] = lines;
    base["camera_distance"] = run.options.tiltDistance;
    return measureAndAppend(run, set, "tilt", base, sizeText(sizePx), false);
}

}  // namespace gs::cli
