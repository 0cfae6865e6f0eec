#include "font_variations.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_MULTIPLE_MASTERS_H
#include FT_SFNT_NAMES_H

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "font_loader.h"

namespace gs {

namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string tagText(FT_ULong tag) {
    std::string s(4, ' ');
    for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((tag >> (24 - 8 * i)) & 0xFF);
    return s;
}

// A name table entry as UTF-8: Windows Unicode (UTF-16BE; English preferred) or Macintosh Roman.
std::string sfntName(FT_Face face, FT_UInt nameId) {
    std::string best;
    int bestScore = -1;
    FT_UInt count = FT_Get_Sfnt_Name_Count(face);
    for (FT_UInt i = 0; i < count; ++i) {
        FT_SfntName n;
        if (FT_Get_Sfnt_Name(face, i, &n) != 0 || n.name_id != nameId) continue;
        std::string text;
        int score = 0;
        if (n.platform_id == 3 || n.platform_id == 0) {
            for (FT_UInt k = 0; k + 1 < n.string_len; k += 2) {
                char32_t c = static_cast<char32_t>(n.string[k] << 8 | n.string[k + 1]);
                if (c < 0x80) text += static_cast<char>(c);
                else if (c < 0x800) text += static_cast<char>(0xC0 | (c >> 6)), text += static_cast<char>(0x80 | (c & 0x3F));
                else
                    text += static_cast<char>(0xE0 | (c >> 12)), text += static_cast<char>(0x80 | ((c >> 6) & 0x3F)),
                        text += static_cast<char>(0x80 | (c & 0x3F));
            }
            score = n.language_id == 0x409 ? 3 : 2;
        } else if (n.platform_id == 1) {
            for (FT_UInt k = 0; k < n.string_len; ++k)
                if (n.string[k] < 0x80) text += static_cast<char>(n.string[k]);
            score = 1;
        }
        if (score > bestScore) best = text, bestScore = score;
    }
    return best;
}

std::string axesList(const std::vector<VariationAxis>& axes) {
    std::string s;
    for (const auto& a : axes)
        s += (s.empty() ? "" : ", ") + a.tag + " " + number(a.minValue) + "–" + number(a.maxValue);
    return s;
}

Result<void> checkAgainst(const std::vector<VariationAxis>& axes, const std::string& fileName,
                          const std::vector<AxisValue>& values) {
    for (const auto& v : values) {
        const VariationAxis* axis = nullptr;
        for (const auto& a : axes)
            if (a.tag == v.tag) axis = &a;
        if (axes.empty())
            return makeError("--variations " + v.tag + "=" + number(v.value) + ": " + fileName +
                             " is not a variable font (it has no axes).");
        if (!axis)
            return makeError("--variations: " + fileName + " has no axis '" + v.tag + "' (its axes: " + axesList(axes) + ").");
        if (v.value < axis->minValue || v.value > axis->maxValue)
            return makeError("--variations " + v.tag + "=" + number(v.value) + ": out of " + fileName + "'s range for " +
                             v.tag + " (" + axis->name + "), " + number(axis->minValue) + "–" + number(axis->maxValue) + ".");
    }
    return {};
}

}  // namespace

Result<std::vector<AxisValue>> parseVariations(const std::string& text) {
    std::vector<AxisValue> out;
    std::istringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        auto b = item.find_first_not_of(' ');
        if (b == std::string::npos) continue;
        item = item.substr(b, item.find_last_not_of(' ') - b + 1);
        auto eq = item.find('=');
        if (eq == std::string::npos)
            return makeError("--variations: '" + item + "' is not tag=value (such as wght=700).");
        std::string tag = item.substr(0, eq), value = item.substr(eq + 1);
        if (tag.empty() || tag.size() > 4)
            return makeError("--variations: '" + tag + "' in '" + item + "' is not an axis tag (four characters, such as wght).");
        tag.resize(4, ' ');
        double x = 0;
        auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
        if (value.empty() || ec != std::errc() || p != value.data() + value.size() || !std::isfinite(x))
            return makeError("--variations: '" + value + "' in '" + item + "' is not a number.");
        for (const auto& o : out)
            if (o.tag == tag) return makeError("--variations: axis '" + tag + "' is given twice.");
        out.push_back({tag, x});
    }
    return out;
}

std::string formatVariations(const std::vector<AxisValue>& values) {
    std::string s;
    for (const auto& v : values) {
        std::string tag = v.tag;
        while (!tag.empty() && tag.back() == ' ') tag.pop_back();
        s += (s.empty() ? "" : ",") + tag + "=" + number(v.value);
    }
    return s;
}

Result<void> checkVariations(const Font& font, const std::vector<AxisValue>& values) {
    return checkAgainst(font.axes(), font.fileName(), values);
}

Result<FaceVariations> applyVariations(FT_Face face, const std::string& fileName, const std::vector<AxisValue>& values) {
    FaceVariations out;
    FT_MM_Var* mm = nullptr;
    if (FT_HAS_MULTIPLE_MASTERS(face) && FT_Get_MM_Var(face, &mm) == 0) {
        for (FT_UInt i = 0; i < mm->num_axis; ++i) {
            const FT_Var_Axis& a = mm->axis[i];
            VariationAxis axis;
            axis.tag = tagText(a.tag);
            axis.name = sfntName(face, a.strid);
            if (axis.name.empty()) axis.name = a.name ? a.name : axis.tag;
            axis.minValue = a.minimum / 65536.0;
            axis.defaultValue = a.def / 65536.0;
            axis.maxValue = a.maximum / 65536.0;
            FT_UInt flags = 0;
            if (FT_Get_Var_Axis_Flags(mm, i, &flags) == 0) axis.hidden = (flags & FT_VAR_AXIS_FLAG_HIDDEN) != 0;
            out.axes.push_back(axis);
            out.coords.push_back(axis.defaultValue);
        }
        for (FT_UInt i = 0; i < mm->num_namedstyles; ++i) {
            NamedInstance inst;
            inst.name = sfntName(face, mm->namedstyle[i].strid);
            if (inst.name.empty()) inst.name = "instance " + std::to_string(i + 1);
            for (FT_UInt k = 0; k < mm->num_axis; ++k) inst.coords.push_back(mm->namedstyle[i].coords[k] / 65536.0);
            out.instances.push_back(inst);
        }
        FT_Done_MM_Var(face->glyph->library, mm);
    }
    auto ok = checkAgainst(out.axes, fileName, values);
    if (!ok.ok()) return makeError(ok.error());
    if (values.empty()) return out;
    std::vector<FT_Fixed> fixed;
    for (std::size_t i = 0; i < out.axes.size(); ++i) {
        for (const auto& v : values)
            if (v.tag == out.axes[i].tag) out.coords[i] = v.value;
        fixed.push_back(static_cast<FT_Fixed>(std::lround(out.coords[i] * 65536.0)));
        out.coords[i] = static_cast<double>(fixed.back()) / 65536.0;  // what FreeType has, for HarfBuzz too
    }
    if (FT_Error e = FT_Set_Var_Design_Coordinates(face, static_cast<FT_UInt>(fixed.size()), fixed.data()))
        return makeError(fileName + ": FreeType cannot set the variation " + formatVariations(values) + " (error " +
                         std::to_string(e) + ").");
    return out;
}

}  // namespace gs
