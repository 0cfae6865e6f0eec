// Renders a method's scene into an offscreen target and reads it back: the one path the
// CLI, the quality protocol, stability and the GPU tests share. Blending: premultiplied over
// the background. It lays out no scenes and compares nothing.
#pragma once
#include <glm/vec4.hpp>

#include "coverage_image.h"
#include "gl_objects.h"
#include "method_renderer.h"

namespace gs {

struct RenderRequest {
    int width = 0, height = 0;
    glm::mat4 transform{1.0f};     // layout px → clip; imageTransform(width, height) for 2D
    glm::vec4 fg{0, 0, 0, 1}, bg{1, 1, 1, 1};
    DebugView debug = DebugView::None;
};

/// Draws into `target` (resized to the request, cleared to the background) and finishes; a
/// context reset or a GL error is the error. The image stays in the target for a read-back.
Result<void> drawToTarget(MethodRenderer& renderer, OffscreenTarget& target, const RenderRequest& r);

/// drawToTarget, then the target read back as RGBA8, top row first.
Result<std::vector<uint8_t>> renderRgba(MethodRenderer& renderer, OffscreenTarget& target, const RenderRequest& r);

/// The red channel of RGBA8 as a grey image (black text on white gives the docs/cli.md convention).
GreyImage greyFromRgba(const std::vector<uint8_t>& rgba, int width, int height);

}  // namespace gs
