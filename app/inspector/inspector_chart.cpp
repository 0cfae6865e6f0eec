#include "inspector_chart.h"

#include <cstdio>
#include <limits>

#include "bench_scene.h"
#include "bench_timing.h"
#include "chart_data.h"
#include "cli_args.h"
#include "report.h"
#include "text_layout.h"

namespace gs::inspector {

namespace {

bool isBaseline(const ChartVariant& v) { return v.method == baselineMethod() && v.settings.atlas.px == 0; }

}  // namespace

Result<std::unique_ptr<ChartRun>> ChartRun::create(std::shared_ptr<const Font> font, int face, ChartRunOptions options,
                                                   const DeviceInfo& device, const std::string& commandLine) {
    if (!font) return makeError("chart: no font is loaded.");
    if (options.variants.empty()) return makeError("chart: pick at least one method.");
    if (options.sizesPx.empty()) return makeError("chart: give at least one size.");
    for (double s : options.sizesPx)
        if (!(s >= 4 && s <= 1024)) return makeError("chart: sizes must be 4–1024 px per em.");
    std::unique_ptr<ChartRun> r(new ChartRun());
    r->font_ = std::move(font);
    r->opt_ = std::move(options);
    r->device_ = device;
    r->set_ = protocolGlyphs(*r->font_, r->opt_.glyphs);
    if (r->set_.glyphs.empty()) return makeError("chart: " + r->font_->fileName() + " has none of the glyphs '" + r->opt_.glyphs + "'.");
    // Per size: the atlas baseline first (bench divides by it), then every variant.
    int baseline = -1;
    for (std::size_t i = 0; i < r->opt_.variants.size(); ++i)
        if (isBaseline(r->opt_.variants[i]) && baseline < 0) baseline = static_cast<int>(i);
    for (double s : r->opt_.sizesPx) {
        r->steps_.push_back({baseline, s});
        for (std::size_t i = 0; i < r->opt_.variants.size(); ++i)
            if (static_cast<int>(i) != baseline) r->steps_.push_back({static_cast<int>(i), s});
    }
    std::string file = r->font_->fileName();
    r->quality_ = cli::reportEnvelope("quality", commandLine, file, face, device);
    r->bench_ = cli::reportEnvelope("bench", commandLine, file, face, device);
    r->bench_["target"] = {{"width", r->opt_.benchWidth}, {"height", r->opt_.benchHeight}, {"format", "RGBA8"}};
    r->bench_["inspector_quick_bench"] = {{"warmup", r->opt_.benchWarmup}, {"frames", r->opt_.benchFrames}, {"repeats", 1}};
    return r;
}

std::string ChartRun::currentLabel() const {
    if (done()) return "";
    const Step& s = steps_[next_];
    std::string label = s.variant < 0 ? "atlas baseline" : methodLabel(opt_.variants[s.variant].method, opt_.variants[s.variant].settings);
    char b[32];
    std::snprintf(b, sizeof b, " %g px", s.sizePx);
    return label + b;
}

MethodRenderer* ChartRun::rendererFor(int variant, Result<void>& made) {
    auto it = renderers_.find(variant);
    if (it != renderers_.end()) return it->second.get();
    ChartVariant v = variant < 0 ? ChartVariant{baselineMethod(), Settings{}} : opt_.variants[variant];
    auto r = createRenderer(v.method, v.settings);
    if (!r.ok()) {
        made = makeError(r.error());
        return nullptr;
    }
    return (renderers_[variant] = std::move(r.value())).get();
}

Result<double> ChartRun::timeDraws(MethodRenderer& r) {
    // As `bench`, one repeat of the panel's frames with no time budget.
    auto t = cli::timeDraws(r, benchTarget_, device_, opt_.benchWarmup, opt_.benchFrames, 1,
                            std::numeric_limits<double>::infinity());
    if (!t.ok()) return makeError(t.error());
    return cli::median(t.value().frameMs);
}

Result<void> ChartRun::run(const Step& s) {
    ChartVariant v = s.variant < 0 ? ChartVariant{baselineMethod(), Settings{}} : opt_.variants[s.variant];
    Result<void> made;
    MethodRenderer* r = rendererFor(s.variant, made);
    if (!r) return made;
    auto ok = benchTarget_.resize(opt_.benchWidth, opt_.benchHeight);
    if (!ok.ok()) return ok;
    nlohmann::json params = cli::paramsJson(v.method, v.settings);
    std::string label = methodLabel(v.method, v.settings);
    if (s.variant >= 0) {
        std::vector<uint32_t> glyphs;
        for (const auto& g : set_.glyphs) glyphs.push_back(g.glyph);
        auto fits = cli::checkAtlasLimit(v.method, v.settings, *font_, glyphs, s.sizePx);
        if (!fits.ok()) return fits;
        auto q = runQuality(*r, font_, set_, s.sizePx, refs_, qualityTarget_);
        if (!q.ok()) return makeError(q.error());
        nlohmann::json j;
        j["method"] = v.method;
        j["label"] = label;
        j["params"] = params;
        j["size_px"] = s.sizePx;
        j["glyph_count"] = static_cast<int>(q.value().glyphs.size());
        j["build_ms"] = q.value().stats.buildMs;
        j["gpu_bytes"] = q.value().stats.gpuBytes;
        j["rmse_mean"] = q.value().rmse.mean;
        j["rmse_var"] = q.value().rmse.variance;
        j["rmse_max"] = q.value().rmse.max;
        auto drawn = drawnCurvesFont(font_, q.value().stats);
        if (!drawn.ok()) return makeError(drawn.error());
        const Font& curves = *drawn.value();
        cli::addCurveApproximation(j, curveApproximation(curves, glyphs), s.sizePx);
        nlohmann::json per = nlohmann::json::array();
        for (const auto& g : q.value().glyphs) {
            nlohmann::json pg = {{"codepoint", static_cast<uint32_t>(g.glyph.codepoint)}, {"rmse", g.error.rmse}};
            cli::addCurveApproximation(pg, curveApproximation(curves, {g.glyph.glyph}), s.sizePx);
            per.push_back(pg);
        }
        j["per_glyph"] = per;
        nlohmann::json skipped = nlohmann::json::array();
        for (char32_t c : set_.skipped) skipped.push_back(encodeUtf8(c));
        j["skipped"] = skipped;
        quality_["results"].push_back(j);
    }
    auto scene = cli::benchScene(font_, s.sizePx, opt_.benchWidth, opt_.benchHeight);
    if (!scene.ok()) return makeError(scene.error());
    auto set = r->setScene(scene.value());
    if (!set.ok()) return set;
    auto med = timeDraws(*r);
    if (!med.ok()) return makeError(med.error());
    if (s.variant < 0 || isBaseline(v)) atlasMedianMs_.emplace(s.sizePx, med.value());
    MethodStats st = r->stats();
    nlohmann::json b;
    b["method"] = v.method;
    b["label"] = label;
    b["params"] = params;
    b["size_px"] = s.sizePx;
    b["glyph_count"] = st.glyphCount;
    b["draw_calls"] = st.drawCalls;
    b["build_ms"] = st.buildMs;
    b["gpu_bytes"] = st.gpuBytes;
    b["gpu_ms_median"] = med.value();
    b["frames"] = opt_.benchFrames;
    b["timer"] = device_.software ? "cpu-finish" : "gl-timer-query";
    b["relative_to_atlas"] = med.value() / atlasMedianMs_.at(s.sizePx);
    bench_["results"].push_back(b);
    return {};
}

bool ChartRun::step() {
    if (done()) return false;
    auto r = run(steps_[next_]);
    if (!r.ok()) {
        error_ = r.error();
        renderers_.clear();
        return false;
    }
    ++next_;
    if (done()) renderers_.clear();  // GL objects go now, on this thread
    return !done();
}

Result<RgbImage> ChartRun::chart(const Font& labelFont, const ChartStyle& style) const {
    std::vector<LoadedReport> reports(2);
    reports[0] = {"(inspector bench)", "bench", font_->fileName(), bench_};
    reports[1] = {"(inspector quality)", "quality", font_->fileName(), quality_};
    auto data = chartData(reports);
    if (!data.ok()) return makeError(data.error());
    return renderChart(data.value(), labelFont, style);
}

}  // namespace gs::inspector
