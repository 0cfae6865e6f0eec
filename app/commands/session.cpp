#include "session.h"

namespace gs::cli {

Result<std::unique_ptr<Session>> Session::open(const std::string& path, int face, const FontSettings& fs) {
    auto font = Font::load(path, face, fs.cubicToleranceEm);
    if (!font.ok()) return makeError(font.error());
    auto ctx = HeadlessContext::create();
    if (!ctx.ok()) return makeError(ctx.error());
    auto s = std::make_unique<Session>();
    s->font = font.value();
    s->context = std::move(ctx.value());
    return s;
}

}  // namespace gs::cli
