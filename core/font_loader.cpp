#include "font_loader.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_FONT_FORMATS_H

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "curve_math.h"
#include "text_shaper.h"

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

// Reads FreeType's outline points and tags into contours of quadratics, in em units, in
// double precision. (FT_Outline_Decompose would compute TrueType's implied on-curve points as
// integer midpoints in font units, off by half a unit: visible at large sizes.) Where the glyph
// has cubics, the same contours are also kept as the font defines them (Outline::cubicContours).
Outline decomposeOutline(const FT_Outline& ft, double scale, double tolerance) {
    Outline outline;
    bool hasCubics = false;
    int start = 0;
    for (int c = 0; c < ft.n_contours; ++c) {
        int end = ft.contours[c];
        int n = end - start + 1;
        if (n <= 0) {
            start = end + 1;
            continue;
        }
        auto pt = [&](int i) { return Vec2(ft.points[start + i].x * scale, ft.points[start + i].y * scale); };
        auto tag = [&](int i) { return FT_CURVE_TAG(ft.tags[start + i]); };
        // Start on an on-curve point; a contour of only conic points starts at an implied midpoint.
        int first = -1;
        for (int i = 0; i < n; ++i)
            if (tag(i) == FT_CURVE_TAG_ON) {
                first = i;
                break;
            }
        Contour contour;
        CubicContour exact;  // the same segments, quadratics and lines raised to cubics exactly
        Vec2 startPt = first >= 0 ? pt(first) : 0.5 * (pt(0) + pt(n - 1));
        Vec2 pen = startPt;
        std::vector<Vec2> pending;  // control points since the last on-curve point
        int pendingTag = FT_CURVE_TAG_ON;
        auto emitLine = [&](Vec2 to) {
            if (to != pen) {
                contour.curves.push_back({pen, 0.5 * (pen + to), to});
                exact.curves.push_back({pen, pen + (to - pen) / 3.0, to + (pen - to) / 3.0, to});
            }
            pen = to;
        };
        auto flush = [&](Vec2 to) {
            if (pending.empty()) {
                emitLine(to);
            } else if (pendingTag == FT_CURVE_TAG_CONIC) {
                // Consecutive conic controls imply on-curve points at their midpoints.
                for (std::size_t k = 0; k < pending.size(); ++k) {
                    Vec2 next = k + 1 < pending.size() ? 0.5 * (pending[k] + pending[k + 1]) : to;
                    contour.curves.push_back({pen, pending[k], next});
                    exact.curves.push_back({pen, pen + 2.0 / 3.0 * (pending[k] - pen), next + 2.0 / 3.0 * (pending[k] - next), next});
                    pen = next;
                }
            } else {
                Vec2 c1 = pending.size() > 0 ? pending[0] : pen;
                Vec2 c2 = pending.size() > 1 ? pending[1] : c1;
                CubicCurve cubic{pen, c1, c2, to};
                if (cubic.p3 != cubic.p0 || cubic.p1 != cubic.p0 || cubic.p2 != cubic.p0) {
                    double distance = cubicToQuadratics(cubic, tolerance, contour.curves);
                    outline.cubicErrorEm = std::max(outline.cubicErrorEm, distance);
                    exact.curves.push_back(cubic);
                    hasCubics = true;
                }
                pen = to;
            }
            pending.clear();
            pendingTag = FT_CURVE_TAG_ON;
        };
        // The points after the start, once around; an all-conic contour starts at the implied
        // midpoint of its last and first points, so every point follows it.
        int count = first >= 0 ? n - 1 : n;
        for (int k = 0; k < count; ++k) {
            int i = first >= 0 ? (first + 1 + k) % n : k;
            int t = tag(i);
            if (t == FT_CURVE_TAG_ON) {
                flush(pt(i));
                continue;
            }
            if (!pending.empty() && pendingTag != t) flush(t == FT_CURVE_TAG_CONIC ? pt(i) : pending.back());
            pending.push_back(pt(i));
            pendingTag = t;
        }
        flush(startPt);
        // Remove a zero-length closing curve and make the contour exactly closed.
        if (!contour.curves.empty()) {
            contour.curves.back().p2 = contour.curves.front().p0;
            exact.curves.back().p3 = exact.curves.front().p0;
            outline.contours.push_back(std::move(contour));
            outline.cubicContours.push_back(std::move(exact));
        }
        start = end + 1;
    }
    // A glyph of quadratics (TrueType) is its own exact outline.
    if (!hasCubics) outline.cubicContours.clear();
    return outline;
}

}  // namespace

