// The shaping controls shared by every command that lays out text and by the inspector:
// OpenType features (HarfBuzz's syntax), script, language and direction overrides, each
// checked here so a bad one is a usage error naming it. It shapes nothing (text_shaper does).
#pragma once
#include <string>
#include <vector>

#include "result.h"

namespace gs {

/// Auto: runs split by the Unicode bidirectional algorithm (FriBidi), each shaped in its own
/// direction and reordered to visual order per line. Ltr/Rtl: the whole text shaped in that
/// direction as one level, no reordering (as `hb-shape --direction` does).
enum class TextDirection { Auto, Ltr, Rtl };

struct ShapingOptions {
    std::string features;   // HarfBuzz syntax, comma-separated: "kern=0,liga=0,smcp"; "" = the font's defaults
    std::string script;     // ISO 15924 tag ("Arab"); "" = detected per run
    std::string language;   // BCP 47 tag ("ar", "hi-IN"); "" = none (the font's default language system)
    TextDirection direction = TextDirection::Auto;

    bool operator==(const ShapingOptions&) const = default;
};

/// "auto", "ltr", "rtl"; anything else (vertical ttb/btt included) is an error naming the option.
Result<TextDirection> parseDirection(const std::string& text);
std::string directionName(TextDirection d);

/// Checks every field: each feature parses (hb_feature_from_string) and names a tag of the
/// OpenType feature registry; the script is an ISO 15924 code HarfBuzz knows; the language is
/// a well-formed BCP 47 tag. Errors name the option and the value ("--features: unknown feature
/// tag 'smpc' in 'smpc' ...").
Result<void> validateShaping(const ShapingOptions& options);

/// The feature list split at commas, spaces trimmed, empty items dropped.
std::vector<std::string> featureItems(const std::string& features);

/// The script's canonical tag ("arab" → "Arab"), or "" when `tag` is not a script HarfBuzz knows.
std::string canonicalScript(const std::string& tag);

}  // namespace gs
