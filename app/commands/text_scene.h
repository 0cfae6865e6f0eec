// The text options shared by render, reference, compare and the inspector (docs/cli.md
// defaults: size 48, "Hamburgefonstiv 0123", 8 px margin, image fitted to the text).
#pragma once
#include "cli_args.h"
#include "method_renderer.h"
#include "text_layout.h"

namespace gs::cli {

constexpr const char* kDefaultText = "Hamburgefonstiv 0123";

struct TextScene {
    Scene scene;
    TextLayout layout;
    int width = 0, height = 0;  // image size
};

/// Lays out `text` (shaped with `shaping`, already validated) and fits the image unless
/// width/height are given (0 = fit). A glyph that cannot be loaded fails the layout: a runtime
/// error, flagged in `layoutFailed`; the image size limit is a usage error.
Result<TextScene> makeTextScene(const std::shared_ptr<const Font>& font, const std::string& text, double sizePx,
                                int width, int height, const Vec2* origin, const ShapingOptions& shaping = {},
                                bool* layoutFailed = nullptr);

/// --features, --script, --language, --direction: the options of every command that lays out text.
const std::set<std::string>& shapingOptionNames();
/// Reads and validates them (usage errors naming the option and value).
Result<ShapingOptions> readShapingOptions(const Args& a);
/// `names` plus the shaping options and --variations, for parseArgs.
std::set<std::string> withTextOptions(std::set<std::string> names);

/// Reads --size, --text, --width, --height, --origin and the shaping options from parsed args
/// (usage errors as such).
struct TextOptions {
    double sizePx = 48;
    std::string text = kDefaultText;
    int width = 0, height = 0;
    bool hasOrigin = false;
    Vec2 origin{0.0};
    ShapingOptions shaping;
};
Result<TextOptions> readTextOptions(const Args& a);

}  // namespace gs::cli
