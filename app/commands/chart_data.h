// Measured JSON (kinds bench, quality, stability) read back for `chart` and `table`: report
// loading, one row per method variant with a unique label, and the chart's point series.
// It draws nothing (chart.h) and formats no tables (table_command.cpp).
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "result.h"

namespace gs {

struct LoadedReport {
    std::string path;
    std::string kind;  // "bench" | "quality" | "stability"
    std::string font;  // file name, as the report names it
    nlohmann::json json;
};

/// Reads a report; the error names the file (unreadable, not JSON, no known kind).
Result<LoadedReport> loadReport(const std::string& path);

/// A method variant across reports: the method id and its parameters identify it.
std::string variantKey(const nlohmann::json& result);

struct VariantRow {
    std::string key, method;
    std::string label;      // unique: same-labelled variants get the parameters that tell them apart,
                            // except the one whose differing parameters are all at their defaults
    std::string baseLabel;  // the report's label (methodLabel), for matching the thesis's rows
    bool defaults = true;   // false for the non-default variants of a shared label (not the thesis's)
};
/// The variants of the given reports in first-seen order (bench, then quality, then stability rows).
std::vector<VariantRow> variantRows(const std::vector<const LoadedReport*>& reports);

struct ChartPoint {
    double sizePx = 0;
    double timeRatio = 0;  // bench relative_to_atlas
    double error = 0;      // quality rmse_mean, or stability motion_rmse
};
struct ChartSeries {
    std::string label;
    int colour = 0;                  // the variant's index: the same colour in every panel
    std::vector<ChartPoint> points;  // by size
};
struct ChartData {
    std::string font, device;
    std::vector<ChartSeries> staticError;  // quality RMSE against GPU time
    std::vector<ChartSeries> motionError;  // stability motion RMSE against GPU time
    bool haveQuality = false, haveStability = false;
};

/// Joins one font's bench with its quality and stability reports by variant and size; the error
/// says what is missing (no bench) or mixed (several fonts).
Result<ChartData> chartData(const std::vector<LoadedReport>& reports);

}  // namespace gs
