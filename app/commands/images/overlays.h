// `render --overlay`: the debug views drawn over (or instead of) a method's image —
// regions, bands and cost come from the renderer's debug output; error and points are
// computed here against the exact reference and the outline. Also the labelled sheet of `compare`.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "coverage_image.h"
#include "hybrid_renderer.h"
#include "overlay_catalogue.h"
#include "quality_metrics.h"
#include "gl_objects.h"
#include "method_renderer.h"
#include "offscreen_render.h"
#include "text_scene.h"

namespace gs::cli {

/// Whether the renderer's method has what `o` needs (overlay_catalogue.h's overlayAvailable).
bool overlaySupported(Overlay o, const MethodRenderer& r);

struct OverlayContext {
    const Font& font;
    const TextScene& text;
    RenderRequest request;
    MethodRenderer& renderer;
    OffscreenTarget& target;
    double maxScale;  // local magnification bound of the transform (reference flattening)
};

struct OutputImage {
    int channels = 1;
    std::vector<uint8_t> pixels;
    std::optional<ImageError> error;      // the error overlay's figures against the reference
    std::optional<RegionCounts> regions;  // the regions view's pixel classes (hybrids)
    /// The lines `render` prints on stderr: the figures above, in words.
    std::vector<std::string> notes() const;
};

/// The method's image with the overlays of the command-line kinds applied (debug views,
/// composites; inspector-only ones are the inspector's); grey unless colour or an overlay asks for RGB.
Result<OutputImage> renderWithOverlays(OverlayContext& c, const std::vector<Overlay>& overlays, bool colour);

/// Stacks images vertically, each under a one-line label drawn with our reference rasterizer.
Result<GreyImage> composeLabelledRows(const std::vector<std::pair<std::string, GreyImage>>& rows);

}  // namespace gs::cli
