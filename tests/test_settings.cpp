// The parameter registry (core/settings.h): typed specs, defaults read from the structs,
// values that round-trip through text, and every key writing its own field only.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "settings.h"

namespace {

using gs::ParamKind;
using gs::ParamSpec;
using gs::Settings;

// Every value each spec reads from `s`, as text, registry order.
std::vector<std::string> allValues(const Settings& s) {
    std::vector<std::string> v;
    for (const auto& p : gs::paramRegistry()) v.push_back(p.get(s));
    return v;
}

// Values that the spec allows and that are not its default: the ends of the interval, a
// middle, auto, every choice.
std::vector<std::string> otherValues(const ParamSpec& p) {
    std::vector<std::string> out;
    if (p.kind == ParamKind::Choice) {
        out = p.choices;
    } else {
        double mid = p.kind == ParamKind::Integer ? std::floor(0.5 * (p.lo + p.hi)) : 0.5 * (p.lo + p.hi);
        for (double x : {p.lo, p.hi, mid}) out.push_back(p.format(x));
        if (p.orAuto) out.push_back("auto");
    }
    std::vector<std::string> different;
    for (const auto& v : out)
        if (v != p.defaultValue) different.push_back(v);
    return different;
}

}  // namespace

TEST(Settings, EveryDefaultIsTheStructsOwnAndAllowed) {
    const Settings defaults;
    for (const auto& p : gs::paramRegistry()) {
        EXPECT_EQ(p.defaultValue, p.get(defaults)) << p.key;
        auto v = p.parse(p.defaultValue);
        ASSERT_TRUE(v.ok()) << p.key << ": the default '" << p.defaultValue << "' is refused: " << v.error();
        EXPECT_EQ(v.value(), p.read(defaults)) << p.key;
        if (p.kind == ParamKind::Choice) {
            EXPECT_LT(v.value(), static_cast<double>(p.choices.size())) << p.key;
        } else if (!p.isAuto(v.value())) {
            EXPECT_GE(v.value(), p.lo) << p.key;
            EXPECT_LE(v.value(), p.hi) << p.key;
        }
        // Back to the default from any other value gives the default struct.
        for (const auto& other : otherValues(p)) {
            Settings s;
            ASSERT_TRUE(p.set(s, other).ok()) << p.key << "=" << other;
            ASSERT_TRUE(p.set(s, p.defaultValue).ok()) << p.key;
            EXPECT_EQ(allValues(s), allValues(defaults)) << p.key << ": " << other << " then the default";
        }
    }
}

TEST(Settings, EveryKeyWritesItsOwnFieldAndRoundTrips) {
    const Settings defaults;
    const auto base = allValues(defaults);
    const auto& registry = gs::paramRegistry();
    for (std::size_t i = 0; i < registry.size(); ++i) {
        const ParamSpec& p = registry[i];
        auto others = otherValues(p);
        EXPECT_FALSE(others.empty()) << p.key << " allows only its default";
        for (const auto& v : others) {
            Settings s;
            ASSERT_TRUE(p.set(s, v).ok()) << p.key << "=" << v;
            EXPECT_EQ(p.get(s), v) << p.key;
            auto now = allValues(s);
            for (std::size_t k = 0; k < registry.size(); ++k)
                if (k != i) {
                    EXPECT_EQ(now[k], base[k]) << p.key << "=" << v << " changed " << registry[k].key;
                }
        }
    }
}

TEST(Settings, SpecsCarryTheirKindRangeAndChoicesAsValues) {
    const ParamSpec* res = gs::findParam("sdf.res");
    ASSERT_NE(res, nullptr);
    EXPECT_EQ(res->kind, ParamKind::Integer);
    EXPECT_EQ(res->lo, 4);
    EXPECT_EQ(res->hi, 1024);
    EXPECT_EQ(res->rangeText(), "4–1024");
    EXPECT_EQ(res->kindName(), "integer");
    EXPECT_TRUE(res->jsonNumber());
    const ParamSpec* px = gs::findParam("atlas.px");
    ASSERT_NE(px, nullptr);
    EXPECT_EQ(px->kind, ParamKind::Number);
    EXPECT_TRUE(px->orAuto);
    EXPECT_EQ(px->rangeText(), "4–1024|auto");
    EXPECT_EQ(px->kindName(), "number-or-auto");
    EXPECT_EQ(px->defaultValue, "auto");
    EXPECT_FALSE(px->jsonNumber());
    const ParamSpec* bands = gs::findParam("slug.hbands");
    ASSERT_NE(bands, nullptr);
    EXPECT_EQ(bands->kindName(), "integer-or-auto");
    Settings trial;
    EXPECT_FALSE(bands->set(trial, "2.5").ok());
    const ParamSpec* aa = gs::findParam("slug.aa");
    ASSERT_NE(aa, nullptr);
    EXPECT_EQ(aa->kind, ParamKind::Choice);
    EXPECT_EQ(aa->choices.front(), "avg");
    EXPECT_EQ(aa->rangeText().substr(0, 7), "avg|ss|");
    const ParamSpec* precision = gs::findParam("slug.precision");
    ASSERT_NE(precision, nullptr);
    EXPECT_TRUE(precision->jsonNumber());  // "16", "32": numbers in reports
    Settings s;
    ASSERT_TRUE(precision->set(s, "32").ok());
    EXPECT_EQ(s.slug.precision, 32);
    // Keys are unique, and every spec has a reader and a writer.
    std::set<std::string> keys;
    for (const auto& p : gs::paramRegistry()) {
        EXPECT_TRUE(keys.insert(p.key).second) << p.key;
        EXPECT_TRUE(p.read && p.write) << p.key;
        if (p.kind == ParamKind::Choice) {
            EXPECT_GE(p.choices.size(), 2u) << p.key;
        } else {
            EXPECT_LT(p.lo, p.hi) << p.key;
        }
    }
}

TEST(Settings, ParseNumberIsStrictAndNamesTheOption) {
    auto ok = gs::parseNumber("--size", "48.5", 1, 100);
    ASSERT_TRUE(ok.ok());
    EXPECT_EQ(ok.value(), 48.5);
    for (const char* bad : {"", " 4", "4 ", "0x10", "nan", "inf", "1e999", "4px", "200", "0.5"}) {
        auto r = gs::parseNumber("--size", bad, 1, 100);
        EXPECT_FALSE(r.ok()) << "'" << bad << "' was accepted";
        if (!r.ok()) {
            EXPECT_EQ(r.error().rfind("--size: ", 0), 0u) << r.error();
        }
    }
    EXPECT_FALSE(gs::parseInteger("--frames", "2.5", 1, 10).ok());
    auto n = gs::parseInteger("--frames", "7", 1, 10);
    ASSERT_TRUE(n.ok());
    EXPECT_EQ(n.value(), 7);
    // The registry's errors come from the same parser, under the key's name.
    Settings s;
    auto r = gs::applySetting(s, "sdf.spread=100");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), "sdf.spread: 100 is out of range [0.5, 64].");
}
