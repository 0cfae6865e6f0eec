#include "shaping_options.h"

#include <hb.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace gs {

namespace {

// The OpenType feature tag registry (Microsoft's "Registered features" list), cv01–cv99 and
// ss01–ss20 are checked apart.
const char* const kRegisteredFeatures =
    "aalt abvf abvm abvs afrc akhn blwf blwm blws calt case ccmp cfar chws cjct clig cpct cpsp cswh curs "
    "c2pc c2sc dist dlig dnom dtls expt falt fin2 fin3 fina flac frac fwid half haln halt hist hkna hlig "
    "hngl hojo hwid init isol ital jalt jp78 jp83 jp90 jp04 kern lfbd liga ljmo lnum locl ltra ltrm mark "
    "med2 medi mgrk mkmk mset nalt nlck nukt numr onum opbd ordn ornm palt pcap pkna pnum pref pres pstf "
    "psts pwid qwid rand rclt rkrf rlig rphf rtbd rtla rtlm ruby rvrn salt sinf size smcp smpl ssty stch "
    "subs sups swsh titl tjmo tnam tnum trad twid unic valt vatu vchw vert vhal vjmo vkna vkrn vpal vrt2 "
    "vrtr zero";

// ISO 15924 codes of the scripts HarfBuzz 6 knows (hb-common.h's hb_script_t).
const char* const kScripts =
    "Adlm Aghb Ahom Arab Armi Armn Avst Bali Bamu Bass Batk Beng Bhks Bopo Brah Brai Bugi Buhd Cakm "
    "Cans Cari Cham Cher Chrs Copt Cpmn Cprt Cyrl Deva Diak Dogr Dsrt Dupl Egyp Elba Elym Ethi Geor "
    "Glag Gong Gonm Goth Gran Grek Gujr Guru Hang Hani Hano Hatr Hebr Hira Hluw Hmng Hmnp Hung Ital "
    "Java Kali Kana Kawi Khar Khmr Khoj Kits Knda Kthi Lana Laoo Latn Lepc Limb Lina Linb Lisu Lyci "
    "Lydi Mahj Maka Mand Mani Marc Medf Mend Merc Mero Mlym Modi Mong Mroo Mtei Mult Mymr Nagm Nand "
    "Narb Nbat Newa Nkoo Nshu Ogam Olck Orkh Orya Osge Osma Ougr Palm Pauc Perm Phag Phli Phlp Phnx "
    "Plrd Prti Rjng Rohg Runr Samr Sarb Saur Sgnw Shaw Shrd Sidd Sind Sinh Sogd Sogo Sora Soyo Sund "
    "Sylo Syrc Tagb Takr Tale Talu Taml Tang Tavt Telu Tfng Tglg Thaa Thai Tibt Tirh Tnsa Toto Ugar "
    "Vaii Vith Wara Wcho Xpeo Xsux Yezi Yiii Zanb Zinh Zmth Zyyy Zzzz ";

bool inList(const char* list, const std::string& tag) {
    std::istringstream in(list);
    std::string w;
    while (in >> w)
        if (w == tag) return true;
    return false;
}

bool registeredFeature(const std::string& tag) {
    auto numbered = [&](const char* prefix, int hi) {
        if (tag.size() != 4 || tag.compare(0, 2, prefix) != 0 || !std::isdigit(static_cast<unsigned char>(tag[2])) ||
            !std::isdigit(static_cast<unsigned char>(tag[3])))
            return false;
        int n = (tag[2] - '0') * 10 + (tag[3] - '0');
        return n >= 1 && n <= hi;
    };
    return numbered("cv", 99) || numbered("ss", 20) || inList(kRegisteredFeatures, tag);
}

std::string trim(const std::string& s) {
    auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// BCP 47, loosely: a 2–3 letter (or 4–8 letter) primary subtag, then subtags of 1–8 letters or digits.
bool wellFormedLanguage(const std::string& tag) {
    std::istringstream in(tag);
    std::string part;
    bool first = true;
    while (std::getline(in, part, '-')) {
        if (part.empty() || part.size() > 8) return false;
        for (char c : part)
            if (!std::isalnum(static_cast<unsigned char>(c)) || (first && !std::isalpha(static_cast<unsigned char>(c))))
                return false;
        if (first && (part.size() < 2 || part.size() == 4) && part != "x" && part != "i") return false;
        first = false;
    }
    return !first && tag.back() != '-';
}

}  // namespace

Result<TextDirection> parseDirection(const std::string& text) {
    if (text == "auto" || text.empty()) return TextDirection::Auto;
    if (text == "ltr") return TextDirection::Ltr;
    if (text == "rtl") return TextDirection::Rtl;
    if (text == "ttb" || text == "btt")
        return makeError("--direction: vertical text ('" + text + "') is not supported; use auto, ltr or rtl.");
    return makeError("--direction: '" + text + "' is not a direction (auto, ltr or rtl).");
}

std::string directionName(TextDirection d) {
    switch (d) {
        case TextDirection::Auto: return "auto";
        case TextDirection::Ltr: return "ltr";
        case TextDirection::Rtl: return "rtl";
    }
    return "auto";
}

std::vector<std::string> featureItems(const std::string& features) {
    std::vector<std::string> out;
    std::istringstream in(features);
    std::string item;
    while (std::getline(in, item, ','))
        if (std::string t = trim(item); !t.empty()) out.push_back(t);
    return out;
}

std::string canonicalScript(const std::string& tag) {
    if (tag.size() != 4) return "";
    std::string t = tag;
    t[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(t[0])));
    for (int i = 1; i < 4; ++i) t[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(t[i])));
    return inList(kScripts, t) ? t : "";
}

Result<void> validateShaping(const ShapingOptions& o) {
    for (const auto& item : featureItems(o.features)) {
        hb_feature_t f;
        if (!hb_feature_from_string(item.c_str(), static_cast<int>(item.size()), &f))
            return makeError("--features: '" + item + "' is not a feature setting (HarfBuzz syntax: kern=0, liga, +smcp, -calt, aalt=2).");
        char tag[5] = {0};
        hb_tag_to_string(f.tag, tag);
        std::string t = trim(tag);
        if (!registeredFeature(t))
            return makeError("--features: unknown feature tag '" + t + "' in '" + item +
                             "' (not in the OpenType feature registry).");
    }
    if (!o.script.empty() && canonicalScript(o.script).empty())
        return makeError("--script: unknown script '" + o.script + "' (an ISO 15924 code such as Latn, Arab, Deva).");
    if (!o.language.empty() && !wellFormedLanguage(o.language))
        return makeError("--language: '" + o.language + "' is not a BCP 47 language tag (such as en, ar, hi-IN).");
    return {};
}

}  // namespace gs
