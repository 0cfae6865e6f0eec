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

/// Lays out `text` and fits the image unless width/height are given (0 = fit).
Result<TextScene> makeTextScene(const std::shared_ptr<const Font>& font, const std::string& text, double sizePx,
                                int width, int height, const Vec2* origin);

/// Reads --size, --text, --width, --height, --origin from parsed args (usage errors as such).
struct TextOptions {
    double sizePx = 48;
    std::string text = kDefaultText;
    int width = 0, height = 0;
    bool hasOrigin = false;
    Vec2 origin{0.0};
};
Result<TextOptions> readTextOptions(const Args& a);

}  // namespace gs::cli
