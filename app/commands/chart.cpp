// [SECTION] index: canvas primitives · text · axes · Pareto · panels · legend · renderChart
#include "chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "scene_reference.h"
#include "text_layout.h"

namespace gs {

using Rgb = std::array<uint8_t, 3>;

std::array<uint8_t, 3> chartColour(int index) {
    // Tableau 10 and two dark extras: distinct on white, and exact in the markers' interiors.
    static const Rgb palette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},
                                  {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
                                  {188, 189, 34}, {23, 190, 207}, {0, 0, 128},    {128, 0, 0}};
    const int n = static_cast<int>(sizeof palette / sizeof palette[0]);
    return palette[((index % n) + n) % n];
}

namespace {

// [SECTION] canvas primitives: coverage from the distance to the shape, blended over the pixel.
class Canvas {
public:
    Canvas(int w, int h) {
        img.width = w;
        img.height = h;
        img.pixels.assign(static_cast<std::size_t>(w) * h * 3, 255);
    }
    void blend(int x, int y, Rgb c, double a) {
        if (x < 0 || y < 0 || x >= img.width || y >= img.height || !(a > 0)) return;
        a = std::min(a, 1.0);
        uint8_t* p = &img.pixels[(static_cast<std::size_t>(y) * img.width + x) * 3];
        for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(std::lround(p[k] * (1.0 - a) + c[k] * a));
    }
    void fillRect(double x0, double y0, double x1, double y1, Rgb c) {
        for (int y = static_cast<int>(std::floor(y0)); y < static_cast<int>(std::ceil(y1)); ++y)
            for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x1)); ++x) {
                double cx = std::clamp(std::min(x + 1.0, x1) - std::max<double>(x, x0), 0.0, 1.0);
                double cy = std::clamp(std::min(y + 1.0, y1) - std::max<double>(y, y0), 0.0, 1.0);
                blend(x, y, c, cx * cy);
            }
    }
    /// A segment of `width` px with round caps.
    void line(Vec2 a, Vec2 b, double width, Rgb c) {
        double r = 0.5 * width;
        int x0 = static_cast<int>(std::floor(std::min(a.x, b.x) - r - 1)), x1 = static_cast<int>(std::ceil(std::max(a.x, b.x) + r + 1));
        int y0 = static_cast<int>(std::floor(std::min(a.y, b.y) - r - 1)), y1 = static_cast<int>(std::ceil(std::max(a.y, b.y) + r + 1));
        Vec2 d = b - a;
        double len2 = glm::dot(d, d);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                Vec2 p(x + 0.5, y + 0.5);
                double t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
                double dist = glm::length(p - (a + t * d));
                blend(x, y, c, std::clamp(r + 0.5 - dist, 0.0, 1.0));
            }
    }
    void dashed(Vec2 a, Vec2 b, double width, Rgb c, double dash = 6, double gap = 4) {
        double len = glm::length(b - a);
        if (len <= 0) return;
        Vec2 u = (b - a) / len;
        for (double s = 0; s < len; s += dash + gap) line(a + s * u, a + std::min(s + dash, len) * u, width, c);
    }
    void disc(Vec2 c, double r, Rgb col) {
        for (int y = static_cast<int>(std::floor(c.y - r - 1)); y <= static_cast<int>(std::ceil(c.y + r + 1)); ++y)
            for (int x = static_cast<int>(std::floor(c.x - r - 1)); x <= static_cast<int>(std::ceil(c.x + r + 1)); ++x)
                blend(x, y, col, std::clamp(r + 0.5 - glm::length(Vec2(x + 0.5, y + 0.5) - c), 0.0, 1.0));
    }
    /// Pixels whose centre lies between radii `rInner` and `rOuter` (both anti-aliased).
    void ring(Vec2 c, double rInner, double rOuter, Rgb col) {
        int x0 = static_cast<int>(std::floor(c.x - rOuter - 1)), x1 = static_cast<int>(std::ceil(c.x + rOuter + 1));
        int y0 = static_cast<int>(std::floor(c.y - rOuter - 1)), y1 = static_cast<int>(std::ceil(c.y + rOuter + 1));
        double mid = 0.5 * (rInner + rOuter), half = 0.5 * (rOuter - rInner);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                double d = glm::length(Vec2(x + 0.5, y + 0.5) - c);
                blend(x, y, col, std::clamp(half + 0.5 - std::abs(d - mid), 0.0, 1.0));
            }
    }
    RgbImage img;
};

// [SECTION] text: laid out by text_layout, covered exactly by the scene reference, blended.
enum class Align { Left, Centre, Right };

