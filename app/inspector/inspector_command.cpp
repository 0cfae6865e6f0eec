#include "inspector_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "text_layout.h"

namespace gs::inspector {

namespace {

std::string num(double x) {
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", x);
    return b;
}

}  // namespace

std::string shellQuote(const std::string& s) {
    bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '.' || c == '-' || c == '_' || c == ',' ||
               c == '=' || c == ':' || c == '+';
    });
    if (plain) return s;
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string hexColour(const std::array<float, 3>& c) {
    char b[8];
    auto k = [&](int i) { return static_cast<int>(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255.0f)); };
    std::snprintf(b, sizeof b, "%02x%02x%02x", k(0), k(1), k(2));
    return b;
}

std::vector<std::string> exportArgs(const ui::InspectorState& s, int pane, const Font& font,
                                    const ShapingOptions& shaping, const std::string& outDir) {
    const ui::PaneState& p = s.panes[pane];
    std::vector<std::string> a = {"--font", font.path()};
    if (s.doc.face != 0) a.insert(a.end(), {"--face", std::to_string(s.doc.face)});
    a.insert(a.end(), {"--method", p.method, "--size", num(s.doc.sizePx), "--text", s.doc.text});
    if (!shaping.features.empty()) a.insert(a.end(), {"--features", shaping.features});
    if (!shaping.script.empty()) a.insert(a.end(), {"--script", shaping.script});
    if (!shaping.language.empty()) a.insert(a.end(), {"--language", shaping.language});
    if (shaping.direction != TextDirection::Auto) a.insert(a.end(), {"--direction", directionName(shaping.direction)});
    if (!s.doc.variations.empty()) a.insert(a.end(), {"--variations", formatVariations(s.doc.variations)});
    for (const auto& [key, value] : ui::paneParams(p)) a.insert(a.end(), {"--set", key + "=" + value});
    a.insert(a.end(), {"--out", outDir});
    return a;
}

std::string exportCommandLine(const std::vector<std::string>& args) {
    std::string c = "glyphscope export";
    for (const auto& x : args) c += " " + shellQuote(x);
    return c;
}

std::string renderCommand(const ui::InspectorState& s, int pane, const Font& font, int width, int height,
                          const OverlayAvailability& available, const std::string& out) {
    const ui::PaneState& p = s.panes[pane];
    const ui::ViewState& v = s.view;
    double size = s.doc.sizePx * v.zoom;
    // The layout is drawn at sizePx and magnified by the view; the same picture laid out at
    // sizePx · zoom starts at the default origin mapped through the view.
    Vec2 o = defaultOrigin(font, s.doc.sizePx);
    Vec2 origin(o.x * v.zoom + v.panX, o.y * v.zoom + v.panY);
    std::string c = "glyphscope render --font " + shellQuote(font.path()) + " --method " + p.method;
    if (s.doc.face != 0) c += " --face " + std::to_string(s.doc.face);
    c += " --size " + num(size) + " --text " + shellQuote(s.doc.text);
    const ShapingOptions& sh = s.doc.shaping;
    if (!sh.features.empty()) c += " --features " + shellQuote(sh.features);
    if (!sh.script.empty()) c += " --script " + shellQuote(sh.script);
    if (!sh.language.empty()) c += " --language " + shellQuote(sh.language);
    if (sh.direction != TextDirection::Auto) c += " --direction " + directionName(sh.direction);
    if (!s.doc.variations.empty()) c += " --variations " + shellQuote(formatVariations(s.doc.variations));
    c += " --width " + std::to_string(width) + " --height " + std::to_string(height);
    c += " --origin " + num(origin.x) + "," + num(origin.y);
    for (const auto& [key, value] : ui::paneParams(p)) {
        std::string val = value;
        // atlas.px=auto rasterizes at the scene's size: the view's is sizePx, the command's sizePx · zoom.
        if (key == "atlas.px" && value == "auto" && v.zoom != 1) val = num(s.doc.sizePx);
        c += " --set " + key + "=" + val;
    }
    if (v.world) c += " --camera " + num(v.yawDeg) + "," + num(v.pitchDeg) + "," + num(v.distance);
    else if (v.rotateDeg != 0) c += " --rotate " + num(v.rotateDeg);
    bool defaultColours = hexColour(s.doc.fg) == "000000" && hexColour(s.doc.bg) == "ffffff";
    if (!defaultColours) c += " --fg " + hexColour(s.doc.fg) + " --bg " + hexColour(s.doc.bg);
    // The overlays `render` has, that are on and that the pane's renderer shows.
    std::string list;
    for (const auto& row : overlayCatalogue())
        if (row.commandLine() && s.overlays.has(row.id) &&
            (row.needs == OverlayNeeds::Nothing || available[static_cast<std::size_t>(row.id)]))
            list += (list.empty() ? "" : ",") + row.name;
    if (!list.empty()) c += " --overlay " + list;
    return c + " --out " + shellQuote(out);
}

}  // namespace gs::inspector
