// The inspector's overlays beyond `render --overlay`: the triangles a renderer drew (read
// back from its vertex buffers while it draws), and the distance-field texels themselves.
// Both draw into an RGB image, top row first. The CLI overlays stay in app/commands/images/overlays.h.
#pragma once
#include <functional>
#include <vector>

#include "method_renderer.h"

namespace gs::inspector {

/// Image px → layout px for a transform of the plane z = 0 (inverse of layoutToImage).
struct PlaneInverse {
    bool ok = false;
    double h[9] = {};  // row-major 3 × 3 homography
    Vec2 operator()(Vec2 imagePx) const;
};
PlaneInverse invertToLayout(const glm::mat4& transform, double width, double height);

/// The triangles (layout px, 3 per triangle) of each glDrawArrays(GL_TRIANGLES) call `draw`
/// makes, read from the bound vertex buffer in quad_batch.h's layout (position first).
std::vector<std::vector<Vec2>> captureDrawnTriangles(const std::function<void()>& draw);

/// Outlines the triangles in the image: the first draw call cyan, later ones orange.
void drawWireframe(std::vector<uint8_t>& rgb, int width, int height, const std::vector<std::vector<Vec2>>& draws,
                   const std::function<Vec2(Vec2)>& toImage);

/// Rings round every corner of the scene's outlines sharper than `thetaMaxDeg` (eq. 5.1).
void drawCorners(std::vector<uint8_t>& rgb, int width, int height, const Scene& scene, double thetaMaxDeg,
                 const std::function<Vec2(Vec2)>& toImage);

/// Replaces pixels over each glyph's distance field by its nearest texel (grey for SDF and
/// the hybrids' SDF, RGB for MSDF); `channel` 1 shows the hybrids' selector instead (combined:
/// grey, error: its three scales as RGB). False when the renderer has no fields.
bool drawFieldTexels(std::vector<uint8_t>& rgb, int width, int height, const MethodRenderer& renderer,
                     const Scene& scene, const glm::mat4& transform, int channel = 0);
/// Whether drawFieldTexels has something to show for this renderer, and a selector channel.
bool hasFieldView(const MethodRenderer& renderer);
bool hasSelectorView(const MethodRenderer& renderer);

/// The method's own value at image px `p`: signed distance for a distance field, and the
/// outline's exact winding number there. Empty when nothing is under p.
std::string methodValueAt(const MethodRenderer& renderer, const Scene& scene, const glm::mat4& transform, int width,
                          int height, Vec2 p);

}  // namespace gs::inspector