Result<std::shared_ptr<Font>> Font::load(const std::string& path, int face, double cubicToleranceEm,
                                         const std::vector<AxisValue>& variations) {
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
    font->unitsPerEm_ = f->units_per_EM;
    font->ascenderEm_ = f->ascender / impl.unitsPerEm;
    font->descenderEm_ = f->descender / impl.unitsPerEm;
    font->lineHeightEm_ = f->height / impl.unitsPerEm;
    if (font->lineHeightEm_ <= 0) font->lineHeightEm_ = font->ascenderEm_ - font->descenderEm_;
    font->underlineYEm_ = f->underline_position / impl.unitsPerEm;
    font->underlineThicknessEm_ = f->underline_thickness / impl.unitsPerEm;
    font->familyName_ = f->family_name ? f->family_name : font->fileName_;
    if (f->family_name && f->style_name) font->familyName_ += std::string(" ") + f->style_name;
    font->cubicToleranceEm_ = cubicToleranceEm;
    font->glyphCount_ = static_cast<int>(f->num_glyphs);
    FT_Select_Charmap(f, FT_ENCODING_UNICODE);
    auto instance = applyVariations(f, font->fileName_, variations);
    if (!instance.ok()) return makeError(instance.error());
    font->variations_ = instance.value();
    font->requested_ = variations;
    std::vector<float> coords;
    if (!variations.empty())
        for (double c : font->variations_.coords) coords.push_back(static_cast<float>(c));
    font->harfBuzz_ = createHarfBuzzFont(path, face, coords, font->glyphCount_);
    // Load .notdef once now, so a truncated or corrupt glyph table fails at load time.
    auto probe = font->glyph(0);
    if (!probe.ok()) return makeError(probe.error());
    return font;
}

Result<std::shared_ptr<const Font>> Font::withCubicTolerance(double toleranceEm) const {
    if (!isCff_ || toleranceEm == cubicToleranceEm_) return shared_from_this();
    std::lock_guard<std::mutex> lock(siblingsMutex_);
    auto it = siblings_.find(toleranceEm);
    if (it != siblings_.end()) return it->second;
    auto sibling = load(path_, faceIndex_, toleranceEm, requested_);
    if (!sibling.ok()) return makeError(sibling.error());
    std::shared_ptr<const Font> made = std::move(sibling.value());
    siblings_[toleranceEm] = made;
    return made;
}

