#include "text_scene.h"

#include <cmath>

namespace gs::cli {

Result<TextScene> makeTextScene(const std::shared_ptr<const Font>& font, const std::string& text, double sizePx,
                                int width, int height, const Vec2* origin, const ShapingOptions& shaping,
                                bool* layoutFailed) {
    if (layoutFailed) *layoutFailed = false;
    if (text.empty()) return makeError("--text is empty: there is nothing to draw.");
    TextScene ts;
    Vec2 o = origin ? *origin : defaultOrigin(*font, sizePx);
    auto layout = layoutText(*font, decodeUtf8(text), sizePx, o, 0, shaping);
    if (!layout.ok()) {
        if (layoutFailed) *layoutFailed = true;
        return makeError(layout.error());
    }
    ts.layout = layout.value();
    ts.scene.font = font;
    ts.scene.sizePx = sizePx;
    for (const auto& g : ts.layout.glyphs) ts.scene.glyphs.push_back({g.glyph, g.penPx});
    double right = std::max(ts.layout.extentRightPx, ts.layout.inkPx.empty() ? 0.0 : ts.layout.inkPx.hi.x);
    double bottom = ts.layout.lastBaselinePx - font->descenderEm() * sizePx;
    if (!ts.layout.inkPx.empty()) bottom = std::max(bottom, ts.layout.inkPx.hi.y);
    ts.width = width > 0 ? width : static_cast<int>(std::ceil(right + 8.0));
    ts.height = height > 0 ? height : static_cast<int>(std::ceil(bottom + 8.0));
    if (ts.width > 16384 || ts.height > 16384)
        return makeError("the image would be " + std::to_string(ts.width) + "×" + std::to_string(ts.height) +
                         " px; give --width/--height or a smaller --size.");
    return ts;
}

const std::set<std::string>& shapingOptionNames() {
    static const std::set<std::string> names = {"--features", "--script", "--language", "--direction"};
    return names;
}

std::set<std::string> withTextOptions(std::set<std::string> names) {
    names.insert(shapingOptionNames().begin(), shapingOptionNames().end());
    names.insert("--variations");
    return names;
}

Result<ShapingOptions> readShapingOptions(const Args& a) {
    ShapingOptions o;
    o.features = a.get("--features");
    o.script = a.get("--script");
    o.language = a.get("--language");
    auto d = parseDirection(a.get("--direction", "auto"));
    if (!d.ok()) return makeError(d.error());
    o.direction = d.value();
    auto ok = validateShaping(o);
    if (!ok.ok()) return makeError(ok.error());
    return o;
}

Result<TextOptions> readTextOptions(const Args& a) {
    TextOptions t;
    auto shaping = readShapingOptions(a);
    if (!shaping.ok()) return makeError(shaping.error());
    t.shaping = shaping.value();
    if (a.has("--size")) {
        auto s = parseNumber("--size", a.get("--size"), 1, 100000);
        if (!s.ok()) return makeError(s.error());
        t.sizePx = s.value();
    }
    if (a.has("--text")) t.text = a.get("--text");
    if (t.text.empty()) return makeError("--text is empty: there is nothing to draw.");
    for (const char* k : {"--width", "--height"})
        if (a.has(k)) {
            auto v = parseInteger(k, a.get(k), 1, 16384);
            if (!v.ok()) return makeError(v.error());
            (std::string(k) == "--width" ? t.width : t.height) = v.value();
        }
    if (a.has("--origin")) {
        auto o = parseTuple("--origin", a.get("--origin"), 2);
        if (!o.ok()) return makeError(o.error());
        t.hasOrigin = true;
        t.origin = Vec2(o.value()[0], o.value()[1]);
    }
    return t;
}

}  // namespace gs::cli
