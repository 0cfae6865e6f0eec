// Splits a paragraph into runs of one bidirectional level and one script (the Unicode
// bidirectional algorithm through FriBidi, scripts from HarfBuzz's Unicode data), and gives a
// line's visual order. It shapes nothing and breaks no lines (text_layout does both).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "result.h"
#include "shaping_options.h"

namespace gs {

/// Characters [start, start + length) of the text: one level (odd = right to left), one script.
struct TextRun {
    std::size_t start = 0, length = 0;
    int level = 0;
    std::string script;  // ISO 15924
};

class BidiParagraph {
public:
    /// Analyses characters [start, end) of `text` (one paragraph: no line feed inside).
    /// `direction` Auto resolves levels by the bidirectional algorithm with the base direction of
    /// the first strong character; Ltr/Rtl give every character level 0/1. A non-empty `script`
    /// overrides the detected scripts.
    static Result<BidiParagraph> analyse(const std::u32string& text, std::size_t start, std::size_t end,
                                         TextDirection direction, const std::string& script);

    /// In logical order; consecutive runs differ in level or script.
    const std::vector<TextRun>& runs() const { return runs_; }
    bool rightToLeftBase() const { return rtlBase_; }
    /// For characters [lineStart, lineEnd) of the text (within the paragraph): the visual
    /// position of each, 0 = leftmost, after rules L1 (trailing white space takes the paragraph
    /// level) and L2 (reversals), as fribidi_reorder_line gives them.
    Result<std::vector<int>> visualPositions(std::size_t lineStart, std::size_t lineEnd) const;

private:
    std::u32string chars_;          // the paragraph
    std::size_t start_ = 0;         // its offset in the text
    std::vector<uint32_t> types_;   // FriBidiCharType per character
    std::vector<uint8_t> levels_;   // resolved embedding levels
    bool rtlBase_ = false;
    std::vector<TextRun> runs_;
};

}  // namespace gs
