// The benchmark page: one fixed paragraph (only characters the font has), repeated and
// wrapped to fill the target at a size, shaped (ligatures, kerning) like any other text;
// glyphs below the target are dropped.
#pragma once
#include "method_renderer.h"
#include "shaping_options.h"

namespace gs::cli {

/// The page at `sizePx` on a `width` × `height` target, laid out with `shaping` (validated).
Result<Scene> benchScene(const std::shared_ptr<const Font>& font, double sizePx, int width, int height,
                         const ShapingOptions& shaping = {});

}  // namespace gs::cli
