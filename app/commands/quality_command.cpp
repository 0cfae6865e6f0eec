// `quality`: the RMSE protocol of docs/protocols.md over methods, parameter sweeps and sizes.
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "gl_context.h"
#include "quality_runner.h"
#include "report.h"
#include "session.h"
#include "text_layout.h"

namespace gs::cli {

int runQuality(const std::vector<std::string>& argv, const std::string& commandLine) {
    auto args = parseArgs(argv, {"--font", "--face", "--methods", "--sizes", "--glyphs", "--set", "--json", "--variations"});
    if (!args.ok()) return fail(kExitUsage, args.error());
    const Args& a = args.value();
    if (!a.has("--font")) return fail(kExitUsage, "quality: --font is required.");
    if (!a.has("--json")) return fail(kExitUsage, "quality: --json OUT.json is required.");
    auto methods = parseMethods(a.get("--methods", "all"));
    if (!methods.ok()) return fail(kExitUsage, methods.error());
    auto sizes = parseNumberList("--sizes", a.get("--sizes", "12,24,48,96,192"), 1, 4096);
    if (!sizes.ok()) return fail(kExitUsage, sizes.error());
    auto variants = expandVariants(methods.value(), a.sets);
    if (!variants.ok()) return fail(kExitUsage, variants.error());

    std::unique_ptr<Session> session;
    if (int rc = Session::open(a, variants.value().front().settings.font, session)) return rc;
    Session& s = *session;
    GlyphSet set = protocolGlyphs(*s.font, a.get("--glyphs"));
    // Skipped means missing from the font (or blank); a glyph the font has that does not load is a
    // bad font, a runtime error naming it (docs/cli.md), never a skip.
    for (char32_t c : set.skipped)
        if (uint32_t g = s.font->glyphIndex(c)) {
            auto glyph = s.font->glyph(g);
            if (!glyph.ok()) return fail(kExitRuntime, glyph.error());
        }
    if (!set.skipped.empty()) {
        std::string list;
        for (char32_t c : set.skipped) list += encodeUtf8(c);
        warn(s.font->fileName() + " lacks " + std::to_string(set.skipped.size()) + " requested characters, skipped: " + list);
    }
    if (set.glyphs.empty()) return fail(kExitRuntime, s.font->fileName() + ": has none of the requested glyphs.");

    auto report = reportEnvelope("quality", commandLine, s.font->fileName(), s.font->face(), s.context->device());
    // The protocol measures glyphs one per character, unshaped (DESIGN.md): nothing is laid out.
    report["shaping"] = nullptr;
    report["variations"] = variationsJson(*s.font);
    ReferenceCache refs;
    OffscreenTarget target;
    for (const auto& v : variants.value()) {
        auto renderer = createRenderer(v.method, v.settings);
        if (!renderer.ok()) return fail(kExitRuntime, renderer.error());
        std::vector<uint32_t> glyphs;
        for (const auto& g : set.glyphs) glyphs.push_back(g.glyph);
        for (double size : sizes.value()) {
            auto fits = checkAtlasLimit(v.method, v.settings, *s.font, glyphs, size);
            if (!fits.ok()) return fail(kExitRuntime, fits.error());
            auto run = runQuality(*renderer.value(), s.font, set, size, refs, target);
            if (!run.ok()) return fail(kExitRuntime, run.error());
            const QualityRun& q = run.value();
            nlohmann::json r;
            r["method"] = v.method;
            r["label"] = methodLabel(v.method, v.settings);
            r["params"] = paramsJson(v.method, v.settings);
            r["size_px"] = size;
            r["glyph_count"] = static_cast<int>(q.glyphs.size());
            r["build_ms"] = q.stats.buildMs;
            r["gpu_bytes"] = q.stats.gpuBytes;
            r["rmse_mean"] = q.rmse.mean;
            r["rmse_var"] = q.rmse.variance;
            r["rmse_max"] = q.rmse.max;
            // What the reference (the font's cubics) and the method's quadratics differ by: the
            // font's, or the finer ones Slug's exact coverage drew (MethodStats::curveToleranceEm).
            auto curvesFont = drawnCurvesFont(s.font, q.stats);
            if (!curvesFont.ok()) return fail(kExitRuntime, curvesFont.error());
            const std::shared_ptr<const Font>& drawn = curvesFont.value();
            r["cubic_tolerance_em"] = drawn->cubicToleranceEm();
            CurveApproximation curves = curveApproximation(*drawn, glyphs);
            addCurveApproximation(r, curves, size);
            r["cubic_error_glyph"] = curves.errorEm > 0 ? drawn->glyph(curves.worstGlyph).value()->name : std::string();
            int speckles = 0;
            nlohmann::json per = nlohmann::json::array();
            for (const auto& g : q.glyphs) {
                auto glyph = s.font->glyph(g.glyph.glyph);
                nlohmann::json pg = {{"glyph", glyph.ok() ? glyph.value()->name : std::string()},
                                     {"codepoint", static_cast<uint32_t>(g.glyph.codepoint)},
                                     {"rmse", g.error.rmse},
                                     {"max_abs", g.error.maxAbs},
                                     {"speckles", g.error.speckles}};
                addCurveApproximation(pg, curveApproximation(*drawn, {g.glyph.glyph}), size);
                per.push_back(pg);
                speckles += g.error.speckles;
            }
            r["speckles"] = speckles;
            r["per_glyph"] = per;
            nlohmann::json skipped = nlohmann::json::array();
            for (char32_t c : set.skipped) skipped.push_back(encodeUtf8(c));
            r["skipped"] = skipped;
            report["results"].push_back(r);
            std::fprintf(stderr, "%-22s %6.0f px  rmse %7.3f  (var %.3f, max %.3f)\n", r["label"].get<std::string>().c_str(),
                         size, q.rmse.mean, q.rmse.variance, q.rmse.max);
        }
    }
    auto w = writeJson(report, a.get("--json"));
    if (!w.ok()) return fail(kExitRuntime, w.error());
    return kExitOk;
}

}  // namespace gs::cli
