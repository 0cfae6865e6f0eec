// `bench`: GPU time per frame of a page of text (docs/protocols.md "Performance"), timer queries
// bracketing only the text's state binding and draws, every frame finished and checked.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench_scene.h"
#include "bench_timing.h"
#include "cli_args.h"
#include "commands.h"
#include "offscreen_render.h"
#include "report.h"
#include "session.h"
#include "text_scene.h"

namespace gs::cli {


int runBench(const std::vector<std::string>& argv, const std::string& commandLine) {
    auto args = parseArgs(argv, withTextOptions({"--font", "--face", "--methods", "--sizes", "--frames", "--warmup",
                                                 "--repeats", "--set", "--json", "--width", "--height", "--budget"}));
    if (!args.ok()) return fail(kExitUsage, args.error());
    const Args& a = args.value();
    if (!a.has("--font")) return fail(kExitUsage, "bench: --font is required.");
    if (!a.has("--json")) return fail(kExitUsage, "bench: --json OUT.json is required.");
    auto methods = parseMethods(a.get("--methods", "all"));
    if (!methods.ok()) return fail(kExitUsage, methods.error());
    auto sizes = parseNumberList("--sizes", a.get("--sizes", "12,24,48,96,192"), 4, 1024);
    if (!sizes.ok()) return fail(kExitUsage, sizes.error());
    auto frames = parseInteger("--frames", a.get("--frames", "200"), 1, 1000000);
    auto warmup = parseInteger("--warmup", a.get("--warmup", "20"), 0, 1000000);
    auto repeats = parseInteger("--repeats", a.get("--repeats", "3"), 1, 1000);
    auto width = parseInteger("--width", a.get("--width", "2000"), 16, 16384);
    auto height = parseInteger("--height", a.get("--height", "1000"), 16, 16384);
    auto budget = parseNumber("--budget", a.get("--budget", "3"), 0.01, 600);
    for (auto* r : {&frames, &warmup, &repeats, &width, &height})
        if (!r->ok()) return fail(kExitUsage, r->error());
    if (!budget.ok()) return fail(kExitUsage, budget.error());
    auto variants = expandVariants(methods.value(), a.sets);
    if (!variants.ok()) return fail(kExitUsage, variants.error());
    auto shaping = readShapingOptions(a);
    if (!shaping.ok()) return fail(kExitUsage, shaping.error());
    // The atlas baseline is always measured, so every row has its ratio from the same run.
    std::vector<Variant> runs = variants.value();
    bool haveBaseline = false;
    for (const auto& v : runs) haveBaseline = haveBaseline || (v.method == baselineMethod() && v.settings.atlas.px == 0 && v.swept.empty());
    if (!haveBaseline) runs.insert(runs.begin(), Variant{baselineMethod(), Settings{}, {}});

    std::unique_ptr<Session> session;
    if (int rc = Session::open(a, runs.front().settings.font, session)) return rc;
    Session& s = *session;
    const DeviceInfo& dev = s.context->device();
    if (dev.software) warn("software renderer (" + dev.renderer + "): timing with the CPU clock around glFinish, not GPU time.");
    auto report = reportEnvelope("bench", commandLine, s.font->fileName(), s.font->face(), dev);
    report["target"] = {{"width", width.value()}, {"height", height.value()}, {"format", "RGBA8"}};
    report["shaping"] = shapingJson(shaping.value(), *s.font);
    report["variations"] = variationsJson(*s.font);
    OffscreenTarget target;
    auto ok = target.resize(width.value(), height.value());
    if (!ok.ok()) return fail(kExitRuntime, ok.error());
    std::map<double, double> atlasMedian;
    for (double size : sizes.value()) {
        auto scene = benchScene(s.font, size, width.value(), height.value(), shaping.value());
        if (!scene.ok()) return fail(kExitRuntime, scene.error());
        for (const auto& v : runs) {
            auto renderer = createRenderer(v.method, v.settings);
            if (!renderer.ok()) return fail(kExitRuntime, renderer.error());
            auto built = renderer.value()->setScene(scene.value());
            if (!built.ok()) return fail(kExitRuntime, built.error());
            auto t = timeDraws(*renderer.value(), target, dev, warmup.value(), frames.value(), repeats.value(), budget.value());
            if (!t.ok()) return fail(kExitRuntime, t.error());
            const auto& ms = t.value().frameMs;
            double med = median(ms), mean = 0, mn = 1e300;
            for (double x : ms) mean += x, mn = std::min(mn, x);
            mean /= static_cast<double>(ms.size());
            bool baseline = v.method == baselineMethod() && v.settings.atlas.px == 0 && v.swept.empty();
            if (baseline && !atlasMedian.count(size)) atlasMedian[size] = med;
            MethodStats st = renderer.value()->stats();
            nlohmann::json r;
            r["method"] = v.method;
            r["label"] = methodLabel(v.method, v.settings);
            r["params"] = paramsJson(v.method, v.settings);
            r["size_px"] = size;
            r["glyph_count"] = st.glyphCount;
            r["draw_calls"] = st.drawCalls;
            r["build_ms"] = st.buildMs;
            r["gpu_bytes"] = st.gpuBytes;
            r["gpu_ms_mean"] = mean;
            r["gpu_ms_median"] = med;
            r["gpu_ms_min"] = mn;
            r["frames"] = static_cast<int>(ms.size());
            r["timer"] = t.value().timer;
            r["relative_to_atlas"] = med / atlasMedian[size];
            report["results"].push_back(r);
            std::fprintf(stderr, "%-22s %6.0f px  %5d glyphs  median %8.4f ms  (%.2f× atlas)\n",
                         r["label"].get<std::string>().c_str(), size, st.glyphCount, med, med / atlasMedian[size]);
        }
    }
    auto w = writeJson(report, a.get("--json"));
    if (!w.ok()) return fail(kExitRuntime, w.error());
    return kExitOk;
}

}  // namespace gs::cli
