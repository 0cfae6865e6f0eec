// `stability`: where each method fails (docs/protocols.md): shimmer, rotation, tilt, scale, corner
// magnification and torture outlines, each against the exact reference of the same transform.
// This file parses the options, runs the tests (stability_motion/_sweeps.cpp) and adds a summary.
#include <chrono>
#include <cstdio>
#include <map>

#include "cli_args.h"
#include "commands.h"
#include "report.h"
#include "session.h"
#include "stability_tests.h"
#include "text_scene.h"

namespace gs::cli {

namespace {

const std::vector<std::string>& allTests() {
    static const std::vector<std::string> t = {"shimmer", "rotation", "tilt", "scale", "magnify", "torture"};
    return t;
}

nlohmann::json definitions() {
    return {
        {"rmse", "grey levels 0-255 over the whole image (the shot's image, or the glyph's protocol canvas), the "
                 "method's 8-bit value against the exact box-filtered reference of the same transform"},
        {"reference", "exact nonzero area coverage of the transformed outline, glyph by glyph (summed, clamped to 1), "
                      "flattened within 1e-4 px, or 1e-3 px for glyphs of more than 200 curves"},
        {"speckle", "a pixel off by more than half coverage (|error| > 127.5 grey levels)"},
        {"hole", kHoleDefinition},
        {"nan", "a pixel whose red channel the float (RGBA32F) target holds as NaN after blending; the shared "
                "writeCoverage clamps coverage, and a GPU's clamp may turn NaN into 0 or 1, so only NaNs that "
                "survive to the output are seen; with --target rgba8 this is always 0 (RGBA8 cannot hold NaN)"},
        {"ink", "sum of rendered coverage over the image, px^2; ink_error = (ink - reference ink) / reference ink; "
                "ink_spread = (max ink - min ink) / reference ink over a test's samples"},
        {"shimmer", "the text moved by 16 sub-pixel offsets (dx, dy in 0, 1/4, 1/2, 3/4 px) through the transform"},
        {"rotation", "the text rotated about the image centre, 0-90 degrees in 7.5 degree steps"},
        {"tilt", "a text block on a plane seen in perspective (cameraTransform, distance in image heights), "
                 "pitch then yaw 15-75 degrees, against the reference of the projected outline"},
        {"scale", "each glyph alone on its protocol canvas from 6 to 2000 px per em in steps of sqrt(2); "
                  "crossings: walking up (up_px) and down (down_px) from the best size, the first sweep step whose "
                  "mean RMSE exceeds the threshold (*_step_px) and the size interpolated in log size between it and "
                  "the step before; null when the sweep never exceeds it; never_below when even the best size does"},
        {"magnify", "the top-left corner of a square-cornered glyph at an on-screen em of em_px, laid out at "
                    "size_px (the display size the atlas rasterizes at) and magnified by the transform"},
        {"torture", "synthetic outlines (hair-thin stems, 1 degree spikes, overlapping, coincident and collinear "
                    "points, tangents on pixel-centre rows) at 16 and 48 px per em on their protocol canvases"},
        {"motion_rmse", "summary: per size, the mean of the shimmer, rotation and tilt rmse_mean"},
    };
}

std::string methodKey(const nlohmann::json& r) { return r["method"].get<std::string>() + r["params"].dump(); }

/// One `summary` result per method: motion RMSE per size and the count totals over all tests.
void appendSummaries(const std::vector<MethodUnderTest>& methods, nlohmann::json& results) {
    for (const auto& m : methods) {
        nlohmann::json probe = {{"method", m.method}, {"params", m.params}};
        std::string key = methodKey(probe);
        std::map<double, std::map<std::string, double>> motion;
        int speckles = 0, holes = 0, nans = 0;
        nlohmann::json counts = nlohmann::json::object();
        nlohmann::json failures = nlohmann::json::array();
        for (const auto& r : results) {
            if (methodKey(r) != key) continue;
            std::string test = r["test"];
            if (r.contains("failure")) {
                failures.push_back(test);
                continue;
            }
            speckles += r.value("speckles", 0);
            holes += r.value("holes", 0);
            nans += r.value("nans", 0);
            if (!counts.contains(test)) counts[test] = {{"speckles", 0}, {"holes", 0}, {"nans", 0}};
            nlohmann::json& c = counts[test];
            for (const char* k : {"speckles", "holes", "nans"}) c[k] = c.value(k, 0) + r.value(k, 0);
            if ((test == "shimmer" || test == "rotation" || test == "tilt") && r.contains("rmse_mean"))
                motion[r["size_px"].get<double>()][test] = r["rmse_mean"].get<double>();
        }
        nlohmann::json j = {{"method", m.method}, {"label", m.label}, {"params", m.params}, {"test", "summary"}};
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& [size, tests] : motion) {
            nlohmann::json row = {{"size_px", size}};
            double sum = 0;
            for (const auto& [test, v] : tests) {
                row[test] = v;
                sum += v;
            }
            row["motion_rmse"] = sum / static_cast<double>(tests.size());
            rows.push_back(row);
        }
        j["motion"] = rows;
        j["speckles"] = speckles;
        j["holes"] = holes;
        j["nans"] = nans;
        j["counts"] = counts;  // the same totals per test
        j["failures"] = failures;
        results.push_back(j);
    }
}

}  // namespace

