#include "report.h"

#include <charconv>
#include <chrono>
#include <ctime>
#include <fstream>

#include "method_table.h"

namespace gs::cli {

std::string isoDate() {
    std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

nlohmann::json reportEnvelope(const std::string& kind, const std::string& commandLine, const std::string& fontFile,
                              int face, const DeviceInfo& device) {
    nlohmann::json j;
    j["kind"] = kind;
    j["tool_version"] = GLYPHSCOPE_VERSION;
    j["command"] = commandLine;
    j["date"] = isoDate();
    j["font"] = fontFile;
    j["face"] = face;
    j["device"] = {{"vendor", device.vendor}, {"renderer", device.renderer}, {"version", device.version}};
    j["results"] = nlohmann::json::array();
    return j;
}

nlohmann::json shapingJson(const ShapingOptions& o, const Font& font) {
    return {{"features", o.features},
            {"script", o.script},
            {"language", o.language},
            {"direction", directionName(o.direction)},
            {"harfbuzz", font.harfBuzzFont() != nullptr}};
}

nlohmann::json variationsJson(const Font& font) {
    nlohmann::json coords = nlohmann::json::object();
    for (std::size_t i = 0; i < font.axes().size(); ++i) coords[font.axes()[i].tag] = font.designCoords()[i];
    return {{"settings", formatVariations(font.variations())}, {"coords", coords}};
}

nlohmann::json paramsJson(const std::string& method, const Settings& s) {
    nlohmann::json p = nlohmann::json::object();
    for (const auto& key : paramsOf(method)) {
        const ParamSpec* spec = findParam(key);
        std::string v = spec->get(s);
        double x = 0;
        auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (spec->jsonNumber() && ec == std::errc() && ptr == v.data() + v.size()) p[key] = x;
        else p[key] = v;
    }
    return p;
}

void addCurveApproximation(nlohmann::json& j, const CurveApproximation& a, double sizePx) {
    j["curves"] = a.quadratics;
    j["cubics"] = a.cubics;
    j["cubic_error_em"] = a.errorEm;
    j["cubic_error_px"] = a.errorEm * sizePx;
}

Result<void> writeJson(const nlohmann::json& j, const std::string& path) {
    std::ofstream out(path);
    if (!out) return makeError(path + ": cannot be written.");
    out << j.dump(2) << "\n";
    if (!out) return makeError(path + ": write failed.");
    return {};
}

}  // namespace gs::cli
