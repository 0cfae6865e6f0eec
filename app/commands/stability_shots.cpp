#include "stability_shots.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "parallel.h"
#include "stopwatch.h"

namespace gs::cli {

std::vector<PlacedOutline> placedOutlines(const Scene& scene) {
    std::vector<PlacedOutline> placed;
    placed.reserve(scene.glyphs.size());
    for (const auto& g : scene.glyphs) placed.push_back({g.glyph, g.penPx});
    return placed;
}

double estimateMaxScale(const glm::mat4& transform, int width, int height, const Box& box) {
    auto f = layoutToImage(transform, width, height);
    double best = 1.0;
    const int n = 8;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            Vec2 p(box.lo.x + (box.hi.x - box.lo.x) * i / n, box.lo.y + (box.hi.y - box.lo.y) * j / n);
            Vec2 o = f(p);
            // Unit steps in layout px; the longer image step bounds the local scale in that direction.
            double sx = glm::length(f(p + Vec2(1, 0)) - o), sy = glm::length(f(p + Vec2(0, 1)) - o);
            best = std::max({best, sx, sy});
        }
    return 1.25 * best;
}

void rasterizeSceneByGlyph(const Scene& scene, const PointTransform& toImage, double maxScale, CoverageImage& image) {
    std::fill(image.coverage.begin(), image.coverage.end(), 0.0);
    const double S = scene.sizePx;
    for (const auto& g : scene.glyphs) {
        auto glyph = scene.font->glyph(g.glyph);
        if (!glyph.ok() || glyph.value()->outline.empty()) continue;
        const Outline& outline = glyph.value()->outline;
        Vec2 pen = g.penPx;
        auto place = [&](Vec2 p) { return toImage(Vec2(pen.x + S * p.x, pen.y - S * p.y)); };
        // The image of the glyph's box bounds its ink (affine and projective maps keep it convex).
        Box em = outline.bounds(), px;
        for (Vec2 c : {em.lo, em.hi, Vec2(em.lo.x, em.hi.y), Vec2(em.hi.x, em.lo.y)}) px.add(place(c));
        int x0 = std::max(0, static_cast<int>(std::floor(px.lo.x)) - 1);
        int y0 = std::max(0, static_cast<int>(std::floor(px.lo.y)) - 1);
        int x1 = std::min(image.width, static_cast<int>(std::ceil(px.hi.x)) + 1);
        int y1 = std::min(image.height, static_cast<int>(std::ceil(px.hi.y)) + 1);
        if (x1 <= x0 || y1 <= y0) continue;
        Polygons polys;
        Vec2 origin(x0, y0);
        double tolerance = outline.curveCount() > kComplexGlyphCurves ? kComplexTolerancePx : kReferenceTolerancePx;
        appendFlattened(outline, [&](Vec2 p) { return place(p) - origin; }, S * maxScale, tolerance, polys);
        CoverageImage sub(x1 - x0, y1 - y0);
        rasterizePolygons(polys, sub);
        for (int y = 0; y < sub.height; ++y)
            for (int x = 0; x < sub.width; ++x) image.at(x0 + x, y0 + y) += sub.at(x, y);
    }
    for (double& c : image.coverage) c = std::min(c, 1.0);
}

Result<std::vector<ShotResults>> measureShots(const ShotSet& set, std::vector<MethodUnderTest>& methods,
                                             StabilityTargets& targets) {
    // References first, once for all methods.
    std::vector<CoverageImage> refs(set.shots.size());
    parallelFor(set.shots.size(), [&](std::size_t i) {
        const Shot& s = set.shots[i];
        const Scene& scene = set.scenes[s.scene];
        refs[i] = CoverageImage(s.width, s.height);
        rasterizeSceneByGlyph(scene, layoutToImage(s.transform, s.width, s.height), s.maxScale, refs[i]);
    });
    std::vector<ShotResults> out(methods.size());
    for (std::size_t m = 0; m < methods.size(); ++m) {
        MethodRenderer& r = *methods[m].renderer;
        ShotResults& res = out[m];
        auto start = std::chrono::steady_clock::now();
        res.errors.resize(set.shots.size());
        for (std::size_t sc = 0; sc < set.scenes.size() && res.failure.empty(); ++sc) {
            bool used = std::any_of(set.shots.begin(), set.shots.end(), [&](const Shot& s) { return s.scene == static_cast<int>(sc); });
            if (!used) continue;
            auto built = r.setScene(set.scenes[sc]);
            if (!built.ok()) {
                res.failure = built.error();
                break;
            }
            res.stats = r.stats();
            for (std::size_t i = 0; i < set.shots.size(); ++i) {
                const Shot& s = set.shots[i];
                if (s.scene != static_cast<int>(sc)) continue;
                auto img = renderStable(r, targets, s.width, s.height, s.transform);
                if (!img.ok()) return makeError(img.error());
                res.errors[i] = compareStable(img.value(), refs[i]);
            }
        }
        res.measureMs = msSince(start);
    }
    return out;
}