class TextPainter {
public:
    explicit TextPainter(const Font& f) : font_(f) {}
    double width(const std::string& text, double sizePx) const {
        auto l = layoutText(font_, decodeUtf8(text), sizePx, Vec2(0.0));
        return l.ok() ? l.value().extentRightPx : 0.0;
    }
    /// `anchor` is on the baseline; `vertical` text reads upwards (a y-axis label).
    void draw(Canvas& cv, const std::string& text, Vec2 anchor, double sizePx, Rgb colour, Align align,
              bool vertical = false) const {
        auto l = layoutText(font_, decodeUtf8(text), sizePx, Vec2(0.0));
        if (!l.ok() || l.value().glyphs.empty() || l.value().inkPx.empty()) return;
        double w = l.value().extentRightPx;
        double shift = align == Align::Left ? 0.0 : align == Align::Centre ? 0.5 * w : w;
        auto toCanvas = [&](Vec2 p) {
            Vec2 q(p.x - shift, p.y);
            return vertical ? anchor + Vec2(q.y, -q.x) : anchor + q;
        };
        Box ink = l.value().inkPx, box;
        for (Vec2 c : {ink.lo, ink.hi, Vec2(ink.lo.x, ink.hi.y), Vec2(ink.hi.x, ink.lo.y)}) box.add(toCanvas(c));
        int x0 = static_cast<int>(std::floor(box.lo.x)) - 1, y0 = static_cast<int>(std::floor(box.lo.y)) - 1;
        int W = static_cast<int>(std::ceil(box.hi.x)) + 1 - x0, H = static_cast<int>(std::ceil(box.hi.y)) + 1 - y0;
        CoverageImage cov(W, H);
        std::vector<PlacedOutline> placed;
        for (const auto& g : l.value().glyphs) placed.push_back({g.glyph, g.penPx});
        rasterizeScene(font_, placed, sizePx, [&](Vec2 p) { return toCanvas(p) - Vec2(x0, y0); }, 1.0, cov);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) cv.blend(x0 + x, y0 + y, colour, cov.at(x, y));
    }

private:
    const Font& font_;
};

// [SECTION] axes: log or linear, nice ticks.
struct Axis {
    bool log = true;
    double lo = 0, hi = 1;      // in value space (log10 when log)
    double px0 = 0, px1 = 1;    // screen positions of lo and hi
    double value(double v) const { return log ? std::log10(v) : v; }
    double map(double v) const { return px0 + (value(v) - lo) / (hi - lo) * (px1 - px0); }
    bool inside(double v) const {
        double t = value(v);
        return t >= lo - 1e-9 && t <= hi + 1e-9;
    }
};

/// Fits an axis to values (all > 0 when log); log when asked and the range spans more than 8×.
Axis fitAxis(const std::vector<double>& values, bool preferLog) {
    Axis a;
    double mn = 1e300, mx = -1e300;
    for (double v : values) mn = std::min(mn, v), mx = std::max(mx, v);
    if (values.empty()) mn = 1, mx = 10;
    a.log = preferLog && mn > 0 && mx / mn > 8;
    if (a.log) {
        double l0 = std::log10(mn), l1 = std::log10(mx);
        if (l1 - l0 < 0.3) l0 -= 0.15, l1 += 0.15;
        double pad = 0.06 * (l1 - l0);
        a.lo = l0 - pad;
        a.hi = l1 + pad;
    } else {
        double l0 = std::min(0.0, mn), l1 = mx > l0 ? mx : l0 + 1;
        a.lo = l0;
        a.hi = l1 + 0.06 * (l1 - l0);
    }
    return a;
}

std::vector<double> ticks(const Axis& a) {
    std::vector<double> t;
    if (a.log) {
        int d0 = static_cast<int>(std::floor(a.lo)), d1 = static_cast<int>(std::ceil(a.hi));
        std::vector<double> mant = d1 - d0 <= 3 ? std::vector<double>{1, 2, 5} : std::vector<double>{1};
        for (int d = d0; d <= d1; ++d)
            for (double m : mant) {
                double v = m * std::pow(10.0, d);
                if (a.inside(v)) t.push_back(v);
            }
        return t;
    }
    double span = a.hi - a.lo, raw = span / 6, mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
    for (double v = std::ceil(a.lo / step) * step; v <= a.hi + 1e-9; v += step) t.push_back(v);
    return t;
}

std::string tickText(double v, const char* suffix) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g%s", v, suffix);
    return buf;
}

double markerRadius(double sizePx) { return std::clamp(2.5 + 1.1 * std::log2(std::max(sizePx, 1.0) / 6.0), 2.5, 9.0); }

