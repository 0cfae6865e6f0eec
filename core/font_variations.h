// Variable fonts through FreeType's multiple-masters API: the axes and named instances of a
// face's fvar table, "wght=700,wdth=80" settings parsed and checked against them, and the
// design coordinates Font::load sets on the face. It loads no glyphs (font_loader does).
#pragma once
#include <string>
#include <vector>

#include "result.h"

struct FT_FaceRec_;

namespace gs {

class Font;

/// One axis of a variable font, in the axis's design units.
struct VariationAxis {
    std::string tag;   // "wght"
    std::string name;  // "Weight"
    double minValue = 0, defaultValue = 0, maxValue = 0;
    bool hidden = false;  // the font asks interfaces not to show it
};

/// A named instance ("Bold"): one design coordinate per axis, fvar order.
struct NamedInstance {
    std::string name;
    std::vector<double> coords;
};

/// A requested axis value.
struct AxisValue {
    std::string tag;
    double value = 0;
    bool operator==(const AxisValue&) const = default;
};

/// What Font::load keeps of a face's variations.
struct FaceVariations {
    std::vector<VariationAxis> axes;
    std::vector<NamedInstance> instances;
    std::vector<double> coords;  // in use, one per axis (the defaults where nothing was asked)
};

/// "wght=700,wdth=80": tags of four characters, finite numbers; an empty text gives no settings.
/// A tag given twice is an error. Errors name `--variations` and the item.
Result<std::vector<AxisValue>> parseVariations(const std::string& text);
/// The inverse of parseVariations ("wght=700,wdth=80"), numbers as short as they stay exact.
std::string formatVariations(const std::vector<AxisValue>& values);

/// Checks settings against the font's axes: each tag is an axis and each value within its range.
/// The message names the font, the tag and the range ("Cantarell.otf has no axis 'wdth' (its
/// axes: wght 100–800)"; "... a font without axes").
Result<void> checkVariations(const Font& font, const std::vector<AxisValue>& values);

/// Reads `face`'s axes and named instances and, when `values` is not empty, sets its design
/// coordinates (unset axes at their defaults); `values` must have passed checkVariations'
/// rules, which this repeats with `fileName` in the message. Used by Font::load.
Result<FaceVariations> applyVariations(FT_FaceRec_* face, const std::string& fileName,
                                       const std::vector<AxisValue>& values);

}  // namespace gs
