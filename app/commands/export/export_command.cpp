// `glyphscope export`: the command line of app/commands/export/scene_export.h, and its replay from a manifest.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "image_commands.h"
#include "scene_export.h"
#include "session.h"
#include "text_layout.h"
#include "text_scene.h"

namespace gs::cli {

namespace {

/// What a manifest fixes besides the options it sets in `a` (font, face, method, size, --set).
struct Replay {
    std::string charset, text;          // as the first export was asked
    std::vector<char32_t> codepoints;   // its characters: a charset file may have changed since
};

std::string exactNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

Result<Replay> readManifest(const std::string& path, Args& a) {
    std::ifstream in(path);
    if (!in) return makeError("--manifest: " + path + " cannot be read.");
    auto m = nlohmann::json::parse(in, nullptr, false);
    if (!m.is_object() || m.value("kind", "") != "glyphscope-export")
        return makeError("--manifest: " + path + " is not the manifest.json of a glyphscope export.");
    Replay r;
    try {
        if (!a.has("--font")) a.values["--font"] = m.at("font_path").get<std::string>();
        a.values["--face"] = std::to_string(m.at("face").get<int>());
        a.values["--method"] = m.at("method").get<std::string>();
        a.values["--size"] = exactNumber(m.at("size_px").get<double>());
        // Exports made before these were recorded: the default instance and shaping.
        if (std::string v = m.value("variations", ""); !v.empty()) a.values["--variations"] = v;
        if (m.contains("shaping")) {
            const auto& sh = m.at("shaping");
            for (const char* k : {"features", "script", "language"})
                if (std::string v = sh.at(k).get<std::string>(); !v.empty()) a.values[std::string("--") + k] = v;
            if (std::string d = sh.at("direction").get<std::string>(); d != "auto") a.values["--direction"] = d;
        }
        r.charset = m.at("charset").get<std::string>();
        r.text = m.at("text").get<std::string>();
        for (const auto& cp : m.at("codepoints")) r.codepoints.push_back(cp.get<uint32_t>());
        for (const auto& [key, value] : m.at("params").items())
            a.sets.push_back(key + "=" + (value.is_number() ? exactNumber(value.get<double>()) : value.get<std::string>()));
    } catch (const nlohmann::json::exception& e) {
        return makeError("--manifest: " + path + " lacks a field or has one of the wrong type (" + e.what() + ").");
    }
    if (r.codepoints.empty()) return makeError("--manifest: " + path + " lists no code point.");
    return r;
}

}  // namespace

Result<ExportRequest> readExportRequest(const std::vector<std::string>& argv, const std::string& commandLine) {
    auto args = parseArgs(argv, withTextOptions({"--font", "--face", "--method", "--set", "--charset", "--text", "--size",
                                                 "--out", "--manifest"}));
    if (!args.ok()) return makeError(args.error());
    Args a = args.value();
    if (!a.has("--out")) return makeError("export: --out DIR is required.");
    std::optional<Replay> replay;
    if (a.has("--manifest")) {
        for (const char* k : {"--face", "--method", "--charset", "--text", "--size", "--variations", "--features",
                              "--script", "--language", "--direction"})
            if (a.has(k))
                return makeError(std::string("export: ") + k +
                                            " comes from the manifest; only --font may override it (the font's path).");
        if (!a.sets.empty()) return makeError("export: --set comes from the manifest.");
        auto m = readManifest(a.get("--manifest"), a);
        if (!m.ok()) return makeError(m.error());
        replay = m.value();
    }
    for (const char* k : {"--font", "--method"})
        if (!a.has(k)) return makeError(std::string("export: ") + k + " is required.");
    if (a.has("--charset") && a.has("--text"))
        return makeError("export: give --charset or --text, not both (--text exports the characters of a text).");
    const bool fixedSet = replay ? !replay->charset.empty() : a.has("--charset");
    for (const std::string& k : shapingOptionNames())
        if (fixedSet && a.has(k))
            return makeError("export: " + k + " shapes a --text; a --charset exports characters, unshaped.");
    ExportRequest r;
    r.method = a.get("--method");
    if (!isMethod(r.method)) return makeError(parseMethods(r.method).error());
    auto v = expandVariants({r.method}, a.sets);
    if (!v.ok()) return makeError(v.error());
    if (v.value().size() != 1) return makeError("--set: export writes one variant; give one value per key.");
    r.settings = exportSettings(r.method, v.value().front().settings);
    auto face = parseInteger("--face", a.get("--face", "0"), 0, 1 << 16);
    if (!face.ok()) return makeError(face.error());
    r.face = face.value();
    auto size = parseNumber("--size", a.get("--size", "48"), 1, 100000);
    if (!size.ok()) return makeError(size.error());
    r.sizePx = size.value();
    if (replay) {
        r.charset = replay->charset;
        r.text = replay->text;
        r.codepoints = replay->codepoints;
    } else {
        r.charset = a.get("--charset");
        r.text = r.charset.empty() ? a.get("--text", kDefaultText) : "";
        auto cps = exportCharset(r.charset, r.text);
        if (!cps.ok()) return makeError(cps.error());
        r.codepoints = cps.value();
    }
    auto shaping = readShapingOptions(a);
    if (!shaping.ok()) return makeError(shaping.error());
    r.shaping = shaping.value();
    auto variations = readVariations(a);
    if (!variations.ok()) return makeError(variations.error());
    r.variations = variations.value();
    r.fontPath = a.get("--font");
    r.outDir = a.get("--out");
    r.commandLine = commandLine;
    return r;
}

int runExport(const std::vector<std::string>& argv, const std::string& commandLine) {
    auto request = readExportRequest(argv, commandLine);
    if (!request.ok()) return fail(kExitUsage, request.error());
    const ExportRequest& r = request.value();
    std::unique_ptr<Session> session;
    if (int rc = Session::open(r.fontPath, r.face, r.settings.font, r.variations, session)) return rc;
    auto summary = exportMethod(r, session->font);
    if (!summary.ok()) return fail(kExitRuntime, summary.error());
    for (char32_t c : summary.value().missing) {
        char cp[16];
        std::snprintf(cp, sizeof cp, "%04X", static_cast<unsigned>(c));
        warn(session->font->fileName() + " has no glyph for U+" + cp + " '" + encodeUtf8(c) +
             "'; exported as .notdef.");
    }
    std::printf("%s: %s of %d glyphs, %zu files\n", r.outDir.c_str(), r.method.c_str(), summary.value().glyphs,
                summary.value().files.size());
    return kExitOk;
}

}  // namespace gs::cli
