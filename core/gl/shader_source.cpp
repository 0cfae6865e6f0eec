#include "shader_source.h"

#include <cctype>
#include <set>
#include <sstream>

#include "gl_objects.h"

namespace gs {

namespace {

Result<std::string> resolveIncludes(const std::string& name, int depth) {
    const auto& files = embeddedShaders();
    auto it = files.find(name);
    if (it == files.end()) return makeError("Shader file '" + name + "' is not embedded in this build.");
    if (depth > 8) return makeError("Shader '" + name + "': includes nest too deeply.");
    std::istringstream in(it->second);
    std::string line, out;
    while (std::getline(in, line)) {
        auto pos = line.find("#include \"");
        if (pos != std::string::npos && line.find_first_not_of(" \t") == pos) {
            auto end = line.find('"', pos + 10);
            if (end == std::string::npos) return makeError("Shader '" + name + "': an #include has no closing quote.");
            auto inc = resolveIncludes(line.substr(pos + 10, end - pos - 10), depth + 1);
            if (!inc.ok()) return inc;
            out += inc.value();
        } else {
            out += line + "\n";
        }
    }
    return out;
}

// [SECTION] conditions: defined(X), !, &&, || and integers, by recursive descent

class Condition {
public:
    Condition(const std::string& text, const std::set<std::string>& defined) : defined_(defined) {
        for (std::size_t i = 0; i < text.size();) {
            char c = text[i];
            if (std::isspace(static_cast<unsigned char>(c))) {
                ++i;
            } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
                std::size_t j = i;
                while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
                tokens_.push_back(text.substr(i, j - i));
                i = j;
            } else if ((c == '&' || c == '|') && i + 1 < text.size() && text[i + 1] == c) {
                tokens_.push_back(text.substr(i, 2));
                i += 2;
            } else {
                tokens_.push_back(std::string(1, c));
                ++i;
            }
        }
    }
    /// The condition's value, or an error naming what it cannot decide.
    Result<bool> value() {
        auto v = orExpr();
        if (v.ok() && pos_ != tokens_.size()) return makeError("unexpected '" + tokens_[pos_] + "'");
        return v;
    }

private:
    bool next(const std::string& t) {
        if (pos_ < tokens_.size() && tokens_[pos_] == t) return ++pos_, true;
        return false;
    }
    Result<bool> orExpr() {
        auto v = andExpr();
        while (v.ok() && next("||")) {
            auto r = andExpr();
            if (!r.ok()) return r;
            v = v.value() || r.value();
        }
        return v;
    }
    Result<bool> andExpr() {
        auto v = unary();
        while (v.ok() && next("&&")) {
            auto r = unary();
            if (!r.ok()) return r;
            v = v.value() && r.value();
        }
        return v;
    }
    Result<bool> unary() {
        if (next("!")) {
            auto v = unary();
            if (!v.ok()) return v;
            return !v.value();
        }
        if (next("(")) {
            auto v = orExpr();
            if (!v.ok()) return v;
            if (!next(")")) return makeError("a '(' is not closed");
            return v;
        }
        if (next("defined")) {
            bool paren = next("(");
            if (pos_ >= tokens_.size()) return makeError("defined without a name");
            bool is = defined_.count(tokens_[pos_++]) > 0;
            if (paren && !next(")")) return makeError("defined( is not closed");
            return is;
        }
        if (pos_ >= tokens_.size()) return makeError("the condition ends early");
        const std::string& t = tokens_[pos_++];
        if (std::isdigit(static_cast<unsigned char>(t[0]))) {
            for (char c : t)
                if (!std::isdigit(static_cast<unsigned char>(c))) return makeError("'" + t + "' is not a decimal integer");
            return t.find_first_not_of('0') != std::string::npos;
        }
        return makeError("'" + t + "' is not defined(NAME), !, &&, ||, ( ) or an integer");
    }

