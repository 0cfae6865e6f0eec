// What every GPU command opens first: the font (with its cubic tolerance) and a headless
// context. Both failures are runtime errors (exit 1) in docs/cli.md's contract.
#pragma once
#include <memory>

#include "font_loader.h"
#include "gl_context.h"
#include "settings.h"

namespace gs::cli {

struct Session {
    std::shared_ptr<const Font> font;
    std::unique_ptr<HeadlessContext> context;

    /// The font first (a bad font is reported even without a GPU), then the context.
    static Result<std::unique_ptr<Session>> open(const std::string& path, int face, const FontSettings& fs);
};

}  // namespace gs::cli
