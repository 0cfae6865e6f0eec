// What every GPU command opens first: the font (with its cubic tolerance and, for a variable
// font, the instance of --variations) and a headless context. In docs/cli.md's contract a bad
// font or no context is a runtime error (exit 1), an axis the font lacks or a value out of its
// range a usage error (2).
#pragma once
#include <memory>

#include "cli_args.h"
#include "font_loader.h"
#include "gl_context.h"
#include "settings.h"

namespace gs::cli {

/// --variations "wght=700,wdth=80" (its syntax; the axes are checked once the font is open).
Result<std::vector<AxisValue>> readVariations(const Args& a);

/// Replaces `font` by its instance at `variations` (a no-op when empty). Returns the exit code,
/// 0 on success, having printed the error: 2 when the font lacks an axis or a value is out of
/// its range, 1 when the instance does not load.
int selectInstance(std::shared_ptr<const Font>& font, const std::vector<AxisValue>& variations);

struct Session {
    std::shared_ptr<const Font> font;
    std::unique_ptr<HeadlessContext> context;

    /// The font first (a bad font is reported even without a GPU), then the context. Returns
    /// the exit code, 0 on success, having printed the error (selectInstance's codes).
    static int open(const std::string& path, int face, const FontSettings& fs, const std::vector<AxisValue>& variations,
                    std::unique_ptr<Session>& out);
    /// open() with the command line's --font, --face and --variations (a bad face number or
    /// variation syntax is a usage error, exit 2).
    static int open(const Args& a, const FontSettings& fs, std::unique_ptr<Session>& out);
};

}  // namespace gs::cli