    const std::set<std::string>& defined_;
    std::vector<std::string> tokens_;
    std::size_t pos_ = 0;
};

// The directive of a line ("if", "endif", …) and what follows it, comments removed; empty
// when the line is not a preprocessor line.
bool splitDirective(const std::string& line, std::string& name, std::string& rest) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line[i] != '#') return false;
    i = line.find_first_not_of(" \t", i + 1);
    std::size_t j = i;
    while (j < line.size() && std::isalpha(static_cast<unsigned char>(line[j]))) ++j;
    name = i == std::string::npos ? "" : line.substr(i, j - i);
    rest = j < line.size() ? line.substr(j) : "";
    if (auto c = rest.find("//"); c != std::string::npos) rest.erase(c);
    return true;
}

std::string firstWord(const std::string& text) {
    std::istringstream in(text);
    std::string w;
    in >> w;
    return w;
}

// The text without its // and /* */ comments (a define's name in a comment is no use of it).
std::string withoutComments(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 2, "//") == 0) {
            while (i < text.size() && text[i] != '\n') ++i;
            out += '\n';
        } else if (text.compare(i, 2, "/*") == 0) {
            auto end = text.find("*/", i + 2);
            i = end == std::string::npos ? text.size() : end + 1;
            out += ' ';
        } else {
            out += text[i];
        }
    }
    return out;
}

bool usesName(const std::string& text, const std::string& name) {
    for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
        auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
        bool before = at > 0 && word(text[at - 1]);
        bool after = at + name.size() < text.size() && word(text[at + name.size()]);
        if (!before && !after) return true;
    }
    return false;
}

}  // namespace

Result<std::string> shaderWithIncludes(const std::string& file) { return resolveIncludes(file, 0); }

Result<std::string> standaloneShader(const std::string& file, const std::vector<std::string>& defines) {
    auto text = shaderWithIncludes(file);
    if (!text.ok()) return text;
    return decideConditionals(text.value(), defines, file + " (includes resolved)");
}

Result<std::string> decideConditionals(const std::string& text, const std::vector<std::string>& defines,
                                       const std::string& file) {
    std::set<std::string> defined(defines.begin(), defines.end());
    struct Frame {
        bool outerActive, active, taken;
    };
    std::vector<Frame> stack;
    bool active = true;
    std::istringstream in(text);
    std::string line, out;
    int lineNo = 0;
    auto fail = [&](const std::string& why) {
        return makeError("Shader " + file + ", line " + std::to_string(lineNo) + ": " + why + ".");
    };
    while (std::getline(in, line)) {
        ++lineNo;
        std::string name, rest;
        if (!splitDirective(line, name, rest)) {
            if (active) out += line + "\n";
            continue;
        }
        if (name == "ifdef" || name == "ifndef" || name == "if") {
            bool value = false;
            if (name == "if") {
                auto v = Condition(rest, defined).value();
                if (!v.ok()) return fail("#if " + v.error());
                value = v.value();
            } else {
                std::string macro = firstWord(rest);
                if (macro.empty()) return fail("#" + name + " without a name");
                value = defined.count(macro) > 0;
                if (name == "ifndef") value = !value;
            }
            stack.push_back({active, active && value, value});
            active = stack.back().active;
        } else if (name == "elif") {
            if (stack.empty()) return fail("#elif without #if");
            Frame& f = stack.back();
            auto v = Condition(rest, defined).value();
            if (!v.ok()) return fail("#elif " + v.error());
            f.active = f.outerActive && !f.taken && v.value();
            f.taken = f.taken || v.value();
            active = f.active;
        } else if (name == "else") {
            if (stack.empty()) return fail("#else without #if");
            Frame& f = stack.back();
            f.active = f.outerActive && !f.taken;
            f.taken = true;
            active = f.active;
        } else if (name == "endif") {
            if (stack.empty()) return fail("#endif without #if");
            active = stack.back().outerActive;
            stack.pop_back();
        } else if (active) {
            if (name == "define") defined.insert(firstWord(rest));
            if (name == "undef") defined.erase(firstWord(rest));
            out += line + "\n";
        }
    }
    if (!stack.empty()) return fail("an #if is not closed by the end of the file");
    const std::string code = withoutComments(out);
    for (const auto& d : defines)
        if (usesName(code, d)) return makeError("Shader " + file + " still uses the define " + d + " once its conditionals are decided.");
    return out;
}

}  // namespace gs
