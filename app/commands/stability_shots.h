// The measuring loop `stability`'s tests share: a set of shots (a scene, a transform, an image
// size), their exact references computed once in parallel, then every method drawn and compared
// shot by shot. It decides no test geometry (stability_tests.cpp does) and writes no JSON files.
#pragma once
#include <nlohmann/json.hpp>
#include <memory>
#include <string>
#include <vector>

#include "method_renderer.h"
#include "scene_reference.h"
#include "stability_render.h"

namespace gs::cli {

/// A method variant under test; its renderer lives for the whole run (built data is cached per scene).
struct MethodUnderTest {
    std::string method;
    std::string label;
    Settings settings;
    nlohmann::json params;
    std::unique_ptr<MethodRenderer> renderer;
};

struct Shot {
    int scene = 0;              // index into ShotSet::scenes
    int width = 0, height = 0;  // image px
    glm::mat4 transform{1.0f};  // layout px → clip
    double maxScale = 1;        // bound of the transform's local magnification (reference flattening)
    nlohmann::json tag;         // what varies, e.g. {"dx": 0.25, "dy": 0}
};

struct ShotSet {
    std::vector<Scene> scenes;
    std::vector<Shot> shots;
};

/// One method's figures for every shot of a set, or the reason it could not be measured.
struct ShotResults {
    std::vector<PixelError> errors;  // one per shot, in order
    std::string failure;             // non-empty: setScene failed (the method is unavailable here)
    MethodStats stats;               // of the last scene built
    double measureMs = 0;            // wall time of this method's builds, draws and comparisons
};

/// The glyphs of a scene as the reference rasterizer places them.
std::vector<PlacedOutline> placedOutlines(const Scene& scene);

/// Glyphs of more curves than this (decorative initials: ~900) are flattened within kComplexTolerancePx:
/// the core rasterizer's cost grows with the square of the edges in a pixel row (0.75 s for one
/// initial at 12 px per em at 1e-4 px, 0.09 s at 1e-3 px), and 1e-3 px moves a pixel by at most
/// ~0.4 grey levels, well under the errors measured here.
constexpr std::size_t kComplexGlyphCurves = 200;
constexpr double kComplexTolerancePx = 1e-3;

/// The exact reference of a scene, glyph by glyph: each glyph's coverage in its own box, summed and
/// clamped to 1. Equal to the whole-scene nonzero coverage wherever glyphs' ink does not overlap, and
/// far cheaper than rasterizeScene for complex glyphs (each row meets one glyph's edges at a time).
void rasterizeSceneByGlyph(const Scene& scene, const PointTransform& layoutToImage, double maxScale, CoverageImage& image);

/// The largest local scale of `transform` (layout px → image px) over a box of layout px, sampled
/// on a grid, with a 25 % margin; at least 1.
double estimateMaxScale(const glm::mat4& transform, int width, int height, const Box& layoutBox);

/// Computes the references of every shot (in parallel), then draws and compares every method.
/// Only GPU failures are errors; a method whose scene cannot be built gets `failure` set.
Result<std::vector<ShotResults>> measureShots(const ShotSet& set, std::vector<MethodUnderTest>& methods,
                                             StabilityTargets& targets);

/// Aggregate figures of a list of errors: rmse mean/min/max/spread/std, the count totals, and (when
/// the samples are one scene under different transforms, `sameScene`) the ink spread.
nlohmann::json aggregateJson(const std::vector<PixelError>& errors, bool sameScene = true);
/// The fields every result of a method starts with: method, label, params, test, build_ms,
/// gpu_bytes, glyph_count, and `failure` when the method could not be measured.
nlohmann::json resultBase(const MethodUnderTest& m, const std::string& test, const ShotResults& r);
/// One progress line on stderr: label, test, what, and the rmse figures of `result`.
void printProgress(const nlohmann::json& result, const std::string& what);

/// One sample's figures (rmse, max_abs, ink_error, speckles, holes, nans) merged into `tag`.
nlohmann::json sampleJson(const PixelError& e, const nlohmann::json& tag);

}  // namespace gs::cli
