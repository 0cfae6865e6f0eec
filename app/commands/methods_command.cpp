// `methods`: the method list and the parameter registry, as text or JSON.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"

namespace gs::cli {

int fail(int code, const std::string& message) {
    std::fprintf(stderr, "glyphscope: %s\n", message.c_str());
    return code;
}

void warn(const std::string& message) { std::fprintf(stderr, "glyphscope: warning: %s\n", message.c_str()); }

nlohmann::json methodsJson() {
    const Settings defaults;
    nlohmann::json j;
    j["methods"] = nlohmann::json::array();
    for (const auto& m : methodList()) {
        nlohmann::json views = nlohmann::json::array();
        for (DebugView v : m.debugViews) views.push_back(debugViewName(v));
        j["methods"].push_back({{"id", m.id},
                                {"label", methodLabel(m.id, defaults)},
                                {"thesis", m.thesis},
                                {"description", m.description},
                                {"params", paramsOf(m.id)},
                                {"family", familyName(m.family)},
                                {"corner_key", m.cornerKey},
                                {"debug_views", views},
                                {"field_views", fieldViewsName(m.fieldViews)}});
    }
    j["params"] = nlohmann::json::array();
    for (const auto& p : paramRegistry()) {
        nlohmann::json row = {{"key", p.key},           {"default", p.defaultValue}, {"units", p.unit},
                              {"range", p.rangeText()}, {"meaning", p.meaning},      {"methods", usersOf(p.key)},
                              {"kind", p.kindName()}};
        // The typed form of the range: an interval (with or without "auto") or the choices.
        if (p.kind == ParamKind::Choice) {
            row["choices"] = p.choices;
        } else {
            const bool whole = p.kind == ParamKind::Integer;
            row["lo"] = whole ? nlohmann::json(static_cast<long>(p.lo)) : nlohmann::json(p.lo);
            row["hi"] = whole ? nlohmann::json(static_cast<long>(p.hi)) : nlohmann::json(p.hi);
            row["auto"] = p.orAuto;
        }
        j["params"].push_back(row);
    }
    return j;
}

std::string methodsText() {
    const Settings defaults;
    std::string out = "Methods:\n";
    char line[512];
    for (const auto& m : methodList()) {
        std::snprintf(line, sizeof line, "  %-16s %-20s thesis %-7s %s\n", m.id.c_str(), methodLabel(m.id, defaults).c_str(),
                      m.thesis.c_str(), m.description.c_str());
        out += line;
    }
    out += "\nParameters (--set key=value; key=v1,v2 sweeps):\n";
    for (const auto& p : paramRegistry()) {
        std::string users;
        for (const auto& u : usersOf(p.key)) users += (users.empty() ? "" : ",") + u;
        std::snprintf(line, sizeof line, "  %-28s default %-9s %-12s %-22s %s%s\n", p.key.c_str(), p.defaultValue.c_str(),
                      p.unit.c_str(), p.rangeText().c_str(), p.meaning.c_str(),
                      users.empty() ? "" : (" [" + users + "]").c_str());
        out += line;
    }
    return out;
}

int runMethods(const std::vector<std::string>& argv) {
    auto args = parseArgs(argv, {}, {"--json"});
    if (!args.ok()) return fail(kExitUsage, args.error());
    if (args.value().flags.count("--json")) std::cout << methodsJson().dump(2) << "\n";
    else std::cout << methodsText();
    return kExitOk;
}

}  // namespace gs::cli