int runStability(const std::vector<std::string>& argv, const std::string& commandLine) {
    auto args = parseArgs(argv, withTextOptions({"--font", "--face", "--methods", "--sizes", "--set", "--json", "--tests",
                                                 "--target", "--magnify-em"}),
                          {"--quick"});
    if (!args.ok()) return fail(kExitUsage, args.error());
    const Args& a = args.value();
    if (!a.has("--font")) return fail(kExitUsage, "stability: --font is required.");
    if (!a.has("--json")) return fail(kExitUsage, "stability: --json OUT.json is required.");
    auto methods = parseMethods(a.get("--methods", "all"));
    if (!methods.ok()) return fail(kExitUsage, methods.error());
    StabilityOptions opt;
    opt.quick = a.flags.count("--quick") > 0;
    auto sizes = parseNumberList("--sizes", a.get("--sizes", opt.quick ? "24" : "12,24,48,96,192"), 4, 512);
    if (!sizes.ok()) return fail(kExitUsage, sizes.error());
    opt.sizesPx = sizes.value();
    auto magnify = parseNumber("--magnify-em", a.get("--magnify-em", "20000"), 64, 1e6);
    if (!magnify.ok()) return fail(kExitUsage, magnify.error());
    opt.magnifyEmPx = magnify.value();
    std::vector<std::string> tests = allTests();
    if (a.has("--tests")) {
        tests = splitList(a.get("--tests"));
        for (const auto& t : tests)
            if (std::find(allTests().begin(), allTests().end(), t) == allTests().end())
                return fail(kExitUsage, "--tests: unknown test '" + t + "' (shimmer, rotation, tilt, scale, magnify, torture).");
    }
    std::string target = a.get("--target", "rgba32f");
    if (target != "rgba8" && target != "rgba32f")
        return fail(kExitUsage, "--target: expected rgba32f or rgba8, not '" + target + "'.");
    auto variants = expandVariants(methods.value(), a.sets);
    if (!variants.ok()) return fail(kExitUsage, variants.error());
    auto shaping = readShapingOptions(a);
    if (!shaping.ok()) return fail(kExitUsage, shaping.error());
    opt.shaping = shaping.value();

    std::unique_ptr<Session> session;
    if (int rc = Session::open(a, variants.value().front().settings.font, session)) return rc;
    Session& s = *session;
    // GL objects from here on: declared after the session, so they go before its context does.
    StabilityTargets targets;
    if (target == "rgba8") targets.format = TargetFormat::Rgba8;
    std::vector<MethodUnderTest> mut;
    for (const auto& v : variants.value()) {
        auto r = createRenderer(v.method, v.settings);
        if (!r.ok()) return fail(kExitRuntime, r.error());
        mut.push_back({v.method, methodLabel(v.method, v.settings), v.settings, paramsJson(v.method, v.settings), std::move(r.value())});
    }

    auto report = reportEnvelope("stability", commandLine, s.font->fileName(), s.font->face(), s.context->device());
    report["target_format"] = target;
    report["shaping"] = shapingJson(opt.shaping, *s.font);  // the motion tests' text
    report["variations"] = variationsJson(*s.font);
    report["quick"] = opt.quick;
    report["tests"] = tests;
    report["sizes_px"] = opt.sizesPx;
    report["definitions"] = definitions();
    StabilityRun run{s.font, mut, targets, opt, report["results"]};
    auto has = [&](const char* t) { return std::find(tests.begin(), tests.end(), t) != tests.end(); };
    auto timed = [&](const std::string& name, auto&& fn) -> Result<void> {
        auto t0 = std::chrono::steady_clock::now();
        auto r = fn();
        double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "-- %s: %.1f s\n", name.c_str(), sec);
        return r;
    };
    for (double size : opt.sizesPx) {
        for (const char* t : {"shimmer", "rotation", "tilt"}) {
            if (!has(t)) continue;
            std::string name = std::string(t) + " " + std::to_string(static_cast<int>(size)) + " px";
            auto r = timed(name, [&] {
                return std::string(t) == "shimmer" ? testShimmer(run, size)
                       : std::string(t) == "rotation" ? testRotation(run, size)
                                                       : testTilt(run, size);
            });
            if (!r.ok()) return fail(kExitRuntime, r.error());
        }
    }
    if (has("scale")) {
        auto r = timed("scale", [&] { return testScale(run); });
        if (!r.ok()) return fail(kExitRuntime, r.error());
    }
    if (has("magnify")) {
        auto r = timed("magnify", [&] { return testMagnify(run); });
        if (!r.ok()) return fail(kExitRuntime, r.error());
    }
    if (has("torture")) {
        auto r = timed("torture", [&] { return testTorture(run); });
        if (!r.ok()) return fail(kExitRuntime, r.error());
    }
    appendSummaries(mut, report["results"]);
    auto w = writeJson(report, a.get("--json"));
    if (!w.ok()) return fail(kExitRuntime, w.error());
    return kExitOk;
}

}  // namespace gs::cli
