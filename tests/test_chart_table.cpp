// `chart` and `table` end to end through the glyphscope binary, on the hand-written reports in
// tests/data/measure_*.json (two methods, two sizes; known numbers): the PNG's size and the
// series colours where the panels and the legend are, and the tables' rows with the thesis's
// values beside ours (tests/data/measure_thesis.csv).
#include <gtest/gtest.h>

#include <iterator>
#include <sstream>
#include <string>

#include "cli_test_helpers.h"

namespace {

const std::string kData = std::string(GS_SOURCE_DIR) + "/tests/data/";
const std::string kReports = kData + "measure_bench.json " + kData + "measure_quality.json " + kData + "measure_stability.json";

using gs::test::readFile;

// `glyphscope` with `args`; its exit code.
int run(const std::string& args) { return gs::test::runBinary("glyphscope", args).code; }

uint32_t bigEndian(const std::string& s, std::size_t at) {
    uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<uint8_t>(s[at + i]);
    return v;
}

struct Ppm {
    int width = 0, height = 0;
    std::string pixels;
    int count(int x0, int x1, uint8_t r, uint8_t g, uint8_t b) const {
        int n = 0;
        for (int y = 0; y < height; ++y)
            for (int x = x0; x < x1; ++x) {
                std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
                n += static_cast<uint8_t>(pixels[i]) == r && static_cast<uint8_t>(pixels[i + 1]) == g &&
                     static_cast<uint8_t>(pixels[i + 2]) == b;
            }
        return n;
    }
};

Ppm readPpm(const std::string& path) {
    std::istringstream in(readFile(path));
    Ppm p;
    std::string magic;
    int maxval = 0;
    in >> magic >> p.width >> p.height >> maxval;
    in.get();
    if (magic != "P6" || maxval != 255) return {};
    p.pixels.assign(std::istreambuf_iterator<char>(in), {});
    if (p.pixels.size() != static_cast<std::size_t>(p.width) * p.height * 3) return {};
    return p;
}

}  // namespace

