// Maps method ids to renderers; each method's settings are read here and nowhere else.
#include <cstdlib>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "atlas_renderer.h"
#include "field_renderer.h"
#include "hybrid_renderer.h"
#include "msdf_generator.h"
#include "sdf_generator.h"
#include "slug_renderer.h"

namespace gs {

namespace {

// GS_FIELD_QUADS=box|field: every field method draws dilated quads of the outline's box, or the
// whole field's quad; unset, mtsdf draws box quads and sdf and msdf the field's (thesis 3.3).
// An experiment of speed: the two draw the same pixels (test FieldQuads). Read once per process.
const char* fieldQuadsOverride() {
    static const std::string value = [] {
        const char* v = std::getenv("GS_FIELD_QUADS");
        return std::string(v ? v : "");
    }();
    return value.empty() ? nullptr : value.c_str();
}

}  // namespace

Result<std::unique_ptr<MethodRenderer>> createRenderer(const std::string& id, const Settings& s) {
    std::vector<std::string> step;
    if (s.sdf.smoothStep) step.push_back("SMOOTH_STEP");
    if (id == "atlas") return AtlasRenderer::create(s);
    if (id == "hybrid-stencil") return HybridRenderer::create(HybridMode::Stencil, s);
    if (id == "hybrid-tiles") return HybridRenderer::create(HybridMode::Tiles, s);
    if (id == "hybrid-combined") return HybridRenderer::create(HybridMode::Combined, s);
    if (id == "hybrid-error") return HybridRenderer::create(HybridMode::Error, s);
    if (id == "slug") return SlugRenderer::create(s);
    const char* quads = fieldQuadsOverride();
    if (quads && std::string(quads) != "box" && std::string(quads) != "field")
        return makeError(std::string("GS_FIELD_QUADS: '") + quads + "' is not one of box|field.");
    auto boxQuads = [quads](bool byDefault) { return quads ? std::string(quads) == "box" : byDefault; };
    if (id == "sdf") {
        SdfSettings sdf = s.sdf;
        return FieldRenderer::create(
            {"sdf", "sdf.frag", step, [sdf](const Outline& o) { return generateSdf(o, sdf); }, {}, boxQuads(false)});
    }
    if (id == "msdf" || id == "mtsdf") {
        // msdf.mode=mtsdf hands over to the true distance from 1 to 2 texels a pixel; mtsdf
        // where its settings say.
        MsdfSettings msdf = id == "msdf" ? s.msdf : mtsdfGeneratorSettings(s);
        float from = 1, width = 1;
        if (id == "mtsdf") {
            from = static_cast<float>(s.mtsdf.blendFromTexels);
            width = static_cast<float>(s.mtsdf.blendWidthTexels);
            step.clear();  // mtsdf.step, not sdf.step
            if (s.mtsdf.step == FieldStep::Smooth) step.push_back("SMOOTH_STEP");
            if (s.mtsdf.step == FieldStep::Box) step.push_back("BOX_STEP");
            if (s.mtsdf.step == FieldStep::Box && s.mtsdf.footprintFromTexels > 0) step.push_back("FOOTPRINT");
        }
        if (msdf.mtsdf) step.push_back("MTSDF");
        if (msdf.filter == FieldFilter::Hardware) step.push_back("HARDWARE_FILTER");
        return FieldRenderer::create({id, "msdf.frag", step, [msdf](const Outline& o) { return generateMsdf(o, msdf); },
                                      {{"uBlendFrom", from}, {"uBlendWidth", width},
                                       {"uFootprintFrom", static_cast<float>(s.mtsdf.footprintFromTexels)}},
                                      boxQuads(id == "mtsdf")});
    }
    return makeError("Unknown method '" + id + "' (glyphscope methods lists them).");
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
