// The inspector's chart panel run (issue 7): quality (docs/protocols.md's RMSE protocol) and a quick
// bench for the current font over chosen method variants and sizes, one configuration
// (variant, size) per frame on the GL thread, into the same JSON as `glyphscope quality` and
// `glyphscope bench`, then the chart of app/commands/chart.h from them. No ImGui and no window here.
#pragma once
#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "chart.h"
#include "gl_context.h"
#include "gl_objects.h"
#include "quality_runner.h"

namespace gs::inspector {

struct ChartVariant {
    std::string method;
    Settings settings;
};

struct ChartRunOptions {
    std::vector<ChartVariant> variants;  // quality and bench for each; the atlas baseline is benched anyway
    std::vector<double> sizesPx{12, 24, 48, 96, 192};
    std::string glyphs;                  // protocolGlyphs' spec: "" (the protocol's set), "ascii", "caps", a string
    int benchWidth = 2000, benchHeight = 1000;
    int benchWarmup = 3, benchFrames = 20;  // a quick bench: `glyphscope bench` defaults to 20 + 200, 3 repeats
};

class ChartRun {
public:
    /// Checks the options against the font (glyph set, sizes); no GL work yet.
    static Result<std::unique_ptr<ChartRun>> create(std::shared_ptr<const Font> font, int face, ChartRunOptions options,
                                                    const DeviceInfo& device, const std::string& commandLine);
    /// Runs the next configuration (GL thread); false once all are done or one failed.
    bool step();
    bool done() const { return next_ >= steps_.size() || !error_.empty(); }
    const std::string& error() const { return error_; }
    int stepsDone() const { return static_cast<int>(next_); }
    int stepCount() const { return static_cast<int>(steps_.size()); }
    /// What the next step measures, e.g. "Slug 48 px".
    std::string currentLabel() const;
    const nlohmann::json& quality() const { return quality_; }
    const nlohmann::json& bench() const { return bench_; }
    /// The chart of what is measured so far, as `glyphscope chart` draws it from quality() and
    /// bench() (the motion panel says no stability report was given).
    Result<RgbImage> chart(const Font& labelFont, const ChartStyle& style) const;

private:
    struct Step {
        int variant = -1;  // -1: the atlas baseline (bench only)
        double sizePx = 0;
    };
    Result<void> run(const Step& s);
    Result<double> timeDraws(MethodRenderer& r);
    MethodRenderer* rendererFor(int variant, Result<void>& made);

    std::shared_ptr<const Font> font_;
    ChartRunOptions opt_;
    DeviceInfo device_;
    GlyphSet set_;
    std::vector<Step> steps_;
    std::size_t next_ = 0;
    std::string error_;
    std::map<int, std::unique_ptr<MethodRenderer>> renderers_;
    std::map<double, double> atlasMedianMs_;
    ReferenceCache refs_;
    OffscreenTarget qualityTarget_, benchTarget_;
    nlohmann::json quality_, bench_;
};

}  // namespace gs::inspector
