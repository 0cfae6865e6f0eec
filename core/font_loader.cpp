#include "font_loader.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_FONT_FORMATS_H

#include <cmath>
#include <cstring>
#include <filesystem>

#include "curve_math.h"

namespace gs {

struct Font::Impl {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    double unitsPerEm = 1000.0;
    ~Impl() {
        if (face) FT_Done_Face(face);
        if (library) FT_Done_FreeType(library);
    }
};

Font::~Font() = default;

namespace {

std::string ftErrorText(FT_Error e) {
    const char* s = FT_Error_String(e);
    return s ? std::string(s) : "FreeType error " + std::to_string(e);
}

// Collects FreeType's decomposition into contours of quadratics, in em units.
struct Decomposer {
    double scale;  // 1 / units per em
    double tolerance;
    Outline outline;
    Vec2 pen{0.0};
    bool open = false;

    Vec2 toEm(const FT_Vector* v) const { return Vec2(v->x * scale, v->y * scale); }

    void close() {
        if (!open) return;
        auto& curves = outline.contours.back().curves;
        if (!curves.empty()) {
            Vec2 start = curves.front().p0;
            if (glm::length(pen - start) > 1e-12) curves.push_back({pen, 0.5 * (pen + start), start});
            else curves.back().p2 = start;
        }
        if (curves.empty()) outline.contours.pop_back();
        open = false;
    }
    static int moveTo(const FT_Vector* to, void* user) {
        auto* d = static_cast<Decomposer*>(user);
        d->close();
        d->outline.contours.emplace_back();
        d->pen = d->toEm(to);
        d->open = true;
        return 0;
    }
    static int lineTo(const FT_Vector* to, void* user) {
        auto* d = static_cast<Decomposer*>(user);
        Vec2 p = d->toEm(to);
        if (p != d->pen) d->outline.contours.back().curves.push_back({d->pen, 0.5 * (d->pen + p), p});
        d->pen = p;
        return 0;
    }
    static int conicTo(const FT_Vector* control, const FT_Vector* to, void* user) {
        auto* d = static_cast<Decomposer*>(user);
        Vec2 c = d->toEm(control), p = d->toEm(to);
        if (p != d->pen || c != d->pen) d->outline.contours.back().curves.push_back({d->pen, c, p});
        d->pen = p;
        return 0;
    }
    static int cubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
        auto* d = static_cast<Decomposer*>(user);
        CubicCurve cubic{d->pen, d->toEm(c1), d->toEm(c2), d->toEm(to)};
        if (cubic.p3 != cubic.p0 || cubic.p1 != cubic.p0 || cubic.p2 != cubic.p0)
            cubicToQuadratics(cubic, d->tolerance, d->outline.contours.back().curves);
        d->pen = cubic.p3;
        return 0;
    }
};

}  // namespace

Result<std::shared_ptr<Font>> Font::load(const std::string& path, int face, double cubicToleranceEm) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return makeError(path + ": no such file.");
    if (std::filesystem::is_directory(path, ec)) return makeError(path + ": is a directory, not a font file.");
    if (!(cubicToleranceEm > 0.0) || !std::isfinite(cubicToleranceEm))
        return makeError("font.cubic_tolerance_em must be a positive number.");
    std::shared_ptr<Font> font(new Font());
    font->impl_ = std::make_unique<Impl>();
    auto& impl = *font->impl_;
    if (FT_Error e = FT_Init_FreeType(&impl.library)) return makeError("FreeType: " + ftErrorText(e) + ".");
    if (FT_Error e = FT_New_Face(impl.library, path.c_str(), face, &impl.face))
        return makeError(path + ": not a readable font (" + ftErrorText(e) + ").");
    FT_Face f = impl.face;
    if (!FT_IS_SCALABLE(f) || f->units_per_EM == 0)
        return makeError(path + ": has no scalable outlines (bitmap-only fonts are not supported).");
    font->path_ = path;
    font->fileName_ = std::filesystem::path(path).filename().string();
    font->faceIndex_ = face;
    const char* format = FT_Get_Font_Format(f);
    font->isCff_ = format && (std::strcmp(format, "CFF") == 0 || std::strcmp(format, "Type 1") == 0 ||
                              std::strcmp(format, "CID Type 1") == 0);
    impl.unitsPerEm = f->units_per_EM;
    font->ascenderEm_ = f->ascender / impl.unitsPerEm;
    font->descenderEm_ = f->descender / impl.unitsPerEm;
    font->lineHeightEm_ = f->height / impl.unitsPerEm;
    if (font->lineHeightEm_ <= 0) font->lineHeightEm_ = font->ascenderEm_ - font->descenderEm_;
    font->cubicToleranceEm_ = cubicToleranceEm;
    font->glyphCount_ = static_cast<int>(f->num_glyphs);
    FT_Select_Charmap(f, FT_ENCODING_UNICODE);
    // Load .notdef once now, so a truncated or corrupt glyph table fails at load time.
    auto probe = font->glyph(0);
    if (!probe.ok()) return makeError(probe.error());
    return font;
}