// [SECTION] panels
struct PanelText {
    std::string title, yLabel, empty;
};

void drawPanel(Canvas& cv, const TextPainter& text, double x0, double y0, double w, double h,
               const std::vector<ChartSeries>& series, Axis xa, const PanelText& pt) {
    const Rgb black{0, 0, 0}, grid{225, 225, 225}, grey{90, 90, 90};
    const double left = x0 + 78, right = x0 + w - 16, top = y0 + 42, bottom = y0 + h - 62;
    text.draw(cv, pt.title, Vec2(0.5 * (left + right), y0 + 24), 16, black, Align::Centre);
    std::vector<double> ys;
    for (const auto& s : series)
        for (const auto& p : s.points) ys.push_back(p.error);
    Axis ya = fitAxis(ys, true);
    xa.px0 = left;
    xa.px1 = right;
    ya.px0 = bottom;
    ya.px1 = top;
    for (double t : ticks(xa)) {
        double x = xa.map(t);
        cv.line(Vec2(x, top), Vec2(x, bottom), 1, grid);
        cv.line(Vec2(x, bottom), Vec2(x, bottom + 5), 1, black);
        text.draw(cv, tickText(t, "×"), Vec2(x, bottom + 21), 12, grey, Align::Centre);
    }
    for (double t : ticks(ya)) {
        double y = ya.map(t);
        cv.line(Vec2(left, y), Vec2(right, y), 1, grid);
        cv.line(Vec2(left - 5, y), Vec2(left, y), 1, black);
        text.draw(cv, tickText(t, ""), Vec2(left - 8, y + 4), 12, grey, Align::Right);
    }
    cv.line(Vec2(left, top), Vec2(left, bottom), 1.2, black);
    cv.line(Vec2(left, bottom), Vec2(right, bottom), 1.2, black);
    text.draw(cv, "GPU time relative to the atlas (same run, log scale)", Vec2(0.5 * (left + right), bottom + 46), 13, black,
              Align::Centre);
    text.draw(cv, pt.yLabel + (ya.log ? " (log scale)" : ""), Vec2(x0 + 22, 0.5 * (top + bottom)), 13, black, Align::Centre, true);
    if (series.empty()) {
        text.draw(cv, pt.empty, Vec2(0.5 * (left + right), 0.5 * (top + bottom)), 14, grey, Align::Centre);
        return;
    }
    auto at = [&](const ChartPoint& p) { return Vec2(xa.map(p.timeRatio), ya.map(p.error)); };
    // Each size's Pareto front (the points no method at that size beats on both axes), joined left
    // to right: sizes are different work, so one front across them would compare unlike things.
    auto pareto = paretoAtSize(series);
    std::map<double, std::vector<ChartPoint>> fronts;
    for (std::size_t si = 0; si < series.size(); ++si)
        for (std::size_t i = 0; i < series[si].points.size(); ++i)
            if (pareto[si][i]) fronts[series[si].points[i].sizePx].push_back(series[si].points[i]);
    for (auto& [size, front] : fronts) {
        std::sort(front.begin(), front.end(), [](const ChartPoint& a, const ChartPoint& b) { return a.timeRatio < b.timeRatio; });
        for (std::size_t i = 1; i < front.size(); ++i) cv.dashed(at(front[i - 1]), at(front[i]), 1.5, grey);
    }
    for (const auto& s : series)
        for (std::size_t i = 1; i < s.points.size(); ++i) cv.line(at(s.points[i - 1]), at(s.points[i]), 2, chartColour(s.colour));
    for (std::size_t si = 0; si < series.size(); ++si)
        for (std::size_t i = 0; i < series[si].points.size(); ++i) {
            const ChartPoint& p = series[si].points[i];
            double r = markerRadius(p.sizePx);
            if (pareto[si][i]) cv.ring(at(p), r + 2.0, r + 3.6, black);
            cv.disc(at(p), r, chartColour(series[si].colour));
        }
}

