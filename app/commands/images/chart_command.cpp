// `chart IN.json... --out OUT.png`: one font's bench, quality and stability reports as the
// speed-vs-accuracy chart (chart.h), written as an RGB PNG. glyphscope only (it writes images).
#include <cstdio>

#include "chart.h"
#include "cli_args.h"
#include "commands.h"
#include "image_io.h"

namespace gs::cli {

int runChart(const std::vector<std::string>& argv, const std::string&) {
    auto args = parseArgs(argv, {"--out", "--width", "--height"});
    if (!args.ok()) return fail(kExitUsage, args.error());
    const Args& a = args.value();
    if (a.positional.empty()) return fail(kExitUsage, "chart: give one font's bench (and quality, stability) JSON files.");
    if (!a.has("--out")) return fail(kExitUsage, "chart: --out OUT.png is required.");
    ChartStyle style;
    auto w = parseInteger("--width", a.get("--width", std::to_string(style.width)), 900, 8000);
    auto h = parseInteger("--height", a.get("--height", std::to_string(style.height)), 400, 8000);
    if (!w.ok()) return fail(kExitUsage, w.error());
    if (!h.ok()) return fail(kExitUsage, h.error());
    style.width = w.value();
    style.height = h.value();
    std::vector<LoadedReport> reports;
    for (const auto& path : a.positional) {
        auto r = loadReport(path);
        if (!r.ok()) return fail(kExitUsage, r.error());
        reports.push_back(std::move(r.value()));
    }
    auto data = chartData(reports);
    if (!data.ok()) return fail(kExitUsage, data.error());
    auto font = Font::load(std::string(GS_SOURCE_DIR) + "/fonts/OpenSans-Regular.ttf");
    if (!font.ok()) return fail(kExitRuntime, "chart labels: " + font.error());
    RgbImage img = renderChart(data.value(), *font.value(), style);
    auto ok = writePng(a.get("--out"), img.width, img.height, 3, img.pixels);
    if (!ok.ok()) return fail(kExitRuntime, ok.error());
    std::size_t points = 0;
    for (const auto* p : {&data.value().staticError, &data.value().motionError})
        for (const auto& s : *p) points += s.points.size();
    std::fprintf(stderr, "chart: %zu points, %d×%d, written to %s\n", points, img.width, img.height, a.get("--out").c_str());
    return kExitOk;
}

}  // namespace gs::cli
