// Tests (4)–(6) of `stability`: the scale sweep of a few glyphs, one magnified corner, and the
// synthetic torture outlines; each glyph on its own canvas (quality_protocol's rule).
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "quality_protocol.h"
#include "stability_tests.h"
#include "stability_torture.h"
#include "text_layout.h"

namespace gs::cli {

namespace {

/// A scene of one glyph on its protocol canvas at an integer pen; the shot draws it untransformed.
void addCanvasShot(ShotSet& set, const std::shared_ptr<const Font>& font, uint32_t glyph, char32_t codepoint,
                   double sizePx, nlohmann::json tag) {
    GlyphSet one;
    one.glyphs.push_back({glyph, codepoint});
    QualityCanvas canvas = qualityCanvas(*font, one, sizePx);
    Scene scene{font, {{glyph, canvas.penPx}}, sizePx};
    set.scenes.push_back(scene);
    Shot s;
    s.scene = static_cast<int>(set.scenes.size()) - 1;
    s.width = canvas.width;
    s.height = canvas.height;
    s.transform = imageTransform(canvas.width, canvas.height);
    s.tag = std::move(tag);
    set.shots.push_back(s);
}

/// The scale sweep's glyphs: the first four (quick: two) of "HOag", then capitals for a font of
/// capitals, within kScaleCurveBudget curves (at least two glyphs): up to 2000 px per em a
/// decorative initial's ~900 curves cost minutes per method on a software renderer.
constexpr std::size_t kScaleCurveBudget = 2000;

std::vector<ProtocolGlyph> scaleGlyphs(const Font& font, bool quick) {
    std::vector<ProtocolGlyph> out;
    std::size_t want = quick ? 2 : 4, curves = 0;
    GlyphSet set = protocolGlyphs(font, "HOagAGQo");
    for (const auto& g : set.glyphs) {
        std::size_t n = font.glyph(g.glyph).value()->outline.curveCount();
        if (out.size() >= want || (out.size() >= 2 && curves + n > kScaleCurveBudget)) break;
        out.push_back(g);
        curves += n;
    }
    if (out.empty()) {
        GlyphSet fallback = protocolGlyphs(font, "");
        for (const auto& g : fallback.glyphs)
            if (out.size() < want) out.push_back(g);
    }
    return out;
}

double logInterp(double s0, double s1, double r0, double r1, double t) {
    if (r1 == r0) return s1;
    double f = std::clamp((t - r0) / (r1 - r0), 0.0, 1.0);
    return std::exp(std::log(s0) + f * (std::log(s1) - std::log(s0)));
}

std::string codepointText(char32_t c) { return encodeUtf8(c); }

}  // namespace

std::vector<double> scaleSweepSizes(bool quick) {
    std::vector<double> sizes;
    double ratio = quick ? 2.0 : std::sqrt(2.0), top = quick ? 384.0 : 2000.0;
    for (double s = 6.0; s < top * 0.999; s *= ratio) sizes.push_back(std::round(s * 100.0) / 100.0);
    sizes.push_back(top);
    return sizes;
}

nlohmann::json sweepCrossing(const std::vector<double>& sizes, const std::vector<double>& rmse, double t) {
    nlohmann::json j = {{"grey", t}, {"up_px", nullptr}, {"up_step_px", nullptr}, {"down_px", nullptr},
                        {"down_step_px", nullptr}, {"never_below", false}};
    if (sizes.empty()) return j;
    std::size_t best = static_cast<std::size_t>(std::min_element(rmse.begin(), rmse.end()) - rmse.begin());
    if (rmse[best] > t) {
        j["never_below"] = true;
        return j;
    }
    for (std::size_t i = best + 1; i < sizes.size(); ++i)
        if (rmse[i] > t) {
            j["up_step_px"] = sizes[i];
            j["up_px"] = logInterp(sizes[i - 1], sizes[i], rmse[i - 1], rmse[i], t);
            break;
        }
    for (std::size_t i = best; i-- > 0;)
        if (rmse[i] > t) {
            j["down_step_px"] = sizes[i];
            j["down_px"] = logInterp(sizes[i + 1], sizes[i], rmse[i + 1], rmse[i], t);
            break;
        }
    return j;
}

Result<void> testScale(StabilityRun& run) {
    std::vector<ProtocolGlyph> glyphs = scaleGlyphs(*run.font, run.options.quick);
    if (glyphs.empty()) return makeError(run.font->fileName() + ": no glyph for the scale sweep.");
    std::vector<double> sizes = scaleSweepSizes(run.options.quick);
    std::vector<nlohmann::json> samples(run.methods.size(), nlohmann::json::array());
    std::vector<std::vector<double>> rmse(run.methods.size());
    std::vector<ShotResults> last(run.methods.size());
    std::string glyphText;
    for (const auto& g : glyphs) glyphText += codepointText(g.codepoint);
    for (double size : sizes) {
        // One size at a time keeps only its references in memory (an em of 2000 px is ~2 M px a glyph).
        ShotSet set;
        for (const auto& g : glyphs) addCanvasShot(set, run.font, g.glyph, g.codepoint, size, {{"glyph", codepointText(g.codepoint)}});
        auto measured = measureShots(set, run.methods, run.targets);
        if (!measured.ok()) return makeError(measured.error());
        for (std::size_t m = 0; m < run.methods.size(); ++m) {
            const ShotResults& r = measured.value()[m];
            if (!r.failure.empty()) {
                if (last[m].failure.empty()) last[m].failure = "at " + std::to_string(size) + " px: " + r.failure;
                continue;
            }
            if (!last[m].failure.empty()) continue;
            last[m].stats = r.stats;
            last[m].measureMs += r.measureMs;
            nlohmann::json s = aggregateJson(r.errors, false);
            nlohmann::json sample = {{"size_px", size},           {"rmse", s["rmse_mean"]},   {"rmse_max", s["rmse_max"]},
                                     {"max_abs", s["max_abs"]},   {"speckles", s["speckles"]}, {"holes", s["holes"]},
                                     {"nans", s["nans"]}};
            nlohmann::json per = nlohmann::json::array();
            for (std::size_t i = 0; i < r.errors.size(); ++i) per.push_back({{"glyph", set.shots[i].tag["glyph"]}, {"rmse", r.errors[i].rmse}});
            sample["per_glyph"] = per;
            samples[m].push_back(sample);
            rmse[m].push_back(s["rmse_mean"].get<double>());
        }
        std::fprintf(stderr, "scale sweep: %g px done\n", size);
    }
    for (std::size_t m = 0; m < run.methods.size(); ++m) {
        nlohmann::json j = resultBase(run.methods[m], "scale", last[m]);
        j["glyphs"] = glyphText;
        if (last[m].failure.empty()) {
            j["samples"] = samples[m];
            std::vector<double> measuredSizes(sizes.begin(), sizes.begin() + static_cast<long>(rmse[m].size()));
            auto best = std::min_element(rmse[m].begin(), rmse[m].end());
            j["best_size_px"] = measuredSizes[static_cast<std::size_t>(best - rmse[m].begin())];
            j["best_rmse"] = *best;
            j["rmse_mean"] = std::accumulate(rmse[m].begin(), rmse[m].end(), 0.0) / static_cast<double>(rmse[m].size());
            j["rmse_max"] = *std::max_element(rmse[m].begin(), rmse[m].end());
            int speckles = 0, holes = 0, nans = 0;
            for (const auto& s : samples[m]) {
                speckles += s["speckles"].get<int>();
                holes += s["holes"].get<int>();
                nans += s["nans"].get<int>();
            }
            j["speckles"] = speckles;
            j["holes"] = holes;
            j["nans"] = nans;
            nlohmann::json cross = nlohmann::json::array();
            for (double t : {2.0, 5.0, 10.0}) cross.push_back(sweepCrossing(measuredSizes, rmse[m], t));
            j["crossings"] = cross;
        }
        printProgress(j, glyphText + " 6-" + std::to_string(static_cast<int>(sizes.back())) + " px");
        run.results.push_back(j);
    }
    return {};
}

Result<void> testMagnify(StabilityRun& run) {
    const Font& font = *run.font;
    // A glyph with a square corner: the first of these the font has; its outline point nearest the
    // top-left of its bounds (for 'H', the top-left corner of the left stem).
    uint32_t glyph = 0;
    char32_t cp = 0;
    for (char32_t c : std::u32string(U"HEFLTNAo"))
        if (uint32_t g = font.glyphIndex(c); g != 0 && font.glyph(g).ok() && !font.glyph(g).value()->outline.empty()) {
            glyph = g;
            cp = c;
            break;
        }
    if (glyph == 0) return makeError(font.fileName() + ": has none of H E F L T N A o for the corner test.");
    const Outline& outline = font.glyph(glyph).value()->outline;
    Box b = outline.bounds();
    Vec2 target(b.lo.x, b.hi.y), corner = outline.contours.front().curves.front().p0;
    for (const auto& k : outline.contours)
        for (const auto& c : k.curves)
            if (glm::length(c.p0 - target) < glm::length(corner - target)) corner = c.p0;
    const double S = run.options.magnifyBasePx, M = run.options.magnifyEmPx / S;
    const int V = run.options.magnifyViewportPx;
    Vec2 pen(8.0, std::round(8.0 + font.ascenderEm() * S));
    Vec2 cornerPx(pen.x + S * corner.x, pen.y - S * corner.y);
    ShotSet set;
    set.scenes.push_back(Scene{run.font, {{glyph, pen}}, S});
    Shot s;
    s.width = s.height = V;
    // image = centre + M · (layout − corner), composed in double, then the float matrix the GPU gets.
    // The centre is off the pixel grid, so the corner's edges cut pixels instead of running along them.
    glm::dmat4 toImage = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5 * V + 0.37, 0.5 * V + 0.61, 0.0)) *
                         glm::scale(glm::dmat4(1.0), glm::dvec3(M, M, 1.0)) *
                         glm::translate(glm::dmat4(1.0), glm::dvec3(-cornerPx.x, -cornerPx.y, 0.0));
    s.transform = imageTransform(V, V) * glm::mat4(toImage);
    s.maxScale = M;
    s.tag = nlohmann::json::object();
    set.shots.push_back(s);
    auto measured = measureShots(set, run.methods, run.targets);
    if (!measured.ok()) return makeError(measured.error());
    for (std::size_t m = 0; m < run.methods.size(); ++m) {
        const ShotResults& r = measured.value()[m];
        nlohmann::json j = resultBase(run.methods[m], "magnify", r);
        j["glyph"] = codepointText(cp);
        j["corner_em"] = {corner.x, corner.y};
        j["em_px"] = run.options.magnifyEmPx;
        j["size_px"] = S;
        j["viewport"] = {V, V};
        if (r.failure.empty()) {
            j.update(aggregateJson(r.errors, false));
            j["samples"] = {sampleJson(r.errors[0], s.tag)};
        }
        printProgress(j, codepointText(cp) + " corner at " + std::to_string(static_cast<int>(run.options.magnifyEmPx)) + " px/em");
        run.results.push_back(j);
    }
    return {};
}