namespace {

double inkError(const PixelError& e) { return e.inkRef > 0 ? (e.ink - e.inkRef) / e.inkRef : 0.0; }

}  // namespace

nlohmann::json resultBase(const MethodUnderTest& m, const std::string& test, const ShotResults& r) {
    nlohmann::json j;
    j["method"] = m.method;
    j["label"] = m.label;
    j["params"] = m.params;
    j["test"] = test;
    j["glyph_count"] = r.stats.glyphCount;
    j["build_ms"] = r.stats.buildMs;
    j["gpu_bytes"] = r.stats.gpuBytes;
    j["measure_ms"] = r.measureMs;
    if (!r.failure.empty()) j["failure"] = r.failure;
    return j;
}

void printProgress(const nlohmann::json& r, const std::string& what) {
    std::string label = r.value("label", std::string());
    std::string test = r.value("test", std::string());
    if (r.contains("failure")) {
        std::fprintf(stderr, "%-22s %-9s %-18s failed: %s\n", label.c_str(), test.c_str(), what.c_str(),
                     r["failure"].get<std::string>().c_str());
        return;
    }
    auto num = [&](const char* k) { return r.contains(k) && r[k].is_number() ? r[k].get<double>() : 0.0; };
    auto cnt = [&](const char* k) { return r.contains(k) && r[k].is_number() ? r[k].get<int>() : 0; };
    bool spread = r.contains("ink_spread");
    std::fprintf(stderr, "%-22s %-9s %-18s rmse %7.3f (max %7.3f)  %s %6.4f  speckles %d holes %d nans %d  %.1f s\n",
                 label.c_str(), test.c_str(), what.c_str(), num("rmse_mean"), num("rmse_max"),
                 spread ? "ink spread" : "ink err max", spread ? num("ink_spread") : num("ink_error_max"), cnt("speckles"),
                 cnt("holes"), cnt("nans"), num("measure_ms") / 1000.0);
}

nlohmann::json sampleJson(const PixelError& e, const nlohmann::json& tag) {
    nlohmann::json j = tag.is_object() ? tag : nlohmann::json::object();
    j["rmse"] = e.rmse;
    j["max_abs"] = e.maxAbs;
    j["ink"] = e.ink;
    j["ink_error"] = inkError(e);
    j["speckles"] = e.speckles;
    j["holes"] = e.holes;
    j["nans"] = e.nans;
    return j;
}

nlohmann::json aggregateJson(const std::vector<PixelError>& errors, bool sameScene) {
    nlohmann::json j;
    if (errors.empty()) return j;
    double sum = 0, sum2 = 0, lo = 1e300, hi = -1e300, maxAbs = 0;
    double inkLo = 1e300, inkHi = -1e300, inkSum = 0, inkRef = 0, inkErrMax = 0;
    int speckles = 0, holes = 0, nans = 0;
    for (const auto& e : errors) {
        sum += e.rmse;
        sum2 += e.rmse * e.rmse;
        lo = std::min(lo, e.rmse);
        hi = std::max(hi, e.rmse);
        maxAbs = std::max(maxAbs, e.maxAbs);
        inkLo = std::min(inkLo, e.ink);
        inkHi = std::max(inkHi, e.ink);
        inkSum += e.ink;
        inkRef += e.inkRef;
        inkErrMax = std::max(inkErrMax, std::abs(inkError(e)));
        speckles += e.speckles;
        holes += e.holes;
        nans += e.nans;
    }
    double n = static_cast<double>(errors.size());
    double mean = sum / n;
    inkRef /= n;
    j["rmse_mean"] = mean;
    j["rmse_min"] = lo;
    j["rmse_max"] = hi;
    j["rmse_spread"] = hi - lo;
    j["rmse_std"] = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    j["max_abs"] = maxAbs;
    if (sameScene) {
        j["ink_ref"] = inkRef;
        j["ink_mean"] = inkSum / n;
        // Ink spread relative to the reference ink: what a viewer sees as shimmer (weight pumping).
        j["ink_spread"] = inkRef > 0 ? (inkHi - inkLo) / inkRef : 0.0;
    }
    j["ink_error_max"] = inkErrMax;
    j["speckles"] = speckles;
    j["holes"] = holes;
    j["nans"] = nans;
    return j;
}

}  // namespace gs::cli
