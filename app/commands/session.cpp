#include "session.h"

#include "commands.h"

namespace gs::cli {

Result<std::vector<AxisValue>> readVariations(const Args& a) { return parseVariations(a.get("--variations")); }

int selectInstance(std::shared_ptr<const Font>& font, const std::vector<AxisValue>& variations) {
    if (variations.empty()) return kExitOk;
    auto ok = checkVariations(*font, variations);
    if (!ok.ok()) return fail(kExitUsage, ok.error());
    auto instance = Font::load(font->path(), font->face(), font->cubicToleranceEm(), variations);
    if (!instance.ok()) return fail(kExitRuntime, instance.error());
    font = instance.value();
    return kExitOk;
}

int Session::open(const std::string& path, int face, const FontSettings& fs, const std::vector<AxisValue>& variations,
                  std::unique_ptr<Session>& out) {
    auto loaded = Font::load(path, face, outlineToleranceEm(fs));
    if (!loaded.ok()) return fail(kExitRuntime, loaded.error());
    std::shared_ptr<const Font> font = loaded.value();
    if (int rc = selectInstance(font, variations)) return rc;
    auto ctx = HeadlessContext::create();
    if (!ctx.ok()) return fail(kExitRuntime, ctx.error());
    out = std::make_unique<Session>();
    out->font = font;
    out->context = std::move(ctx.value());
    return kExitOk;
}

int Session::open(const Args& a, const FontSettings& fs, std::unique_ptr<Session>& out) {
    auto face = parseInteger("--face", a.get("--face", "0"), 0, 1 << 16);
    if (!face.ok()) return fail(kExitUsage, face.error());
    auto variations = readVariations(a);
    if (!variations.ok()) return fail(kExitUsage, variations.error());
    return open(a.get("--font"), static_cast<int>(face.value()), fs, variations.value(), out);
}

}  // namespace gs::cli
