#include "bidi_runs.h"

#include <fribidi.h>

#include <numeric>

#include "text_shaper.h"

namespace gs {

namespace {

bool realScript(const std::string& s) { return s != "Zyyy" && s != "Zinh" && s != "Zzzz"; }

// A script per character: common and inherited characters (spaces, digits, punctuation, marks)
// join the script before them, or the first real one of the paragraph when none precedes.
std::vector<std::string> resolveScripts(const std::u32string& chars) {
    std::vector<std::string> out(chars.size());
    std::string first;
    for (char32_t c : chars)
        if (std::string s = scriptOf(c); realScript(s)) {
            first = s;
            break;
        }
    std::string last = first;
    for (std::size_t i = 0; i < chars.size(); ++i) {
        std::string s = scriptOf(chars[i]);
        if (realScript(s)) last = s;
        out[i] = last;
    }
    return out;
}

}  // namespace

Result<BidiParagraph> BidiParagraph::analyse(const std::u32string& text, std::size_t start, std::size_t end,
                                             TextDirection direction, const std::string& script) {
    BidiParagraph p;
    p.start_ = start;
    p.chars_ = text.substr(start, end - start);
    const auto n = static_cast<FriBidiStrIndex>(p.chars_.size());
    const auto* str = reinterpret_cast<const FriBidiChar*>(p.chars_.data());
    std::vector<FriBidiCharType> types(p.chars_.size());
    fribidi_get_bidi_types(str, n, types.data());
    p.types_.assign(types.begin(), types.end());
    p.levels_.assign(p.chars_.size(), 0);
    if (direction == TextDirection::Auto) {
        std::vector<FriBidiBracketType> brackets(p.chars_.size());
        fribidi_get_bracket_types(str, n, types.data(), brackets.data());
        std::vector<FriBidiLevel> levels(p.chars_.size());
        FriBidiParType base = FRIBIDI_PAR_ON;
        if (n > 0 && fribidi_get_par_embedding_levels_ex(types.data(), brackets.data(), n, &base, levels.data()) == 0)
            return makeError("the bidirectional algorithm failed on a paragraph of " + std::to_string(n) + " characters.");
        p.rtlBase_ = FRIBIDI_IS_RTL(base);
        p.levels_.assign(levels.begin(), levels.end());
    } else {
        p.rtlBase_ = direction == TextDirection::Rtl;
        p.levels_.assign(p.chars_.size(), p.rtlBase_ ? 1 : 0);
    }
    std::vector<std::string> scripts =
        script.empty() ? resolveScripts(p.chars_) : std::vector<std::string>(p.chars_.size(), script);
    for (std::size_t i = 0; i < p.chars_.size(); ++i) {
        std::string s = realScript(scripts[i]) ? scripts[i] : "";
        if (!p.runs_.empty() && p.runs_.back().level == p.levels_[i] && p.runs_.back().script == s) {
            ++p.runs_.back().length;
            continue;
        }
        p.runs_.push_back({start + i, 1, p.levels_[i], s});
    }
    return p;
}

Result<std::vector<int>> BidiParagraph::visualPositions(std::size_t lineStart, std::size_t lineEnd) const {
    const std::size_t a = lineStart - start_, len = lineEnd - lineStart;
    std::vector<FriBidiCharType> types(types_.begin(), types_.end());
    std::vector<FriBidiLevel> levels(levels_.begin(), levels_.end());
    std::vector<FriBidiStrIndex> map(chars_.size());
    std::iota(map.begin(), map.end(), 0);
    // No FRIBIDI_FLAG_REORDER_NSM: marks share their base's cluster after shaping, so the shaper
    // has already placed them.
    if (len > 0 && fribidi_reorder_line(0, types.data(), static_cast<FriBidiStrIndex>(len),
                                        static_cast<FriBidiStrIndex>(a), rtlBase_ ? FRIBIDI_PAR_RTL : FRIBIDI_PAR_LTR,
                                        levels.data(), nullptr, map.data()) == 0)
        return makeError("the bidirectional reordering failed on a line of " + std::to_string(len) + " characters.");
    std::vector<int> pos(len);
    for (std::size_t v = 0; v < len; ++v) pos[static_cast<std::size_t>(map[a + v]) - a] = static_cast<int>(v);
    return pos;
}

}  // namespace gs