// [SECTION] legend
void drawLegend(Canvas& cv, const TextPainter& text, double x0, double y0, const ChartData& d) {
    const Rgb black{0, 0, 0}, grey{90, 90, 90};
    std::vector<std::pair<int, std::string>> entries;
    std::vector<double> sizes;
    for (const auto* panel : {&d.staticError, &d.motionError})
        for (const auto& s : *panel) {
            bool seen = std::any_of(entries.begin(), entries.end(), [&](const auto& e) { return e.first == s.colour; });
            if (!seen) entries.push_back({s.colour, s.label});
            for (const auto& p : s.points)
                if (std::find(sizes.begin(), sizes.end(), p.sizePx) == sizes.end()) sizes.push_back(p.sizePx);
        }
    std::sort(entries.begin(), entries.end());
    std::sort(sizes.begin(), sizes.end());
    double y = y0;
    text.draw(cv, "Methods", Vec2(x0, y), 15, black, Align::Left);
    y += 24;
    for (const auto& [colour, label] : entries) {
        cv.line(Vec2(x0, y - 5), Vec2(x0 + 28, y - 5), 2, chartColour(colour));
        cv.disc(Vec2(x0 + 14, y - 5), 5, chartColour(colour));
        text.draw(cv, label, Vec2(x0 + 38, y), 13, black, Align::Left);
        y += 22;
    }
    y += 14;
    text.draw(cv, "Marker size: px per em", Vec2(x0, y), 13, black, Align::Left);
    y += 22;
    double x = x0 + 8;
    for (double s : sizes) {
        double r = markerRadius(s);
        cv.disc(Vec2(x + r, y - 5), r, grey);
        text.draw(cv, tickText(s, ""), Vec2(x + r, y + 18), 11, grey, Align::Centre);
        x += 2 * r + 22;
    }
    y += 44;
    cv.ring(Vec2(x0 + 14, y - 5), 7, 8.6, black);
    cv.disc(Vec2(x0 + 14, y - 5), 5, grey);
    text.draw(cv, "Pareto-optimal at its size", Vec2(x0 + 38, y), 13, black, Align::Left);
    y += 22;
    cv.dashed(Vec2(x0, y - 5), Vec2(x0 + 28, y - 5), 1.5, grey);
    text.draw(cv, "Pareto front of each size", Vec2(x0 + 38, y), 13, black, Align::Left);
}

}  // namespace

std::vector<std::vector<bool>> paretoAtSize(const std::vector<ChartSeries>& series) {
    std::vector<std::vector<bool>> out(series.size());
    for (std::size_t si = 0; si < series.size(); ++si) {
        out[si].assign(series[si].points.size(), true);
        for (std::size_t i = 0; i < series[si].points.size(); ++i) {
            const ChartPoint& p = series[si].points[i];
            for (std::size_t sj = 0; sj < series.size() && out[si][i]; ++sj) {
                if (sj == si) continue;
                for (const auto& q : series[sj].points) {
                    if (q.sizePx != p.sizePx) continue;
                    bool noWorse = q.timeRatio <= p.timeRatio && q.error <= p.error;
                    bool better = q.timeRatio < p.timeRatio || q.error < p.error;
                    if (noWorse && better) out[si][i] = false;
                }
            }
        }
    }
    return out;
}

// [SECTION] renderChart
RgbImage renderChart(const ChartData& d, const Font& labelFont, const ChartStyle& style) {
    Canvas cv(style.width, style.height);
    TextPainter text(labelFont);
    const double legendW = 330, panelW = (style.width - legendW) / 2, top = 44, panelH = style.height - top - 8;
    std::string title = d.font + " — GPU time against error";
    if (!d.device.empty()) title += " (" + d.device + ")";
    text.draw(cv, title, Vec2(16, 28), 19, {0, 0, 0}, Align::Left);
    std::vector<double> xs;
    for (const auto* panel : {&d.staticError, &d.motionError})
        for (const auto& s : *panel)
            for (const auto& p : s.points) xs.push_back(p.timeRatio);
    Axis xa = fitAxis(xs, true);
    xa.log = true;  // time ratios always on a log axis, even over a narrow range
    if (!xs.empty()) {
        double mn = *std::min_element(xs.begin(), xs.end()), mx = *std::max_element(xs.begin(), xs.end());
        double l0 = std::log10(mn), l1 = std::log10(mx);
        if (l1 - l0 < 0.5) l0 -= 0.25, l1 += 0.25;
        double pad = 0.06 * (l1 - l0);
        xa.lo = l0 - pad;
        xa.hi = l1 + pad;
    }
    drawPanel(cv, text, 0, top, panelW, panelH, d.staticError, xa,
              {"Static: each glyph at an integer origin (quality)", "RMSE, grey levels",
               d.haveQuality ? "no quality point matches a bench point" : "no quality report given"});
    drawPanel(cv, text, panelW, top, panelW, panelH, d.motionError, xa,
              {"Under motion: sub-pixel offsets, rotation, tilt (stability)", "RMSE under motion, grey levels",
               d.haveStability ? "no stability point matches a bench point" : "no stability report given"});
    drawLegend(cv, text, 2 * panelW + 20, top + 40, d);
    return cv.img;
}

}  // namespace gs
