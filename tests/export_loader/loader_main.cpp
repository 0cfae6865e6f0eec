// gs_export_loader DIR --out OUT.png [--text S] [--size PX] [--origin X,Y] [--width W --height H]
// Draws a text from a `glyphscope export` folder (black on white, 8-bit grey) as an engine would.
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "loader.h"

namespace loader {

nlohmann::json readJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Failure(path + ": cannot be read");
    auto j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) throw Failure(path + ": not JSON");
    return j;
}

namespace {

std::u32string utf8(const std::string& s) {
    std::u32string out;
    for (std::size_t i = 0; i < s.size();) {
        unsigned char c = s[i];
        int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : 3;
        char32_t cp = n == 0 ? c : c & (0x3F >> n);
        for (int k = 1; k <= n && i + k < s.size(); ++k) cp = (cp << 6) | (s[i + k] & 0x3F);
        out.push_back(cp);
        i += n + 1;
    }
    return out;
}

}  // namespace

std::vector<Placed> layoutText(const nlohmann::json& layout, const std::u32string& text, double size, double originX,
                               double originY) {
    std::map<uint32_t, const nlohmann::json*> glyphs;
    // By code point; the shaped text's glyphs without one (index only) are for a shaping engine.
    for (const auto& g : layout.at("glyphs"))
        if (g.contains("unicode")) glyphs[g.at("unicode").get<uint32_t>()] = &g;
    std::map<std::pair<uint32_t, uint32_t>, double> kerning;
    for (const auto& k : layout.at("kerning"))
        kerning[{k.at("unicode1").get<uint32_t>(), k.at("unicode2").get<uint32_t>()}] = k.at("advance").get<double>();
    const double lineHeight = layout.at("metrics").at("lineHeight").get<double>();
    std::vector<Placed> out;
    double x = originX, y = originY;
    uint32_t prev = 0;
    bool prevIsGlyph = false;
    for (char32_t cp : text) {
        if (cp == U'\n') {
            x = originX;
            y += lineHeight * size;
            prevIsGlyph = false;
            continue;
        }
        auto it = glyphs.find(cp);
        if (it == glyphs.end()) throw Failure("the export has no glyph for U+" + std::to_string(cp));
        const nlohmann::json& g = *it->second;
        if (prevIsGlyph) {
            auto k = kerning.find({prev, static_cast<uint32_t>(cp)});
            if (k != kerning.end()) x += k->second * size;
        }
        out.push_back({&g, x, y});
        x += g.at("advance").get<double>() * size;
        prev = cp;
        prevIsGlyph = g.at("index").get<uint32_t>() != 0;
    }
    return out;
}

}  // namespace loader

int main(int argc, char** argv) {
    using namespace loader;
    try {
        if (argc < 2) throw Failure("usage: gs_export_loader DIR --out OUT.png [--text S] [--size PX] [--origin X,Y] [--width W --height H]");
        Job job;
        job.dir = argv[1];
        std::string out, text = "Hamburgefonstiv 0123";
        double ox = 8, oy = -1;
        for (int i = 2; i + 1 < argc; i += 2) {
            std::string k = argv[i], v = argv[i + 1];
            if (k == "--out") out = v;
            else if (k == "--text") text = v;
            else if (k == "--size") job.sizePx = std::atof(v.c_str());
            else if (k == "--width") job.width = std::atoi(v.c_str());
            else if (k == "--height") job.height = std::atoi(v.c_str());
            else if (k == "--origin") std::sscanf(v.c_str(), "%lf,%lf", &ox, &oy);
            else throw Failure("unknown option " + k);
        }
        if (out.empty() || job.width <= 0 || job.height <= 0) throw Failure("--out, --width and --height are required");
        job.manifest = readJson(job.file("manifest.json"));
        const std::string method = job.manifest.at("method").get<std::string>();
        const std::string layoutFile = method == "slug" ? "slug.json" : method.rfind("hybrid-", 0) == 0 ? "hybrid.json" : "atlas.json";
        nlohmann::json layout = readJson(job.file(layoutFile));
        if (oy < 0) {
            const bool yDown = layout.contains("atlas") && layout.at("atlas").at("yOrigin").get<std::string>() == "top";
            oy = 8 + (yDown ? -1 : 1) * layout.at("metrics").at("ascender").get<double>() * job.sizePx;
        }
        job.text = layoutText(layout, utf8(text), job.sizePx, ox, oy);
        // Layout px (y down) → clip space.
        job.transform[0] = static_cast<float>(2.0 / job.width);
        job.transform[5] = static_cast<float>(-2.0 / job.height);
        job.transform[10] = 1.0f;
        job.transform[12] = -1.0f;
        job.transform[13] = 1.0f;
        job.transform[15] = 1.0f;

        Context context;
        Target target(job.width, job.height);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        if (method == "slug") drawSlug(job);
        else if (method.rfind("hybrid-", 0) == 0) drawHybrid(job);
        else drawAtlas(job);
        glDisable(GL_BLEND);
        glFinish();
        if (GLenum e = glGetError(); e != GL_NO_ERROR) throw Failure("GL error " + std::to_string(e) + " while drawing");
        writeGreyPng(out, job.width, job.height, target.readGrey());
        std::fprintf(stderr, "gs_export_loader: %s drawn on %s\n", method.c_str(), context.renderer().c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "gs_export_loader: %s\n", e.what());
        return 1;
    }
}
