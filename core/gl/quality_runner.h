// Runs the quality protocol for one method at one size: every glyph of the set alone on the
// shared canvas (all canvases tiled in one framebuffer, one draw), against the exact reference.
#pragma once
#include <map>

#include "gl_objects.h"
#include "method_renderer.h"
#include "quality_metrics.h"
#include "quality_protocol.h"

namespace gs {

struct GlyphQuality {
    ProtocolGlyph glyph;
    ImageError error;
};

struct QualityRun {
    double sizePx = 0;
    std::vector<GlyphQuality> glyphs;
    SetStatistics rmse;
    MethodStats stats;
};

/// Caches the reference coverage per (glyph, size), since every method compares to the same one.
class ReferenceCache {
public:
    /// Computes the missing references of the set at this size, in parallel.
    void prepare(const Font& font, const GlyphSet& set, const QualityCanvas& canvas, double sizePx);
    const CoverageImage& get(const Font& font, const ProtocolGlyph& g, const QualityCanvas& canvas, double sizePx);

private:
    std::map<std::pair<uint32_t, double>, CoverageImage> images_;
};

Result<QualityRun> runQuality(MethodRenderer& renderer, const std::shared_ptr<const Font>& font, const GlyphSet& set,
                              double sizePx, ReferenceCache& refs, OffscreenTarget& target);

}  // namespace gs
