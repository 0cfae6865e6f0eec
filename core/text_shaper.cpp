#include "text_shaper.h"

#include <hb-ot.h>
#include <hb.h>

#include <algorithm>

namespace gs {

namespace {

// HarfBuzz positions come in 1/64 font unit: exact for static fonts, and a variable instance's
// fractional advances keep six bits.
constexpr int kSubUnits = 64;

std::vector<hb_feature_t> parseFeatures(const std::string& features) {
    std::vector<hb_feature_t> out;
    for (const auto& item : featureItems(features)) {
        hb_feature_t f;
        if (hb_feature_from_string(item.c_str(), static_cast<int>(item.size()), &f)) out.push_back(f);
    }
    return out;
}

hb_tag_t scriptTag(const std::string& script) {
    return hb_tag_from_string(script.c_str(), static_cast<int>(script.size()));
}

Result<std::vector<ShapedGlyph>> shapeWithHarfBuzz(hb_font_t* hb, const ShapeRequest& r) {
    hb_buffer_t* buf = hb_buffer_create();
    const std::u32string& text = *r.text;
    hb_buffer_add_utf32(buf, reinterpret_cast<const uint32_t*>(text.data()), static_cast<int>(text.size()),
                        static_cast<unsigned>(r.start), static_cast<int>(r.length));
    hb_buffer_set_direction(buf, r.rightToLeft ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
    if (!r.script.empty()) hb_buffer_set_script(buf, hb_script_from_iso15924_tag(scriptTag(r.script)));
    if (!r.language.empty()) hb_buffer_set_language(buf, hb_language_from_string(r.language.c_str(), -1));
    hb_buffer_guess_segment_properties(buf);  // fills only what is still unset (the script)
    std::vector<hb_feature_t> features = parseFeatures(r.features);
    hb_shape(hb, buf, features.data(), static_cast<unsigned>(features.size()));
    unsigned n = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &n);
    const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &n);
    int xScale = 1, yScale = 1;
    hb_font_get_scale(hb, &xScale, &yScale);
    std::vector<ShapedGlyph> out(n);
    for (unsigned i = 0; i < n; ++i) {
        out[i].glyph = info[i].codepoint;
        out[i].cluster = info[i].cluster;
        out[i].advanceEm = static_cast<double>(pos[i].x_advance) / xScale;
        out[i].offsetXEm = static_cast<double>(pos[i].x_offset) / xScale;
        out[i].offsetYEm = static_cast<double>(pos[i].y_offset) / yScale;
    }
    hb_buffer_destroy(buf);
    return out;
}

// No OpenType tables: a glyph per character, the advance from the outline loader, 'kern' pairs.
Result<std::vector<ShapedGlyph>> shapePlain(const Font& font, const ShapeRequest& r) {
    std::vector<ShapedGlyph> out;
    const std::u32string& text = *r.text;
    for (std::size_t i = r.start; i < r.start + r.length; ++i) {
        uint32_t gi = font.glyphIndex(text[i]);
        auto g = font.glyph(gi);
        if (!g.ok()) return makeError(g.error());
        if (!out.empty()) out.back().advanceEm += font.kerningEm(out.back().glyph, gi);
        out.push_back({gi, static_cast<uint32_t>(i), g.value()->advanceEm, 0, 0});
    }
    if (r.rightToLeft) std::reverse(out.begin(), out.end());
    return out;
}

}  // namespace

bool shapesWithHarfBuzz(const Font& font) { return font.harfBuzzFont() != nullptr; }

Result<std::vector<ShapedGlyph>> shapeRun(const Font& font, const ShapeRequest& run) {
    if (hb_font_t* hb = font.harfBuzzFont()) return shapeWithHarfBuzz(hb, run);
    return shapePlain(font, run);
}

std::string scriptOf(char32_t c) {
    hb_script_t s = hb_unicode_script(hb_unicode_funcs_get_default(), c);
    char tag[5] = {0};
    hb_tag_to_string(hb_script_to_iso15924_tag(s), tag);
    return tag;
}

std::vector<std::string> featuresMissingFrom(const Font& font, const std::string& features) {
    std::vector<std::string> missing;
    hb_font_t* hb = font.harfBuzzFont();
    if (!hb) return missing;
    hb_face_t* face = hb_font_get_face(hb);
    for (const auto& f : parseFeatures(features)) {
        bool found = false;
        for (hb_tag_t table : {HB_OT_TAG_GSUB, HB_OT_TAG_GPOS}) {
            unsigned count = hb_ot_layout_table_get_feature_tags(face, table, 0, nullptr, nullptr);
            std::vector<hb_tag_t> tags(count);
            hb_ot_layout_table_get_feature_tags(face, table, 0, &count, tags.data());
            found = found || std::find(tags.begin(), tags.end(), f.tag) != tags.end();
        }
        // 'kern' also reads the legacy kern table.
        if (!found && f.tag == HB_TAG('k', 'e', 'r', 'n')) {
            hb_blob_t* kern = hb_face_reference_table(face, HB_TAG('k', 'e', 'r', 'n'));
            found = hb_blob_get_length(kern) > 0;
            hb_blob_destroy(kern);
        }
        if (!found) {
            char tag[5] = {0};
            hb_tag_to_string(f.tag, tag);
            missing.push_back(tag);
        }
    }
    return missing;
}

std::shared_ptr<hb_font_t> createHarfBuzzFont(const std::string& path, int face, const std::vector<float>& coords,
                                              int glyphCount) {
    hb_blob_t* blob = hb_blob_create_from_file_or_fail(path.c_str());
    if (!blob) return nullptr;
    hb_face_t* hbFace = hb_face_create(blob, static_cast<unsigned>(face));
    hb_blob_destroy(blob);
    if (static_cast<int>(hb_face_get_glyph_count(hbFace)) != glyphCount || glyphCount == 0) {
        hb_face_destroy(hbFace);
        return nullptr;
    }
    hb_font_t* font = hb_font_create(hbFace);
    int scale = static_cast<int>(hb_face_get_upem(hbFace)) * kSubUnits;
    hb_face_destroy(hbFace);
    hb_font_set_scale(font, scale, scale);
    if (!coords.empty()) hb_font_set_var_coords_design(font, coords.data(), static_cast<unsigned>(coords.size()));
    hb_font_make_immutable(font);  // shaped from several threads at once (hb_shape only reads it)
    return std::shared_ptr<hb_font_t>(font, hb_font_destroy);
}

}  // namespace gs
