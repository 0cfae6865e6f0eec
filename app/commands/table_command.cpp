// `table IN.json... [--format md|csv]`: the thesis-style tables from measured JSON, so RESULTS.md
// is generated, not typed: GPU time (7.1–7.3), RMSE mean (variance) (7.4–7.6), time relative to
// the atlas (8.1–8.3), each with the thesis's value beside ours where thesis-results.csv has it,
// and the stability tables (summary, motion RMSE per size, torture cases).
// [SECTION] index: thesis values · table printing · the tables of one font · stability tables · the command
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "chart_data.h"
#include "cli_args.h"
#include "commands.h"

namespace gs::cli {

namespace {

// [SECTION] thesis values
/// "SDF (64 × 64)" and "SDF (64x64)" → "sdf(64x64)".
std::string normaliseLabel(const std::string& label) {
    std::string s, times = "\xc3\x97";
    for (std::size_t i = 0; i < label.size(); ++i) {
        if (label.compare(i, times.size(), times) == 0) {
            s += 'x';
            i += times.size() - 1;
            continue;
        }
        char c = label[i];
        if (c == ' ') continue;
        s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return s;
}

/// Our font files → the thesis's names in thesis-results.csv (docs/protocols.md "Fonts").
std::string thesisFont(const std::string& file) {
    if (file == "OpenSans-Regular.ttf") return "OpenSans";
    if (file == "Blankenburg_UNZ1A.ttf") return "Canterbury";
    if (file == "EBGaramond-Initials.ttf") return "ElzevierCaps";
    return "";
}

struct ThesisValue {
    double value = 0, variance = -1;  // variance < 0: none given
};

class ThesisTable {
public:
    bool loaded = false;
    std::string path;

    Result<void> load(const std::string& file) {
        std::ifstream in(file);
        if (!in) return makeError(file + ": cannot be read.");
        path = file;
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#' || line.rfind("table,", 0) == 0) continue;
            auto f = splitList(line, ',');
            if (f.size() < 5) continue;
            ThesisValue v;
            try {
                v.value = std::stod(f[4]);
                if (f.size() > 5 && !f[5].empty()) v.variance = std::stod(f[5]);
            } catch (...) {
                return makeError(file + ": cannot read the number in line '" + line + "'.");
            }
            values_[{f[0], f[1], normaliseLabel(f[2]), std::stod(f[3])}] = v;
        }
        loaded = true;
        return {};
    }
    /// The thesis's figure for our label; perf rows of SDF/MSDF at 64 × 64 match the thesis's plain "SDF"/"MSDF".
    const ThesisValue* find(const std::string& table, const std::string& fontFile, const std::string& label, double size) const {
        std::string font = thesisFont(fontFile), n = normaliseLabel(label);
        if (font.empty()) return nullptr;
        auto it = values_.find({table, font, n, size});
        if (it != values_.end()) return &it->second;
        const std::string res64 = "(64x64)";
        if (table == "perf" && n.size() > res64.size() && n.compare(n.size() - res64.size(), res64.size(), res64) == 0) {
            it = values_.find({table, font, n.substr(0, n.size() - res64.size()), size});
            if (it != values_.end()) return &it->second;
        }
        return nullptr;
    }
    /// Table 8.x: the thesis's time over its pre-rasterized time at the same size.
    std::optional<double> ratio(const std::string& fontFile, const std::string& label, double size) const {
        const ThesisValue* v = find("perf", fontFile, label, size);
        const ThesisValue* atlas = find("perf", fontFile, "Pre-rasterized", size);
        if (!v || !atlas || atlas->value <= 0) return std::nullopt;
        return v->value / atlas->value;
    }

private:
    std::map<std::tuple<std::string, std::string, std::string, double>, ThesisValue> values_;
};

// [SECTION] a generic table, printed as Markdown or as long-format CSV rows
std::string num(double v) {
    char buf[32];
    if (!std::isfinite(v)) return "—";
    if (std::abs(v) >= 1000) std::snprintf(buf, sizeof buf, "%.0f", v);
    else std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

struct Cell {
    std::string text;  // Markdown
    std::optional<double> value, variance, thesis, thesisVariance;
};

struct Table {
    std::string id, title, note, font;
    std::vector<std::string> columns;     // headers after the label column
    std::vector<std::string> columnKeys;  // CSV: size or metric
    std::vector<std::pair<std::string, std::vector<Cell>>> rows;
};

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

void printMarkdown(std::ostream& out, const Table& t) {
    out << "### " << t.title << "\n\n";
    if (!t.note.empty()) out << t.note << "\n\n";
    out << "| Method |";
    for (const auto& c : t.columns) out << " " << c << " |";
    out << "\n|---|";
    for (std::size_t i = 0; i < t.columns.size(); ++i) out << "---:|";
    out << "\n";
    for (const auto& [label, cells] : t.rows) {
        out << "| " << label << " |";
        for (const auto& c : cells) out << " " << (c.text.empty() ? "—" : c.text) << " |";
        out << "\n";
    }
    out << "\n";
}

void printCsvRows(std::ostream& out, const Table& t) {
    auto opt = [](const std::optional<double>& v) {
        if (!v) return std::string();
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.6g", *v);
        return std::string(buf);
    };
    for (const auto& [label, cells] : t.rows)
        for (std::size_t i = 0; i < cells.size(); ++i) {
            const Cell& c = cells[i];
            if (!c.value && !c.thesis) continue;
            out << t.id << "," << csvField(t.font) << "," << csvField(label) << "," << csvField(t.columnKeys[i]) << ","
                << opt(c.value) << "," << opt(c.variance) << "," << opt(c.thesis) << "," << opt(c.thesisVariance) << "\n";
        }
}

// [SECTION] the tables of one font
struct FontReports {
    std::string font;
    std::vector<const LoadedReport*> reports;
};

std::vector<double> sizesOf(const FontReports& f, const std::string& kind) {
    std::set<double> s;
    for (const auto* r : f.reports)
        if (r->kind == kind)
            for (const auto& res : r->json["results"])
                if (res.contains("size_px") && res["size_px"].is_number()) s.insert(res["size_px"].get<double>());
    return {s.begin(), s.end()};
}

/// (variant key, size) → result, of one kind; the first of duplicates wins.
std::map<std::pair<std::string, double>, const nlohmann::json*> index(const FontReports& f, const std::string& kind,
                                                                      const std::string& test = "") {
    std::map<std::pair<std::string, double>, const nlohmann::json*> m;
    for (const auto* r : f.reports)
        if (r->kind == kind)
            for (const auto& res : r->json["results"]) {
                if (!test.empty() && res.value("test", std::string()) != test) continue;
                double size = res.contains("size_px") && res["size_px"].is_number() ? res["size_px"].get<double>() : 0.0;
                m.emplace(std::make_pair(variantKey(res), size), &res);
            }
    return m;
}

std::string sizeHeader(double s) { return num(s) + " px"; }

/// One row per variant, one cell per size from `cellOf(row, size)`; a row with no measured cell
/// is left out.
template <class CellOf>
void addRows(Table& t, const std::vector<VariantRow>& rows, const std::vector<double>& sizes, CellOf cellOf) {
    for (const auto& row : rows) {
        std::vector<Cell> cells;
        bool any = false;
        for (double s : sizes) {
            cells.push_back(cellOf(row, s));
            any = any || cells.back().value.has_value();
        }
        if (any) t.rows.push_back({row.label, cells});
    }
}

Table perfTable(const FontReports& f, const std::vector<VariantRow>& rows, const ThesisTable& thesis, bool ratio) {
    Table t;
    t.font = f.font;
    t.id = ratio ? "ratio" : "perf";
    std::vector<double> sizes = sizesOf(f, "bench");
    std::reverse(sizes.begin(), sizes.end());  // the thesis's order: 192 px first
    auto idx = index(f, "bench");
    std::string device;
    for (const auto* r : f.reports)
        if (r->kind == "bench" && device.empty()) device = r->json["device"].value("renderer", std::string());
    if (ratio) {
        t.title = "GPU time relative to the atlas (as thesis Tables 8.1–8.3), " + f.font;
        t.note = "Our median frame time ÷ the atlas's (`atlas.px=auto`) in the same run on " + device +
                 (thesis.loaded ? "; after the slash, the thesis's ratio of its averages (GTX 1070)." : ".");
    } else {
        t.title = "GPU time per frame in ms (as thesis Tables 7.1–7.3), " + f.font;
        t.note = "Mean of the timed frames on " + device + " (2000×1000 page, one draw call)" +
                 (thesis.loaded ? "; after the slash, the thesis's average (GTX 1070)." : ".");
    }
    for (double s : sizes) {
        int glyphs = 0;
        for (const auto& row : rows) {
            auto it = idx.find({row.key, s});
            if (it != idx.end() && it->second->contains("glyph_count")) {
                glyphs = (*it->second)["glyph_count"].get<int>();
                break;
            }
        }
        t.columns.push_back(sizeHeader(s) + " (" + std::to_string(glyphs) + " glyphs)");
        t.columnKeys.push_back(num(s));
    }
    addRows(t, rows, sizes, [&](const VariantRow& row, double s) {
        Cell c;
        auto it = idx.find({row.key, s});
        if (it != idx.end()) {
            const char* field = ratio ? "relative_to_atlas" : "gpu_ms_mean";
            if (it->second->contains(field)) c.value = (*it->second)[field].get<double>();
        }
        // Only the default variant of a label stands for the thesis's row.
        if (row.defaults && ratio) c.thesis = thesis.ratio(f.font, row.baseLabel, s);
        const ThesisValue* v = row.defaults && !ratio ? thesis.find("perf", f.font, row.baseLabel, s) : nullptr;
        if (v) c.thesis = v->value;
        if (c.value) c.text = num(*c.value);
        if (c.thesis) c.text += (c.value ? " / " : "— / ") + num(*c.thesis);
        return c;
    });
    return t;
}

Table rmseTable(const FontReports& f, const std::vector<VariantRow>& rows, const ThesisTable& thesis) {
    Table t;
    t.font = f.font;
    t.id = "rmse";
    t.title = "RMSE in grey levels, mean (variance) over the glyph set (as thesis Tables 7.4–7.6), " + f.font;
    std::string device;
    for (const auto* r : f.reports)
        if (r->kind == "quality" && device.empty()) device = r->json["device"].value("renderer", std::string());
    t.note = "Against the exact area coverage, each glyph alone at an integer origin, on " + device +
             (thesis.loaded ? "; after the slash, the thesis's figure." : ".");
    std::vector<double> sizes = sizesOf(f, "quality");
    auto idx = index(f, "quality");
    for (double s : sizes) {
        t.columns.push_back(sizeHeader(s));
        t.columnKeys.push_back(num(s));
    }
    addRows(t, rows, sizes, [&](const VariantRow& row, double s) {
        Cell c;
        auto it = idx.find({row.key, s});
        if (it != idx.end() && it->second->contains("rmse_mean")) {
            c.value = (*it->second)["rmse_mean"].get<double>();
            c.variance = (*it->second).value("rmse_var", 0.0);
            c.text = num(*c.value) + " (" + num(*c.variance) + ")";
        }
        if (const ThesisValue* v = row.defaults ? thesis.find("rmse", f.font, row.baseLabel, s) : nullptr) {
            c.thesis = v->value;
            if (v->variance >= 0) c.thesisVariance = v->variance;
            c.text += (c.value ? " / " : "— / ") + num(v->value) + (v->variance >= 0 ? " (" + num(v->variance) + ")" : "");
        }
        return c;
    });
    return t;
}

// [SECTION] stability tables
std::vector<Table> stabilityTables(const FontReports& f, const std::vector<VariantRow>& rows) {
    std::vector<Table> out;
    std::map<std::string, std::vector<const nlohmann::json*>> byKey;
    std::vector<std::string> cases;
    std::set<double> motionSizes;
    for (const auto* r : f.reports)
        if (r->kind == "stability")
            for (const auto& res : r->json["results"]) {
                byKey[variantKey(res)].push_back(&res);
                if (res.value("test", std::string()) == "torture") {
                    std::string c = res.value("case", std::string());
                    if (std::find(cases.begin(), cases.end(), c) == cases.end()) cases.push_back(c);
                }
                if (res.value("test", std::string()) == "summary")
                    for (const auto& m : res["motion"]) motionSizes.insert(m["size_px"].get<double>());
            }
    auto mean = [](const std::vector<double>& v) {
        double s = 0;
        for (double x : v) s += x;
        return v.empty() ? NAN : s / static_cast<double>(v.size());
    };
    auto valueCell = [](double v, const std::string& text = "") {
        Cell c;
        if (std::isfinite(v)) c.value = v;
        c.text = text.empty() ? num(v) : text;
        return c;
    };

    Table s;
    s.font = f.font;
    s.id = "stability";
    s.title = "Stability: where each method fails, " + f.font;
    s.note = "RMSE in grey levels against the exact reference of the same transform, averaged over the sizes measured. "
             "Shimmer: 16 sub-pixel offsets (spread = max − min RMSE; ink = (max − min) ink ÷ reference ink). Scale: "
             "the size of lowest RMSE, and the size above it where RMSE first exceeds 2 / 5 / 10 grey levels (— never "
             "up to 2000 px). Corner: an em of 20,000 px. Torture: mean over the synthetic cases. Counts are totals "
             "over every test (holes: pixels more than 1 px inside drawn below half coverage).";
    s.columns = {"Shimmer", "Shimmer spread", "Ink spread %", "Rotation", "Tilt", "Scale best px (RMSE)", "Exceeds 2 / 5 / 10 at px",
                 "Corner", "Torture", "Speckles", "Holes", "NaNs"};
    s.columnKeys = {"shimmer_rmse", "shimmer_spread", "ink_spread_pct", "rotation_rmse", "tilt_rmse", "scale_best_px",
                    "scale_exceeds_2_px", "magnify_rmse", "torture_rmse", "speckles", "holes", "nans"};
    Table motion;
    motion.font = f.font;
    motion.id = "motion";
    motion.title = "RMSE under motion per size (mean of shimmer, rotation and tilt; the chart's right panel), " + f.font;
    for (double sz : motionSizes) {
        motion.columns.push_back(sizeHeader(sz));
        motion.columnKeys.push_back(num(sz));
    }
    Table torture;
    torture.font = f.font;
    torture.id = "torture";
    torture.title = "Torture outlines: RMSE (speckles, holes) at 16 and 48 px per em, " + f.font;
    torture.columns = cases;
    torture.columnKeys = cases;

    for (const auto& row : rows) {
        auto it = byKey.find(row.key);
        if (it == byKey.end()) continue;
        std::map<std::string, std::vector<double>> rmse;
        double shimmerSpread = NAN, inkSpread = NAN;
        const nlohmann::json *scale = nullptr, *magnify = nullptr, *summary = nullptr;
        std::map<std::string, const nlohmann::json*> tortureByCase;
        for (const auto* r : it->second) {
            std::string test = r->value("test", std::string());
            if (r->contains("failure")) continue;
            if (r->contains("rmse_mean") && test != "scale") rmse[test].push_back((*r)["rmse_mean"].get<double>());
            if (test == "shimmer") {
                double sp = (*r)["rmse_spread"].get<double>(), ink = 100.0 * r->value("ink_spread", 0.0);
                shimmerSpread = std::isfinite(shimmerSpread) ? std::max(shimmerSpread, sp) : sp;
                inkSpread = std::isfinite(inkSpread) ? std::max(inkSpread, ink) : ink;
            }
            if (test == "scale") scale = r;
            if (test == "magnify") magnify = r;
            if (test == "summary") summary = r;
            if (test == "torture") tortureByCase[r->value("case", std::string())] = r;
        }
        std::vector<Cell> cells;
        cells.push_back(valueCell(mean(rmse["shimmer"])));
        cells.push_back(valueCell(shimmerSpread));
        cells.push_back(valueCell(inkSpread));
        cells.push_back(valueCell(mean(rmse["rotation"])));
        cells.push_back(valueCell(mean(rmse["tilt"])));
        if (scale && scale->contains("best_size_px")) {
            double best = (*scale)["best_size_px"].get<double>();
            cells.push_back(valueCell(best, num(best) + " (" + num((*scale)["best_rmse"].get<double>()) + ")"));
            std::string text;
            std::optional<double> first;
            for (const auto& c : (*scale)["crossings"]) {
                std::string v = c["never_below"].get<bool>() ? "never below" : c["up_px"].is_null() ? "—" : num(c["up_px"].get<double>());
                if (!first && c["up_px"].is_number()) first = c["up_px"].get<double>();
                text += (text.empty() ? "" : " / ") + v;
            }
            Cell c;
            c.text = text;
            c.value = first;
            cells.push_back(c);
        } else {
            cells.push_back({});
            cells.push_back({});
        }
        cells.push_back(magnify && magnify->contains("rmse_mean") ? valueCell((*magnify)["rmse_mean"].get<double>()) : Cell{});
        cells.push_back(valueCell(mean(rmse["torture"])));
        for (const char* k : {"speckles", "holes", "nans"})
            cells.push_back(summary ? valueCell(summary->value(k, 0), std::to_string(summary->value(k, 0))) : Cell{});
        s.rows.push_back({row.label, cells});

        if (summary) {
            std::vector<Cell> mc;
            for (double sz : motionSizes) {
                Cell c;
                for (const auto& m : (*summary)["motion"])
                    if (m["size_px"].get<double>() == sz) c = valueCell(m["motion_rmse"].get<double>());
                mc.push_back(c);
            }
            motion.rows.push_back({row.label, mc});
        }
        if (!tortureByCase.empty()) {
            std::vector<Cell> tc;
            for (const auto& name : cases) {
                auto t = tortureByCase.find(name);
                if (t == tortureByCase.end() || !t->second->contains("rmse_mean")) {
                    tc.push_back({});
                    continue;
                }
                const nlohmann::json& r = *t->second;
                std::string text = num(r["rmse_mean"].get<double>());
                int sp = r.value("speckles", 0), ho = r.value("holes", 0);
                if (sp || ho) text += " (" + std::to_string(sp) + ", " + std::to_string(ho) + ")";
                tc.push_back(valueCell(r["rmse_mean"].get<double>(), text));
            }
            torture.rows.push_back({row.label, tc});
        }
    }
    out.push_back(s);
    if (!motion.rows.empty()) out.push_back(motion);
    if (!torture.rows.empty()) out.push_back(torture);
    return out;
}

}  // namespace

// [SECTION] the command
int runTable(const std::vector<std::string>& argv, const std::string&) {
    auto args = parseArgs(argv, {"--format", "--thesis", "--out", "--tables"});
    if (!args.ok()) return fail(kExitUsage, args.error());
    const Args& a = args.value();
    if (a.positional.empty()) return fail(kExitUsage, "table: give the bench, quality or stability JSON files.");
    std::string format = a.get("--format", "md");
    if (format != "md" && format != "csv") return fail(kExitUsage, "--format: expected md or csv, not '" + format + "'.");
    std::set<std::string> wanted = {"perf", "ratio", "rmse", "stability"};
    if (a.has("--tables")) {
        wanted.clear();
        for (const auto& t : splitList(a.get("--tables"))) {
            if (t != "perf" && t != "ratio" && t != "rmse" && t != "stability")
                return fail(kExitUsage, "--tables: unknown table '" + t + "' (perf, ratio, rmse, stability).");
            wanted.insert(t);
        }
    }
    ThesisTable thesis;
    std::string thesisPath = a.get("--thesis", std::string(GS_SOURCE_DIR) + "/docs/thesis-results.csv");
    if (a.has("--thesis") || std::ifstream(thesisPath).good()) {
        auto ok = thesis.load(thesisPath);
        if (!ok.ok()) return fail(kExitRuntime, ok.error());
    }
    std::vector<LoadedReport> reports;
    for (const auto& path : a.positional) {
        auto r = loadReport(path);
        if (!r.ok()) return fail(kExitUsage, r.error());
        reports.push_back(std::move(r.value()));
    }
    std::vector<FontReports> fonts;
    for (const auto& r : reports) {
        auto it = std::find_if(fonts.begin(), fonts.end(), [&](const FontReports& f) { return f.font == r.font; });
        if (it == fonts.end()) fonts.push_back({r.font, {}}), it = fonts.end() - 1;
        it->reports.push_back(&r);
    }
    std::vector<Table> tables;
    for (const auto& f : fonts) {
        auto rows = variantRows(f.reports);
        auto has = [&](const char* kind) {
            return std::any_of(f.reports.begin(), f.reports.end(), [&](const LoadedReport* r) { return r->kind == kind; });
        };
        if (has("bench") && wanted.count("perf")) tables.push_back(perfTable(f, rows, thesis, false));
        if (has("quality") && wanted.count("rmse")) tables.push_back(rmseTable(f, rows, thesis));
        if (has("bench") && wanted.count("ratio")) tables.push_back(perfTable(f, rows, thesis, true));
        if (has("stability") && wanted.count("stability"))
            for (auto& t : stabilityTables(f, rows)) tables.push_back(std::move(t));
    }
    std::ostringstream out;
    if (format == "csv") out << "table,font,label,column,value,variance,thesis,thesis_variance\n";
    for (const auto& t : tables) {
        if (format == "md") printMarkdown(out, t);
        else printCsvRows(out, t);
    }
    if (a.has("--out")) {
        std::ofstream file(a.get("--out"));
        if (!(file << out.str())) return fail(kExitRuntime, a.get("--out") + ": cannot be written.");
    } else {
        std::cout << out.str();
    }
    return kExitOk;
}

}  // namespace gs::cli
