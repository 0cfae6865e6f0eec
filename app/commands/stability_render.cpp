#include "stability_render.h"

#include <algorithm>
#include <cmath>

#include "offscreen_render.h"

namespace gs::cli {

const char* const kHoleDefinition =
    "a pixel whose 3x3 neighbourhood is entirely inside the outline (reference coverage 1, so the pixel lies "
    "more than 1 px inside in the max norm) and whose rendered coverage is below 0.5";

namespace {

Result<RenderedImage> renderFloat(MethodRenderer& renderer, OffscreenTarget& target, int width, int height,
                                  const glm::mat4& transform) {
    auto sized = target.resize(width, height);
    // A driver without float colour buffers has RGBA8 still; past the size limit neither helps.
    bool incomplete = !sized.ok() && sized.error().find("incomplete") != std::string::npos;
    if (!sized.ok()) return makeError(sized.error() + (incomplete ? " Try --target rgba8." : ""));
    RenderRequest req;
    req.width = width;
    req.height = height;
    req.transform = transform;
    auto drawn = drawToTarget(renderer, target, req);
    if (!drawn.ok()) return makeError(drawn.error());
    std::vector<float> red = target.readRedFloat();
    RenderedImage out;
    out.grey = GreyImage(width, height);
    for (std::size_t i = 0; i < red.size(); ++i) {
        float v = red[i];
        // A NaN reaches an RGBA8 target as an undefined byte (0 on the drivers we have seen): black here.
        if (std::isnan(v)) {
            ++out.nans;
            out.grey.pixels[i] = 0;
            continue;
        }
        // The same quantisation an RGBA8 target applies (clamp, round to nearest).
        out.grey.pixels[i] = static_cast<uint8_t>(std::lround(255.0 * std::clamp(static_cast<double>(v), 0.0, 1.0)));
    }
    return out;
}

}  // namespace

Result<RenderedImage> renderStable(MethodRenderer& renderer, StabilityTargets& targets, int width, int height,
                                   const glm::mat4& transform) {
    if (targets.format == TargetFormat::Float) return renderFloat(renderer, targets.floatTarget, width, height, transform);
    RenderRequest req;
    req.width = width;
    req.height = height;
    req.transform = transform;
    auto rgba = renderRgba(renderer, targets.rgba8, req);
    if (!rgba.ok()) return makeError(rgba.error());
    return RenderedImage{greyFromRgba(rgba.value(), width, height), 0};
}

PixelError compareStable(const RenderedImage& image, const CoverageImage& ref) {
    PixelError e;
    const int W = ref.width, H = ref.height;
    double sum2 = 0;
    auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < W && y < H && ref.at(x, y) >= 1.0 - 1e-9; };
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            double refCov = ref.at(x, y);
            double grey = image.grey.at(x, y);
            double cov = 1.0 - grey / 255.0;
            double d = grey - 255.0 * (1.0 - refCov);
            sum2 += d * d;
            e.maxAbs = std::max(e.maxAbs, std::abs(d));
            if (std::abs(d) > 127.5) ++e.speckles;
            e.ink += cov;
            e.inkRef += refCov;
            if (cov < 0.5 && refCov >= 1.0 - 1e-9) {
                bool deep = true;
                for (int dy = -1; dy <= 1 && deep; ++dy)
                    for (int dx = -1; dx <= 1 && deep; ++dx) deep = inside(x + dx, y + dy);
                if (deep) ++e.holes;
            }
        }
    e.pixels = W * H;
    e.nans = image.nans;
    if (e.pixels > 0) e.rmse = std::sqrt(sum2 / e.pixels);
    return e;
}

}  // namespace gs::cli