Result<void> testTorture(StabilityRun& run) {
    std::shared_ptr<const Font> font = tortureFont();
    // Fresh renderers: their caches are keyed by glyph index, which the torture font reuses.
    std::vector<MethodUnderTest> methods;
    for (const auto& m : run.methods) {
        auto r = createRenderer(m.method, m.settings);
        if (!r.ok()) return makeError(r.error());
        methods.push_back({m.method, m.label, m.settings, m.params, std::move(r.value())});
    }
    for (const auto& c : tortureCases()) {
        ShotSet set;
        for (double size : tortureSizesPx()) addCanvasShot(set, font, c.glyph, 0, size, {{"size_px", size}});
        auto measured = measureShots(set, methods, run.targets);
        if (!measured.ok()) return makeError(measured.error());
        for (std::size_t m = 0; m < methods.size(); ++m) {
            const ShotResults& r = measured.value()[m];
            nlohmann::json j = resultBase(methods[m], "torture", r);
            j["case"] = c.name;
            j["description"] = c.description;
            if (r.failure.empty()) {
                j.update(aggregateJson(r.errors, false));
                nlohmann::json samples = nlohmann::json::array();
                for (std::size_t i = 0; i < set.shots.size(); ++i) samples.push_back(sampleJson(r.errors[i], set.shots[i].tag));
                j["samples"] = samples;
            }
            printProgress(j, c.name);
            run.results.push_back(j);
        }
    }
    return {};
}

}  // namespace gs::cli
