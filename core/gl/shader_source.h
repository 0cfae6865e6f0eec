// Shader text as the GL layer compiles it: a shaders/ file with its `#include "file"` lines
// replaced by the embedded files, and, for `glyphscope export`, with its preprocessor
// conditionals decided for a set of defines so that the text stands alone. It compiles nothing.
#pragma once
#include <string>
#include <vector>

#include "result.h"

namespace gs {

/// The embedded shaders/ file `file` with its `#include "name"` lines replaced, recursively.
Result<std::string> shaderWithIncludes(const std::string& file);

/// shaderWithIncludes(file), then every #if, #ifdef, #ifndef, #elif, #else and #endif decided
/// for `defines` (plus the text's own #define and #undef lines met on the way) and removed: what
/// the driver compiles when buildProgram(…, defines) inserts them, with no conditional and no
/// define left to set. Conditions may use defined(X), defined X, !, &&, ||, parentheses and
/// integers; anything else, or a define name still used in the text, is an error.
Result<std::string> standaloneShader(const std::string& file, const std::vector<std::string>& defines);

/// standaloneShader's second step on any text; `name` names it in the error.
Result<std::string> decideConditionals(const std::string& text, const std::vector<std::string>& defines,
                                       const std::string& name);

}  // namespace gs
