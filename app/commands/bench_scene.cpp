#include "bench_scene.h"

#include "text_layout.h"

namespace gs::cli {

namespace {
const char* kParagraph =
    "Typography is the art and technique of arranging type to make written language legible, readable and "
    "appealing when displayed. The arrangement of type involves selecting typefaces, point sizes, line lengths, "
    "line spacing, and letter spacing, and adjusting the space between pairs of letters. Quick zephyrs blow, "
    "vexing daft Jim; THE FIVE BOXING WIZARDS JUMP QUICKLY. 0123456789 (x+y)*z = 42; \"quoted\" & [bracketed]! ";
}

Result<Scene> benchScene(const std::shared_ptr<const Font>& font, double sizePx, int width, int height,
                         const ShapingOptions& shaping) {
    std::u32string text;
    for (char32_t c : decodeUtf8(kParagraph))
        if (c == U' ' || font->glyphIndex(c) != 0) text.push_back(c);
    // The initials font has a dozen capitals: keep word breaks by spacing its letters.
    std::u32string page;
    Vec2 origin = defaultOrigin(*font, sizePx);
    double lines = (height - 8) / (font->lineHeightEm() * sizePx) + 2;
    double charsPerLine = (width - 16) / (0.45 * sizePx) + 4;
    while (static_cast<double>(page.size()) < lines * charsPerLine * 1.5) page += text;
    auto layout = layoutText(*font, page, sizePx, origin, width - 16.0, shaping);
    if (!layout.ok()) return makeError(layout.error());
    Scene scene{font, {}, sizePx};
    for (const auto& g : layout.value().glyphs)
        if (g.penPx.y - font->ascenderEm() * sizePx < height) scene.glyphs.push_back({g.glyph, g.penPx});
    if (scene.glyphs.empty()) return makeError(font->fileName() + ": the benchmark paragraph has no glyph in this font.");
    return scene;
}

}  // namespace gs::cli
