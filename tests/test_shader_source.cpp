// core/gl/shader_source: include resolution and the preprocessor conditionals decided for a
// set of defines (what `glyphscope export` writes as standalone GLSL).
#include <gtest/gtest.h>

#include "gl_objects.h"
#include "shader_source.h"

namespace {

using gs::decideConditionals;

std::string decide(const std::string& text, const std::vector<std::string>& defines) {
    auto r = decideConditionals(text, defines, "test");
    EXPECT_TRUE(r.ok()) << r.error();
    return r.ok() ? r.value() : "";
}

TEST(ShaderSource, ConditionalsAreDecidedForTheDefines) {
    const std::string text =
        "a\n#ifdef X\nx\n#else\nnot x\n#endif\n#ifndef Y\nnot y\n#endif\n"
        "#if defined(X) && !defined(Y)\nx and not y\n#elif defined Y || defined(Z)\ny or z\n#else\nneither\n#endif\n"
        "#if 0\nnever\n#endif\n#ifdef X\n#ifdef Y\nxy\n#endif\n#endif\nb\n";
    EXPECT_EQ(decide(text, {}), "a\nnot x\nnot y\nneither\nb\n");
    EXPECT_EQ(decide(text, {"X"}), "a\nx\nnot y\nx and not y\nb\n");
    EXPECT_EQ(decide(text, {"X", "Y"}), "a\nx\ny or z\nxy\nb\n");
    EXPECT_EQ(decide(text, {"Z"}), "a\nnot x\nnot y\ny or z\nb\n");
}

TEST(ShaderSource, TheTextsOwnDefinesCountAndStay) {
    EXPECT_EQ(decide("#define K 2\n#ifdef K\nk\n#endif\n#undef K\n#ifdef K\nno\n#endif\n", {}),
              "#define K 2\nk\n#undef K\n");
    // A define named only in a comment is no use of it.
    EXPECT_EQ(decide("// X is the switch\nx\n", {"X"}), "// X is the switch\nx\n");
}

TEST(ShaderSource, WhatCannotBeDecidedIsAnErrorNamingTheLine) {
    for (const std::string& bad : {std::string("#if X > 1\n#endif\n"), std::string("#ifdef X\n"), std::string("#endif\n"),
                                   std::string("#else\n"), std::string("#if (defined(X)\n#endif\n")}) {
        auto r = decideConditionals(bad, {"X"}, "t.frag");
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_NE(r.error().find("t.frag, line"), std::string::npos) << r.error();
    }
    // A define still used as a value after the conditionals is not standalone.
    auto r = decideConditionals("float w = float(SPREAD);\n", {"SPREAD"}, "t.frag");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("SPREAD"), std::string::npos);
}

TEST(ShaderSource, EveryEmbeddedShaderStandsAloneWithoutItsDefines) {
    for (const auto& [name, text] : gs::embeddedShaders()) {
        if (name.find('.') == std::string::npos) continue;
        auto plain = gs::standaloneShader(name, {});
        ASSERT_TRUE(plain.ok()) << plain.error();
        EXPECT_EQ(plain.value().find("#include"), std::string::npos) << name;
        for (const char* directive : {"#if", "#else", "#endif", "#elif"})
            EXPECT_EQ(plain.value().find(directive), std::string::npos) << name << ": " << directive;
    }
}

}  // namespace
