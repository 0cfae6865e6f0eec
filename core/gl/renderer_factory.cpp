// The renderer factory: one row per method id of the method table (method_table.h), making
// that method's renderer from the settings; each method's settings are read here and in its
// renderer, nowhere else. Also the standard transforms.
#include <algorithm>
#include <cstdlib>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "atlas_renderer.h"
#include "build_cache.h"
#include "field_renderer.h"
#include "hybrid_renderer.h"
#include "msdf_generator.h"
#include "sdf_generator.h"
#include "slug_renderer.h"

namespace gs {

namespace {

std::vector<std::string> stepDefines(const Settings& s) {
    return s.sdf.smoothStep ? std::vector<std::string>{"SMOOTH_STEP"} : std::vector<std::string>{};
}

// GS_FIELD_QUADS=box|field: every field method draws dilated quads of the outline's box, or the
// whole field's quad; unset, mtsdf draws box quads and sdf and msdf the field's (thesis 3.3).
// An experiment of speed: the two draw the same pixels (test MtsdfGpu.BoxQuadsDrawTheFieldQuadsPixels).
// Read once per process.
Result<bool> boxQuads(bool byDefault) {
    static const std::string value = [] {
        const char* v = std::getenv("GS_FIELD_QUADS");
        return std::string(v ? v : "");
    }();
    if (value.empty()) return byDefault;
    if (value != "box" && value != "field") return makeError("GS_FIELD_QUADS: '" + value + "' is not one of box|field.");
    return value == "box";
}

// msdf (msdf.mode=mtsdf hands over to the true distance from 1 to 2 texels a pixel, with the
// linear step) and mtsdf (where, and with which step, its settings say).
Result<std::unique_ptr<MethodRenderer>> multiChannel(const std::string& id, const Settings& s, BuildCache* cache) {
    const bool mt = id == "mtsdf";
    MsdfSettings msdf = mt ? mtsdfGeneratorSettings(s) : s.msdf;
    std::vector<std::string> defines;
    float from = 1, width = 1, footprint = 0;
    if (mt) {
        from = static_cast<float>(s.mtsdf.blendFromTexels);
        width = static_cast<float>(s.mtsdf.blendWidthTexels);
        if (s.mtsdf.step == FieldStep::Smooth) defines.push_back("SMOOTH_STEP");
        if (s.mtsdf.step == FieldStep::Box) {
            defines.push_back("BOX_STEP");
            footprint = static_cast<float>(s.mtsdf.footprintFromTexels);
            if (footprint > 0) defines.push_back("FOOTPRINT");
        }
    } else {
        defines = stepDefines(s);
    }
    if (msdf.mtsdf) defines.push_back("MTSDF");
    if (msdf.filter == FieldFilter::Hardware) defines.push_back("HARDWARE_FILTER");
    auto box = boxQuads(mt);
    if (!box.ok()) return makeError(box.error());
    return FieldRenderer::create({id, "msdf.frag", defines, [msdf](const Outline& o) { return generateMsdf(o, msdf); },
                                  {{"uBlendFrom", from}, {"uBlendWidth", width}, {"uFootprintFrom", footprint}},
                                  box.value(), fieldStageKey(id, s)},
                                 cache);
}

std::vector<RendererRow> builtInRenderers() {
    return {
        {"atlas", [](const Settings& s, BuildCache* c) { return AtlasRenderer::create(s, c); }},
        {"sdf",
         [](const Settings& s, BuildCache* c) -> Result<std::unique_ptr<MethodRenderer>> {
             SdfSettings sdf = s.sdf;
             auto box = boxQuads(false);
             if (!box.ok()) return makeError(box.error());
             return FieldRenderer::create({"sdf", "sdf.frag", stepDefines(s),
                                           [sdf](const Outline& o) { return generateSdf(o, sdf); }, {}, box.value(),
                                           fieldStageKey("sdf", s)},
                                          c);
         }},
        {"msdf", [](const Settings& s, BuildCache* c) { return multiChannel("msdf", s, c); }},
        {"mtsdf", [](const Settings& s, BuildCache* c) { return multiChannel("mtsdf", s, c); }},
        {"slug", [](const Settings& s, BuildCache* c) { return SlugRenderer::create(s, false, c); }},
        {"hybrid-stencil", [](const Settings& s, BuildCache* c) { return HybridRenderer::create(HybridMode::Stencil, s, c); }},
        {"hybrid-tiles", [](const Settings& s, BuildCache* c) { return HybridRenderer::create(HybridMode::Tiles, s, c); }},
        {"hybrid-combined",
         [](const Settings& s, BuildCache* c) { return HybridRenderer::create(HybridMode::Combined, s, c); }},
        {"hybrid-error", [](const Settings& s, BuildCache* c) { return HybridRenderer::create(HybridMode::Error, s, c); }},
    };
}

std::vector<RendererRow>& rows() {
    static std::vector<RendererRow> r = builtInRenderers();
    return r;
}

}  // namespace

const std::vector<RendererRow>& rendererTable() { return rows(); }

Result<std::unique_ptr<MethodRenderer>> createRenderer(const std::string& id, const Settings& s, BuildCache* cache) {
    for (const auto& row : rows())
        if (row.id == id) return row.create(s, cache);
    return makeError("Unknown method '" + id + "' (glyphscope methods lists them).");
}

ScopedRendererRow::ScopedRendererRow(RendererRow row) : id_(row.id) { rows().push_back(std::move(row)); }

ScopedRendererRow::~ScopedRendererRow() {
    auto& r = rows();
    r.erase(std::remove_if(r.begin(), r.end(), [&](const RendererRow& row) { return row.id == id_; }), r.end());
}

glm::mat4 imageTransform(double width, double height, double rotateDeg) {
    // Layout px (y down) → clip: x' = 2x/W − 1, y' = 1 − 2y/H.
    glm::mat4 toClip(1.0f);
    toClip[0][0] = static_cast<float>(2.0 / width);
    toClip[1][1] = static_cast<float>(-2.0 / height);
    toClip[3][0] = -1.0f;
    toClip[3][1] = 1.0f;
    if (rotateDeg == 0) return toClip;
    glm::vec3 c(static_cast<float>(width / 2), static_cast<float>(height / 2), 0.0f);
    glm::mat4 rot = glm::translate(glm::mat4(1.0f), c) *
                    glm::rotate(glm::mat4(1.0f), glm::radians(static_cast<float>(rotateDeg)), glm::vec3(0, 0, 1)) *
                    glm::translate(glm::mat4(1.0f), -c);
    return toClip * rot;
}

std::function<Vec2(Vec2)> layoutToImage(const glm::mat4& transform, double width, double height) {
    glm::dmat4 m(transform);
    return [m, width, height](Vec2 p) {
        glm::dvec4 c = m * glm::dvec4(p.x, p.y, 0.0, 1.0);
        double x = c.x / c.w, y = c.y / c.w;
        return Vec2((x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height);
    };
}

glm::mat4 cameraTransform(double width, double height, double yawDeg, double pitchDeg, double distance) {
    // The layout plane, centred at the origin, y up, 1 unit = 1 layout px; the camera sits
    // `distance` image heights away, so at yaw = pitch = 0 the image is about its own size.
    float w = static_cast<float>(width), h = static_cast<float>(height);
    glm::mat4 model = glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)) *
                      glm::translate(glm::mat4(1.0f), glm::vec3(-w / 2, -h / 2, 0));
    glm::mat4 orient = glm::rotate(glm::mat4(1.0f), glm::radians(static_cast<float>(pitchDeg)), glm::vec3(1, 0, 0)) *
                       glm::rotate(glm::mat4(1.0f), glm::radians(static_cast<float>(yawDeg)), glm::vec3(0, 1, 0));
    float dist = static_cast<float>(distance) * h;
    float fovy = 2.0f * std::atan(0.5f * h / dist);
    glm::mat4 view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -dist));
    glm::mat4 proj = glm::perspective(fovy, w / h, dist * 0.01f, dist * 100.0f);
    return proj * view * orient * model;
}

}  // namespace gs
