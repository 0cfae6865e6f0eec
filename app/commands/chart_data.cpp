#include "chart_data.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>

#include "settings.h"

namespace gs {

Result<LoadedReport> loadReport(const std::string& path) {
    std::ifstream in(path);
    if (!in) return makeError(path + ": cannot be read.");
    LoadedReport r;
    r.path = path;
    r.json = nlohmann::json::parse(in, nullptr, false);
    if (r.json.is_discarded() || !r.json.is_object()) return makeError(path + ": is not a JSON object.");
    r.kind = r.json.value("kind", std::string());
    if (r.kind != "bench" && r.kind != "quality" && r.kind != "stability")
        return makeError(path + ": kind '" + r.kind + "' is not bench, quality or stability.");
    r.font = r.json.value("font", std::string());
    if (!r.json.contains("results") || !r.json["results"].is_array()) return makeError(path + ": has no results array.");
    return r;
}

std::string variantKey(const nlohmann::json& result) {
    return result.value("method", std::string()) + " " + result.value("params", nlohmann::json::object()).dump();
}

namespace {

/// Whether a JSON parameter value equals the registry's default for `key` (numbers compared as numbers).
bool isDefault(const std::string& key, const nlohmann::json& v) {
    const ParamSpec* spec = findParam(key);
    if (!spec) return false;
    if (v.is_number()) {
        double d = 0;
        const std::string& t = spec->defaultValue;
        auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), d);
        return ec == std::errc() && ptr == t.data() + t.size() && d == v.get<double>();
    }
    return v.is_string() && v.get<std::string>() == spec->defaultValue;
}

}  // namespace

std::vector<VariantRow> variantRows(const std::vector<const LoadedReport*>& reports) {
    std::vector<VariantRow> rows;
    std::map<std::string, nlohmann::json> params;
    std::set<std::string> seen;
    for (const char* kind : {"bench", "quality", "stability"})
        for (const LoadedReport* rep : reports) {
            if (rep->kind != kind) continue;
            for (const auto& r : rep->json["results"]) {
                std::string key = variantKey(r);
                if (!seen.insert(key).second) continue;
                std::string label = r.value("label", r.value("method", std::string()));
                rows.push_back({key, r.value("method", std::string()), label, label});
                params[key] = r.value("params", nlohmann::json::object());
            }
        }
    // Variants that share a label get the parameter values that tell them apart.
    std::map<std::string, std::vector<std::size_t>> byLabel;
    for (std::size_t i = 0; i < rows.size(); ++i) byLabel[rows[i].label].push_back(i);
    for (auto& [label, idx] : byLabel) {
        if (idx.size() < 2) continue;
        std::set<std::string> differing;
        for (std::size_t i : idx)
            for (const auto& [k, v] : params[rows[i].key].items())
                for (std::size_t j : idx)
                    if (!params[rows[j].key].contains(k) || params[rows[j].key][k] != v) differing.insert(k);
        for (std::size_t i : idx) {
            std::string extra;
            bool defaults = true;
            for (const auto& k : differing) {
                const auto& p = params[rows[i].key];
                if (!p.contains(k)) continue;
                defaults = defaults && isDefault(k, p[k]);
                std::string v = p[k].is_string() ? p[k].get<std::string>() : p[k].dump();
                extra += (extra.empty() ? "" : ", ") + k + "=" + v;
            }
            rows[i].defaults = defaults;
            if (!defaults && !extra.empty()) rows[i].label += " [" + extra + "]";
        }
    }
    return rows;
}

Result<ChartData> chartData(const std::vector<LoadedReport>& reports) {
    ChartData d;
    std::vector<const LoadedReport*> all;
    for (const auto& r : reports) {
        if (d.font.empty()) d.font = r.font;
        if (r.font != d.font)
            return makeError("chart: one font per chart, but " + r.path + " is for " + r.font + " and another input for " + d.font + ".");
        all.push_back(&r);
    }
    // bench: time ratio per (variant, size); the x of every point.
    std::map<std::string, std::map<double, double>> ratio, rmse, motion;
    for (const auto& r : reports) {
        for (const auto& res : r.json["results"]) {
            std::string key = variantKey(res);
            if (r.kind == "bench" && res.contains("relative_to_atlas")) {
                ratio[key][res["size_px"].get<double>()] = res["relative_to_atlas"].get<double>();
                if (d.device.empty() && r.json.contains("device")) d.device = r.json["device"].value("renderer", std::string());
            }
            if (r.kind == "quality" && res.contains("rmse_mean")) {
                rmse[key][res["size_px"].get<double>()] = res["rmse_mean"].get<double>();
                d.haveQuality = true;
            }
            if (r.kind == "stability" && res.value("test", std::string()) == "summary")
                for (const auto& m : res["motion"]) {
                    motion[key][m["size_px"].get<double>()] = m["motion_rmse"].get<double>();
                    d.haveStability = true;
                }
        }
    }
    if (ratio.empty()) return makeError("chart: needs a bench report (GPU time is one axis); none of the inputs is one.");
    using ByVariant = std::map<std::string, std::map<double, double>>;
    const std::vector<std::pair<ByVariant*, std::vector<ChartSeries>*>> panels = {{&rmse, &d.staticError},
                                                                                 {&motion, &d.motionError}};
    int colour = 0;
    for (const auto& row : variantRows(all)) {
        auto rt = ratio.find(row.key);
        if (rt == ratio.end()) continue;
        for (auto [source, target] : panels) {
            auto e = source->find(row.key);
            if (e == source->end()) continue;
            ChartSeries s{row.label, colour, {}};
            for (const auto& [size, x] : rt->second) {
                auto y = e->second.find(size);
                if (y != e->second.end() && x > 0 && y->second >= 0) s.points.push_back({size, x, y->second});
            }
            if (!s.points.empty()) target->push_back(s);
        }
        ++colour;
    }
    return d;
}

}  // namespace gs
