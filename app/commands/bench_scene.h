// The benchmark page: one fixed paragraph (only characters the font has), repeated and
// wrapped to fill the target at a size; glyphs below the target are dropped.
#pragma once
#include "method_renderer.h"

namespace gs::cli {

Result<Scene> benchScene(const std::shared_ptr<const Font>& font, double sizePx, int width, int height);

}  // namespace gs::cli
