// InspectorApp's chart panel (issue 7): starts the quality + quick bench run (inspector_chart.h)
// from the panel's options, steps it one configuration a frame, turns the finished run into the
// chart texture the panel shows, and saves the chart with its reports.
#include "inspector_app.h"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "cli_args.h"
#include "image_io.h"
#include "panel_chart.h"

namespace gs::inspector {

// [SECTION] chart panel: a quality + quick bench run, one configuration a frame

void InspectorApp::startChart() {
    ui::ChartStatus& c = status_.chart;
    c.error.clear();
    c.savedTo.clear();
    ChartRunOptions o;
    for (const auto& m : methodList()) {
        if (!ui::chartMeasures(state_, m.id)) continue;
        // The parameters of the first shown pane that draws the method, else the defaults.
        ChartVariant v{m.id, Settings{}};
        for (int i = state_.paneCount - 1; i >= 0; --i)
            if (state_.panes[i].method == m.id) v.settings = state_.panes[i].settings;
        o.variants.push_back(v);
    }
    auto sizes = cli::parseNumberList("sizes", state_.chart.sizes, 4, 1024);
    if (!sizes.ok()) {
        c.error = sizes.error();
        return;
    }
    o.sizesPx = sizes.value();
    o.glyphs = state_.chart.glyphs;
    o.benchFrames = std::max(1, state_.chart.benchFrames);
    auto run = ChartRun::create(paneFont(0), state_.doc.face, o, device_, commandLine_ + "  (inspector chart panel)");
    if (!run.ok()) {
        c.error = run.error();
        return;
    }
    chartRun_ = std::move(run.value());
    c.running = true;
    c.stepsDone = 0;
    c.stepCount = chartRun_->stepCount();
    c.current = chartRun_->currentLabel();
    c.note = device_.software ? "bench: CPU time around draw + glFinish (software renderer), quick: " +
                                    std::to_string(o.benchFrames) + " frames"
                              : "bench: GL timer queries, quick: " + std::to_string(o.benchFrames) + " frames";
}

void InspectorApp::stepChart() {
    if (!chartRun_) return;
    ui::ChartStatus& c = status_.chart;
    chartRun_->step();
    c.stepsDone = chartRun_->stepsDone();
    c.current = chartRun_->currentLabel();
    if (!chartRun_->done()) return;
    c.running = false;
    if (!chartRun_->error().empty()) {
        c.error = chartRun_->error();
        chartRun_.reset();
        return;
    }
    if (!labelFont_) {
        auto f = Font::load(std::string(GS_SOURCE_DIR) + "/fonts/OpenSans-Regular.ttf");
        if (!f.ok()) {
            c.error = "chart labels: " + f.error();
            chartRun_.reset();
            return;
        }
        labelFont_ = f.value();
    }
    ChartStyle style;
    style.width = 1100;
    style.height = 480;
    auto img = chartRun_->chart(*labelFont_, style);
    chartQuality_ = chartRun_->quality();
    chartBench_ = chartRun_->bench();
    chartRun_.reset();
    if (!img.ok()) {
        c.error = img.error();
        return;
    }
    chartImage_ = std::move(img.value());
    chartTexture_ = makeTexture(GL_TEXTURE_2D);
    glTextureStorage2D(chartTexture_.get(), 1, GL_RGBA8, chartImage_.width, chartImage_.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(chartTexture_.get(), 0, 0, 0, chartImage_.width, chartImage_.height, GL_RGB, GL_UNSIGNED_BYTE,
                        chartImage_.pixels.data());
    glTextureParameteri(chartTexture_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(chartTexture_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    c.textureId = chartTexture_.get();
    c.width = chartImage_.width;
    c.height = chartImage_.height;
}

void InspectorApp::saveChart() {
    ui::ChartStatus& c = status_.chart;
    if (chartImage_.pixels.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(shotsDir_, ec);
    std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    std::string base = shotsDir_ + "/inspector-chart-" + stamp;
    auto w = writePng(base + ".png", chartImage_.width, chartImage_.height, 3, chartImage_.pixels);
    if (!w.ok()) {
        c.error = w.error();
        return;
    }
    // The reports beside it: `glyphscope chart BASE.bench.json BASE.quality.json` redraws it.
    std::ofstream(base + ".bench.json") << chartBench_.dump(2) << "\n";
    std::ofstream(base + ".quality.json") << chartQuality_.dump(2) << "\n";
    c.savedTo = base + ".png";
    note("saved " + c.savedTo);
}

}  // namespace gs::inspector
