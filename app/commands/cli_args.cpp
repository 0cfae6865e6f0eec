#include "cli_args.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <epoxy/gl.h>

#include "glyph_atlas.h"

namespace gs::cli {

Result<void> checkAtlasLimit(const std::string& method, const Settings& settings, const Font& font,
                             const std::vector<uint32_t>& glyphs, double sizePx) {
    const MethodInfo* m = findMethod(method);
    if (!m || m->family != MethodFamily::Atlas) return {};
    GLint maxTex = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    double S = settings.atlas.px > 0 ? settings.atlas.px : sizePx;
    auto fits = checkAtlasBitmaps(font, glyphs, S, maxTex);
    if (!fits.ok()) return makeError("atlas: " + fits.error());
    return {};
}

std::vector<std::string> splitList(const std::string& text, char sep) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : text) {
        if (c == sep) {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(cur);
    return out;
}

Result<Args> parseArgs(const std::vector<std::string>& argv, const std::set<std::string>& valued,
                       const std::set<std::string>& flags) {
    Args a;
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& s = argv[i];
        if (s.rfind("--", 0) == 0) {
            std::string name = s, value;
            bool inlineValue = false;
            if (auto eq = s.find('='); eq != std::string::npos && s.rfind("--set", 0) != 0) {
                name = s.substr(0, eq);
                value = s.substr(eq + 1);
                inlineValue = true;
            }
            if (flags.count(name)) {
                a.flags.insert(name);
                continue;
            }
            if (!valued.count(name)) return makeError("unknown option '" + name + "' (see glyphscope --help).");
            if (!inlineValue) {
                if (i + 1 >= argv.size()) return makeError("option " + name + " needs a value.");
                value = argv[++i];
            }
            if (name == "--set") a.sets.push_back(value);
            else a.values[name] = value;
        } else {
            a.positional.push_back(s);
        }
    }
    return a;
}

Result<std::vector<double>> parseNumberList(const std::string& option, const std::string& text, double lo, double hi) {
    std::vector<double> out;
    for (const auto& part : splitList(text)) {
        auto x = parseNumber(option, part, lo, hi);
        if (!x.ok()) return makeError(x.error());
        out.push_back(x.value());
    }
    return out;
}

Result<std::vector<double>> parseTuple(const std::string& option, const std::string& text, std::size_t n) {
    auto parts = splitList(text);
    if (parts.size() != n)
        return makeError(option + ": expected " + std::to_string(n) + " comma-separated numbers, got '" + text + "'.");
    std::vector<double> out;
    for (const auto& p : parts) {
        auto x = parseNumber(option, p, -1e7, 1e7);
        if (!x.ok()) return makeError(x.error());
        out.push_back(x.value());
    }
    return out;
}

Result<std::vector<double>> parseColour(const std::string& option, const std::string& text) {
    std::string t = text;
    if (!t.empty() && t[0] == '#') t = t.substr(1);
    if (t.size() == 6 && t.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos) {
        std::vector<double> c;
        for (int i = 0; i < 3; ++i) c.push_back(std::stoi(t.substr(2 * i, 2), nullptr, 16) / 255.0);
        return c;
    }
    auto parts = splitList(text);
    if (parts.size() == 3) {
        std::vector<double> c;
        for (const auto& p : parts) {
            auto x = parseNumber(option, p, 0, 255);
            if (!x.ok()) return makeError(x.error());
            c.push_back(x.value() / 255.0);
        }
        return c;
    }
    return makeError(option + ": '" + text + "' is not a colour (rrggbb or r,g,b in 0–255).");
}

Result<std::string> parseMethod(const std::string& text, const std::string& option) {
    if (isMethod(text)) return text;
    std::string known;
    for (const auto& k : methodList()) known += (known.empty() ? "" : ", ") + k.id;
    return makeError(option + ": unknown method '" + text + "' (known: " + known + ").");
}

Result<std::vector<std::string>> parseMethods(const std::string& text, const std::string& option) {
    std::vector<std::string> out;
    if (text == "all") {
        for (const auto& m : methodList()) out.push_back(m.id);
        return out;
    }
    for (const auto& m : splitList(text)) {
        auto id = parseMethod(m, option);
        if (!id.ok()) return makeError(id.error());
        if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
    }
    return out;
}

Result<std::vector<Variant>> expandVariants(const std::vector<std::string>& methods, const std::vector<std::string>& sets) {
    struct Sweep {
        std::string key;
        std::vector<std::string> values;
    };
    std::vector<Sweep> sweeps;
    for (const auto& s : sets) {
        auto eq = s.find('=');
        if (eq == std::string::npos) return makeError("--set '" + s + "': expected key=value.");
        std::string key = s.substr(0, eq);
        const ParamSpec* spec = findParam(key);
        if (!spec) return makeError("--set: unknown key '" + key + "' (glyphscope methods lists them).");
        const auto users = usersOf(key);
        bool used = users.empty();
        for (const auto& m : methods) used = used || std::find(users.begin(), users.end(), m) != users.end();
        if (!used) return makeError("--set " + key + ": no requested method uses this key.");
        Sweep sw{key, splitList(s.substr(eq + 1))};
        // Every variant of a run shares one font (and its references): a sweep of a font key
        // would measure the first value under every label.
        if (key.rfind("font.", 0) == 0 && sw.values.size() > 1)
            return makeError("--set " + key + ": one value per run (the font is loaded once); run once per value.");
        // Validate every value now, so a bad one fails before any work.
        Settings probe;
        for (const auto& v : sw.values) {
            auto r = spec->set(probe, v);
            if (!r.ok()) return makeError("--set " + r.error());
        }
        sweeps.push_back(sw);
    }
    std::vector<Variant> out;
    for (const auto& m : methods) {
        std::vector<Variant> vs{{m, Settings{}, {}}};
        auto uses = paramsOf(m);
        for (const auto& sw : sweeps) {
            bool mine = std::find(uses.begin(), uses.end(), sw.key) != uses.end();
            std::vector<Variant> next;
            for (const auto& v : vs) {
                if (!mine) {
                    next.push_back(v);
                    continue;
                }
                for (const auto& value : sw.values) {
                    Variant nv = v;
                    (void)findParam(sw.key)->set(nv.settings, value);
                    nv.swept.emplace_back(sw.key, value);
                    next.push_back(nv);
                }
            }
            vs = next;
        }
        out.insert(out.end(), vs.begin(), vs.end());
    }
    return out;
}

std::string joinArgv(int argc, char** argv) {
    std::string s;
    for (int i = 0; i < argc; ++i) {
        if (i) s += ' ';
        s += argv[i];
    }
    return s;
}

}  // namespace gs::cli