std::shared_ptr<Font> Font::synthetic(const std::string& name, std::vector<Glyph> glyphs,
                                      std::vector<uint32_t> codepoints, double ascenderEm, double descenderEm) {
    std::shared_ptr<Font> font(new Font());
    font->path_ = font->fileName_ = name;
    font->ascenderEm_ = ascenderEm;
    font->descenderEm_ = descenderEm;
    font->lineHeightEm_ = ascenderEm - descenderEm;
    // Glyph 0 is an empty .notdef; the given glyphs follow from index 1.
    font->glyphs_[0] = std::make_unique<Glyph>(Glyph{0, ".notdef", {}, 0.5});
    for (std::size_t i = 0; i < glyphs.size(); ++i) {
        uint32_t index = static_cast<uint32_t>(i + 1);
        glyphs[i].index = index;
        if (glyphs[i].name.empty()) glyphs[i].name = "synthetic " + std::to_string(index);
        font->glyphs_[index] = std::make_unique<Glyph>(std::move(glyphs[i]));
        if (i < codepoints.size()) font->syntheticCmap_[codepoints[i]] = index;
    }
    font->glyphCount_ = static_cast<int>(glyphs.size() + 1);
    return font;
}

uint32_t Font::glyphIndex(uint32_t codepoint) const {
    std::lock_guard lock(mutex_);
    if (!impl_) {
        auto it = syntheticCmap_.find(codepoint);
        return it == syntheticCmap_.end() ? 0 : it->second;
    }
    return FT_Get_Char_Index(impl_->face, codepoint);
}

Result<const Glyph*> Font::glyph(uint32_t index) const {
    std::lock_guard lock(mutex_);
    auto it = glyphs_.find(index);
    if (it != glyphs_.end()) return static_cast<const Glyph*>(it->second.get());
    if (!impl_) return makeError(fileName_ + ": glyph index " + std::to_string(index) + " is out of range.");
    FT_Face f = impl_->face;
    if (index >= static_cast<uint32_t>(f->num_glyphs))
        return makeError(fileName_ + ": glyph index " + std::to_string(index) + " is out of range.");
    if (FT_Error e = FT_Load_Glyph(f, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP))
        return makeError(fileName_ + ", glyph " + std::to_string(index) + ": cannot be loaded (" + ftErrorText(e) + ").");
    auto g = std::make_unique<Glyph>();
    g->index = index;
    char name[128] = {0};
    if (FT_HAS_GLYPH_NAMES(f) && FT_Get_Glyph_Name(f, index, name, sizeof name) == 0 && name[0]) g->name = name;
    else g->name = "gid " + std::to_string(index);
    g->advanceEm = f->glyph->advance.x / impl_->unitsPerEm;
    if (f->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
        Decomposer d{1.0 / impl_->unitsPerEm, cubicToleranceEm_, {}, Vec2(0.0), false};
        FT_Outline_Funcs funcs{};
        funcs.move_to = &Decomposer::moveTo;
        funcs.line_to = &Decomposer::lineTo;
        funcs.conic_to = &Decomposer::conicTo;
        funcs.cubic_to = &Decomposer::cubicTo;
        if (FT_Error e = FT_Outline_Decompose(&f->glyph->outline, &funcs, &d))
            return makeError(fileName_ + ", glyph '" + g->name + "': outline cannot be read (" + ftErrorText(e) + ").");
        d.close();
        g->outline = std::move(d.outline);
        auto valid = g->outline.validate(fileName_ + ", glyph '" + g->name + "'");
        if (!valid.ok()) return makeError(valid.error());
        // Normalise orientation so the filled side has winding +1 (counter-clockwise, y up).
        if (g->outline.signedArea() < 0.0) g->outline.reverse();
    }
    const Glyph* out = g.get();
    glyphs_[index] = std::move(g);
    return out;
}

double Font::kerningEm(uint32_t left, uint32_t right) const {
    std::lock_guard lock(mutex_);
    if (!impl_ || !FT_HAS_KERNING(impl_->face)) return 0.0;
    FT_Vector k{};
    if (FT_Get_Kerning(impl_->face, left, right, FT_KERNING_UNSCALED, &k) != 0) return 0.0;
    return k.x / impl_->unitsPerEm;
}

Result<FreeTypeBitmap> Font::renderFreeType(uint32_t index, double sizePx, bool hinted, Vec2 phase) const {
    std::lock_guard lock(mutex_);
    if (!impl_) return makeError(fileName_ + ": a synthetic font has no FreeType rendering.");
    FT_Face f = impl_->face;
    FT_F26Dot6 size26 = static_cast<FT_F26Dot6>(std::lround(sizePx * 64.0));
    if (FT_Error e = FT_Set_Char_Size(f, size26, size26, 72, 72))
        return makeError(fileName_ + ": cannot set size " + std::to_string(sizePx) + " px (" + ftErrorText(e) + ").");
    FT_Vector delta{static_cast<FT_Pos>(std::lround(phase.x * 64.0)), static_cast<FT_Pos>(std::lround(-phase.y * 64.0))};
    FT_Set_Transform(f, nullptr, &delta);
    FT_Int32 flags = FT_LOAD_RENDER | FT_LOAD_NO_BITMAP | (hinted ? FT_LOAD_TARGET_NORMAL : FT_LOAD_NO_HINTING);
    FT_Error e = FT_Load_Glyph(f, index, flags);
    FT_Set_Transform(f, nullptr, nullptr);
    if (e) return makeError(fileName_ + ", glyph " + std::to_string(index) + ": FreeType cannot render it (" + ftErrorText(e) + ").");
    const FT_Bitmap& bm = f->glyph->bitmap;
    FreeTypeBitmap out;
    out.width = static_cast<int>(bm.width);
    out.height = static_cast<int>(bm.rows);
    out.left = f->glyph->bitmap_left;
    out.top = -f->glyph->bitmap_top;
    out.pixels.resize(static_cast<std::size_t>(out.width) * out.height);
    for (int y = 0; y < out.height; ++y)
        std::memcpy(&out.pixels[static_cast<std::size_t>(y) * out.width], bm.buffer + static_cast<std::ptrdiff_t>(y) * bm.pitch, out.width);
    return out;
}

}  // namespace gs
