// The JSON envelope every measuring command writes (docs/cli.md: kind, tool_version, command,
// date, font, face, device, results), the per-result parameter object and the cubic
// approximation fields of `quality`.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "font_loader.h"
#include "gl_context.h"
#include "quality_protocol.h"
#include "settings.h"
#include "shaping_options.h"

namespace gs::cli {

nlohmann::json reportEnvelope(const std::string& kind, const std::string& commandLine, const std::string& fontFile,
                              int face, const DeviceInfo& device);
/// The shaping a command's text was laid out with: features, script, language, direction as
/// given ("" = the font's defaults, detected) and whether HarfBuzz shaped it.
nlohmann::json shapingJson(const ShapingOptions& o, const Font& font);
/// The instance measured: the --variations settings and every axis's coordinate in use
/// (empty objects for a static font).
nlohmann::json variationsJson(const Font& font);
/// Every key the method uses → its value, numbers as numbers.
nlohmann::json paramsJson(const std::string& method, const Settings& s);
/// Adds `curves` (quadratics the methods draw), `cubics` (the font's own curves; 0 for a quadratic
/// font), `cubic_error_em` and `cubic_error_px` (largest distance from a cubic to its quadratics,
/// em and px at `sizePx`) to `j`, a result (over its glyph set) or one glyph of it.
void addCurveApproximation(nlohmann::json& j, const CurveApproximation& a, double sizePx);
/// Writes `j` to `path`; the error names the file.
Result<void> writeJson(const nlohmann::json& j, const std::string& path);
std::string isoDate();

}  // namespace gs::cli