std::shared_ptr<Font> Font::synthetic(const std::string& name, std::vector<Glyph> glyphs,
                                      std::vector<uint32_t> codepoints, double ascenderEm, double descenderEm) {
    std::shared_ptr<Font> font(new Font());
    font->path_ = font->fileName_ = font->familyName_ = name;
    font->ascenderEm_ = ascenderEm;
    font->descenderEm_ = descenderEm;
    font->lineHeightEm_ = ascenderEm - descenderEm;
    // Glyph 0 is an empty .notdef; the given glyphs follow from index 1.
    font->glyphs_[0] = std::make_unique<Glyph>(Glyph{0, ".notdef", {}, 0.5});
    for (std::size_t i = 0; i < glyphs.size(); ++i) {
        uint32_t index = static_cast<uint32_t>(i + 1);
        glyphs[i].index = index;
        if (glyphs[i].name.empty()) glyphs[i].name = "synthetic " + std::to_string(index);
        auto valid = glyphs[i].outline.validate(name + ", glyph '" + glyphs[i].name + "'");
        if (!valid.ok()) font->invalid_[index] = valid.error();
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
    if (auto bad = invalid_.find(index); bad != invalid_.end()) return makeError(bad->second);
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
        g->outline = decomposeOutline(f->glyph->outline, 1.0 / impl_->unitsPerEm, cubicToleranceEm_);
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
    // Load the scaled outline and render it ourselves, so the pen phase is exact (26.6) and no
    // bitmap-preset rounding moves the glyph.
    FT_Int32 flags = FT_LOAD_NO_BITMAP | (hinted ? FT_LOAD_TARGET_NORMAL : FT_LOAD_NO_HINTING);
    if (FT_Error e = FT_Load_Glyph(f, index, flags))
        return makeError(fileName_ + ", glyph " + std::to_string(index) + ": FreeType cannot load it (" + ftErrorText(e) + ").");
    FreeTypeBitmap out;
    if (f->glyph->format != FT_GLYPH_FORMAT_OUTLINE) return out;
    FT_Outline* o = &f->glyph->outline;
    FT_Outline_Translate(o, std::lround(phase.x * 64.0), std::lround(-phase.y * 64.0));
    FT_BBox box;
    FT_Outline_Get_CBox(o, &box);
    FT_Pos x0 = box.xMin & ~63, y0 = box.yMin & ~63, x1 = (box.xMax + 63) & ~63, y1 = (box.yMax + 63) & ~63;
    out.width = static_cast<int>((x1 - x0) / 64);
    out.height = static_cast<int>((y1 - y0) / 64);
    out.left = static_cast<int>(x0 / 64);
    out.top = static_cast<int>(-y1 / 64);
    if (out.width <= 0 || out.height <= 0) return FreeTypeBitmap{};
    out.pixels.assign(static_cast<std::size_t>(out.width) * out.height, 0);
    FT_Outline_Translate(o, -x0, -y0);
    // Direct (span) rendering in 256-px tiles: a long, nearly horizontal edge of a huge glyph
    // fills FreeType's cell pool in one row (error 98); clipped to a tile it does not.
    struct Target {
        FreeTypeBitmap* bm;
    } target{&out};
    auto spans = [](int y, int count, const FT_Span* span, void* user) {
        FreeTypeBitmap* b = static_cast<Target*>(user)->bm;
        int row = b->height - 1 - y;  // FreeType's y grows upwards
        if (row < 0 || row >= b->height) return;
        for (int k = 0; k < count; ++k)
            for (int x = span[k].x; x < span[k].x + span[k].len && x < b->width; ++x)
                if (x >= 0 && b->pixels[static_cast<std::size_t>(row) * b->width + x] == 0) b->pixels[static_cast<std::size_t>(row) * b->width + x] = span[k].coverage;
    };
    const int strip = 256;
    auto render = [&](FT_Outline* src) -> FT_Error {
        std::fill(out.pixels.begin(), out.pixels.end(), 0);
        for (int y = 0; y < out.height; y += strip)
            for (int x = 0; x < out.width; x += strip) {
                FT_Raster_Params params{};
                params.source = src;
                params.flags = FT_RASTER_FLAG_AA | FT_RASTER_FLAG_DIRECT | FT_RASTER_FLAG_CLIP;
                params.gray_spans = spans;
                params.user = &target;
                params.clip_box = {x, y, std::min(out.width, x + strip), std::min(out.height, y + strip)};
                if (FT_Error e = FT_Outline_Render(impl_->library, src, &params)) return e;
            }
        return 0;
    };
    FT_Error e = render(o);
    if (e)
        return makeError(fileName_ + ", glyph " + std::to_string(index) + ": FreeType cannot render it (" +
                         ftErrorText(e) + ").");
    return out;
}

}  // namespace gs
