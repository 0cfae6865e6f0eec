// The exported shaders: each program's files as standalone GLSL (core/gl/shader_source.h) with
// a header comment naming the vertex inputs, uniforms and textures found in the text itself,
// each with what the method's writer says to set it to.
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "export_parts.h"
#include "shader_source.h"

namespace gs::cli {

namespace {

struct Declared {
    std::string type, name, comment;
    int location = -1;
};

std::string trimComment(std::string c) {
    auto at = c.find("//");
    if (at == std::string::npos) return "";
    c = c.substr(at + 2);
    auto b = c.find_first_not_of(' ');
    return b == std::string::npos ? "" : c.substr(b);
}

void scan(const std::string& text, std::vector<Declared>& inputs, std::vector<Declared>& uniforms) {
    static const std::regex in(R"(^\s*layout\s*\(\s*location\s*=\s*(\d+)\s*\)\s*in\s+(\w+)\s+(\w+)\s*;(.*)$)");
    static const std::regex uni(R"(^\s*uniform\s+(\w+)\s+(\w+)\s*;(.*)$)");
    std::istringstream lines(text);
    std::string line;
    std::smatch m;
    while (std::getline(lines, line)) {
        if (std::regex_match(line, m, in)) inputs.push_back({m[2], m[3], trimComment(m[4]), std::stoi(m[1])});
        else if (std::regex_match(line, m, uni)) uniforms.push_back({m[1], m[2], trimComment(m[3])});
    }
}

// "// " before every line of `text`, wrapped at 100 columns with `indent` on continuation lines.
std::string commentLines(const std::string& text, const std::string& indent = "") {
    std::string out;
    std::istringstream paragraphs(text);
    std::string para;
    while (std::getline(paragraphs, para)) {
        std::istringstream words(para);
        std::string w, line = "//";
        std::size_t lead = para.find_first_not_of(' ');
        std::string first = lead == std::string::npos ? "" : para.substr(0, lead);
        line += first.empty() ? "" : first;
        bool any = false;
        while (words >> w) {
            if (any && line.size() + 1 + w.size() > 100) {
                out += line + "\n";
                line = "//" + first + indent;
            }
            line += " " + w;
            any = true;
        }
        out += line + "\n";
    }
    return out;
}

}  // namespace

ShaderNotes baseShaderNotes(bool field) {
    ShaderNotes n;
    n.uniforms["uTransform"] = "layout px → clip space; for a W × H target with y down: x' = 2x/W − 1, y' = 1 − 2y/H.";
    n.uniforms["uColor"] = "the text colour, straight alpha; the output is premultiplied.";
    n.uniforms["uSizePx"] = "layout px per em: the size the text is laid out at.";
    if (field) {
        n.uniforms["uAtlasSize"] = "(atlas.width, atlas.height), texels.";
        n.uniforms["uSpread"] = "atlas.distanceRange / 2: the texels the encoded distance spans each side of the edge.";
        n.uniforms["uFieldRes"] = "atlas.size: field texels per em.";
    }
    return n;
}

Result<void> writeShaders(ExportContext& c, const ShaderNotes& notes) {
    const auto programs = c.renderer.programs();
    if (programs.empty()) return makeError("export: " + c.request.method + " names no shader program.");
    std::map<std::string, std::vector<std::string>> written;  // file → its defines
    Json list = Json::array();
    for (const ProgramSource& p : programs) {
        list.push_back({{"role", p.role}, {"vertex", p.vertFile}, {"fragment", p.fragFile}, {"defines", p.defines}});
        for (const std::string& file : {p.vertFile, p.fragFile}) {
            if (auto it = written.find(file); it != written.end()) {
                if (it->second != p.defines)
                    return makeError("export: " + file + " is used with two sets of defines; the export has one file a name.");
                continue;
            }
            written[file] = p.defines;
            auto text = standaloneShader(file, p.defines);
            if (!text.ok()) return makeError("export: " + text.error());
            std::vector<Declared> inputs, uniforms;
            scan(text.value(), inputs, uniforms);
            std::string defs;
            for (const auto& d : p.defines) defs += (defs.empty() ? "" : ", ") + d;
            std::string h;
            h += commentLines(file + ": Glyphscope " + std::string(GLYPHSCOPE_VERSION) + " export of " +
                              methodLabel(c.request.method, c.request.settings) + " (" + c.request.method +
                              "), standalone GLSL 4.50: shaders/" + file + " with its #includes resolved and the " +
                              "defines of these parameters decided (" + (defs.empty() ? "none" : defs) +
                              "). Program " + (p.role == "main" ? "" : "'" + p.role + "' ") + "= " + p.vertFile +
                              " + " + p.fragFile + ".");
            if (!inputs.empty()) {
                h += "//\n" + commentLines("Vertex buffer: " + notes.vertexLayout, "  ");
                for (const auto& d : inputs)
                    h += commentLines("  location " + std::to_string(d.location) + ": " + d.type + " " + d.name +
                                          (d.comment.empty() ? "" : " (" + d.comment + ")"),
                                      "    ");
            }
            std::string uniformText, textureText;
            for (const auto& u : uniforms) {
                auto note = notes.uniforms.find(u.name);
                std::string what = note != notes.uniforms.end() ? note->second
                                   : u.comment.empty()           ? "(undocumented)"
                                                                 : u.comment;
                std::string line = commentLines("  " + u.type + " " + u.name + ": " + what, "    ");
                (u.type.rfind("sampler", 0) == 0 || u.type.rfind("usampler", 0) == 0 ? textureText : uniformText) += line;
            }
            if (!uniformText.empty()) h += "//\n// Uniforms:\n" + uniformText;
            if (!textureText.empty()) h += "//\n// Textures (set each sampler to its unit with glUniform1i):\n" + textureText;
            if (!notes.drawing.empty()) h += "//\n" + commentLines("Drawing: " + notes.drawing, "  ");
            auto w = c.folder.writeText(file, h + "\n#version 450 core\n" + text.value());
            if (!w.ok()) return w;
        }
    }
    c.manifestExtra["programs"] = list;
    return {};
}

}  // namespace gs::cli