TEST(ChartCommand, WritesAPngOfTheAskedSize) {
    std::string out = std::string(GS_BINARY_DIR) + "/test_chart.png";
    ASSERT_EQ(run("chart " + kReports + " --width 1200 --height 600 --out " + out), 0);
    std::string png = readFile(out);
    ASSERT_GT(png.size(), 33u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(png.substr(12, 4), "IHDR");
    EXPECT_EQ(bigEndian(png, 16), 1200u);
    EXPECT_EQ(bigEndian(png, 20), 600u);
    EXPECT_EQ(static_cast<uint8_t>(png[25]), 2);  // colour type 2: RGB
}

TEST(ChartCommand, DrawsEachSeriesInItsLegendColourInBothPanels) {
    // The same chart through OpenImageIO's PPM writer, to read pixels back without a PNG decoder.
    std::string out = std::string(GS_BINARY_DIR) + "/test_chart.ppm";
    ASSERT_EQ(run("chart " + kReports + " --width 1200 --height 600 --out " + out), 0);
    Ppm p = readPpm(out);
    ASSERT_EQ(p.width, 1200);
    ASSERT_EQ(p.height, 600);
    // Layout (chart.cpp): two panels of (1200 − 330) / 2 = 435 px, the legend from x = 890.
    const int panel = 435, legend = 890;
    // Series 0 (Pre-rasterized) is Tableau blue, series 1 (SDF) orange: marker interiors are exact.
    for (auto [r, g, b] : {std::tuple{31, 119, 180}, std::tuple{255, 127, 14}}) {
        EXPECT_GT(p.count(0, panel, r, g, b), 20) << r << "," << g << "," << b << " in the static panel";
        EXPECT_GT(p.count(panel, 2 * panel, r, g, b), 20) << r << "," << g << "," << b << " in the motion panel";
        EXPECT_GT(p.count(legend, p.width, r, g, b), 20) << r << "," << g << "," << b << " in the legend";
    }
    // The third colour (green) belongs to no series: the spread = 8 SDF has no bench point.
    EXPECT_EQ(p.count(0, p.width, 44, 160, 44), 0);
}

TEST(ChartCommand, RefusesMixedFontsAndInputsWithoutBench) {
    std::string other = std::string(GS_BINARY_DIR) + "/test_chart_other_font.json";
    std::string bench = readFile(kData + "measure_bench.json");
    auto at = bench.find("OpenSans-Regular.ttf");
    ASSERT_NE(at, std::string::npos);
    std::ofstream(other) << bench.replace(at, 20, "Blankenburg_UNZ1A.ttf");
    std::string out = std::string(GS_BINARY_DIR) + "/test_chart_refused.png";
    EXPECT_EQ(run("chart " + kData + "measure_quality.json " + other + " --out " + out), 2);
    EXPECT_EQ(run("chart " + kData + "measure_quality.json --out " + out), 2);
    EXPECT_EQ(run("chart " + kReports), 2);  // no --out
}

TEST(TableCommand, MarkdownHasTheThesisStyleRowsBesideTheThesis) {
    std::string out = std::string(GS_BINARY_DIR) + "/test_table.md";
    ASSERT_EQ(run("table " + kReports + " --thesis " + kData + "measure_thesis.csv --out " + out), 0);
    std::string md = readFile(out);
    // 7.1-style: ms, 192 → 12 order, glyph counts in the header, the thesis's average after the slash.
    EXPECT_NE(md.find("| Method | 48 px (1508 glyphs) | 24 px (6243 glyphs) |"), std::string::npos) << md;
    EXPECT_NE(md.find("| SDF (64 × 64) | 0.0208 / 0.0205 | 0.0275 / 0.0272 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| Pre-rasterized | 0.016 / 0.0162 | 0.025 / 0.0251 |"), std::string::npos) << md;
    // 7.4-style: mean (variance); "SDF (64x64)" in the thesis file matches our "SDF (64 × 64)".
    EXPECT_NE(md.find("| SDF (64 × 64) | 2.01 (0.563) / 2.29 (0.806) | 1.42 (0.195) / 1.37 (0.276) |"), std::string::npos) << md;
    // A second variant of the same label is named by its parameter and gets no thesis value.
    EXPECT_NE(md.find("| SDF (64 × 64) [sdf.spread=8] | 2.5 (0.7) | 1.9 (0.3) |"), std::string::npos) << md;
    // 8.1-style: our ratio to the atlas; the thesis's is 0.0205 / 0.0162 and 0.0272 / 0.0251.
    EXPECT_NE(md.find("| SDF (64 × 64) | 1.3 / 1.27 | 1.1 / 1.08 |"), std::string::npos) << md;
    // Stability: shimmer mean over 24 and 48 px (2.7, 1.8), spread, ink %, rotation, no tilt, scale, counts.
    EXPECT_NE(md.find("| SDF (64 × 64) | 2.25 | 1 | 0.6 | 1.12 | — | 48 (1.42) | 96.5 / 226 / 1700 | 57.1 | 17.1 | 3003 | 2901 | 0 |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| Pre-rasterized | 9 | 7.5 |"), std::string::npos) << md;  // motion RMSE per size
    EXPECT_NE(md.find("| SDF (64 × 64) | 17.1 (3, 1) |"), std::string::npos) << md;  // torture: rmse (speckles, holes)
}

TEST(TableCommand, CsvIsOneRowPerCellAndOptionsAreChecked) {
    std::string out = std::string(GS_BINARY_DIR) + "/test_table.csv";
    ASSERT_EQ(run("table " + kReports + " --format csv --tables rmse,ratio --thesis " + kData + "measure_thesis.csv --out " + out), 0);
    std::string csv = readFile(out);
    EXPECT_EQ(csv.rfind("table,font,label,column,value,variance,thesis,thesis_variance\n", 0), 0u);
    EXPECT_NE(csv.find("\nrmse,OpenSans-Regular.ttf,SDF (64 × 64),24,2.01,0.563,2.29,0.806\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\nratio,OpenSans-Regular.ttf,SDF (64 × 64),48,1.3,,1.26543,\n"), std::string::npos) << csv;
    EXPECT_EQ(csv.find("\nperf,"), std::string::npos);  // not asked for
    EXPECT_EQ(csv.find("\nstability,"), std::string::npos);
    EXPECT_EQ(run("table " + kReports + " --format html"), 2);
    EXPECT_EQ(run("table " + kReports + " --tables speed"), 2);
    EXPECT_EQ(run("table " + kReports + " --thesis " + kData + "no-such-file.csv"), 1);
}
