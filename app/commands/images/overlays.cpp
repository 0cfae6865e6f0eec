#include "overlays.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "scene_reference.h"

namespace gs::cli {

namespace {

void dot(std::vector<uint8_t>& rgb, int W, int H, Vec2 p, int radius, uint8_t r, uint8_t g, uint8_t b) {
    int cx = static_cast<int>(std::floor(p.x)), cy = static_cast<int>(std::floor(p.y));
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x)
            if (x >= 0 && y >= 0 && x < W && y < H) {
                std::size_t i = (static_cast<std::size_t>(y) * W + x) * 3;
                rgb[i] = r, rgb[i + 1] = g, rgb[i + 2] = b;
            }
}

}  // namespace

bool overlaySupported(Overlay o, const MethodRenderer& r) {
    const MethodInfo* m = findMethod(r.id());
    return m && overlayAvailable(o, *m);
}

std::vector<std::string> OutputImage::notes() const {
    std::vector<std::string> lines;
    if (regions) lines.push_back(describeRegions(*regions));
    if (error) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "error overlay: RMSE %.3f grey levels, max %.1f, %d speckles (red: too light, blue: too dark)",
                      error->rmse, error->maxAbs, error->speckles);
        lines.push_back(buf);
    }
    return lines;
}

Result<OutputImage> renderWithOverlays(OverlayContext& c, const std::vector<Overlay>& overlays, bool colour) {
    OutputImage out;
    const int W = c.request.width, H = c.request.height;
    // A renderer debug view replaces the image (regions, bands, cost are colourings of the text).
    RenderRequest req = c.request;
    for (Overlay o : overlays)
        if (overlayInfo(o).kind == OverlayKind::DebugView) req.debug = overlayInfo(o).view;
    bool needError = std::find(overlays.begin(), overlays.end(), Overlay::Error) != overlays.end();
    if (needError) req.fg = {0, 0, 0, 1}, req.bg = {1, 1, 1, 1};
    auto rgba = renderRgba(c.renderer, c.target, req);
    if (!rgba.ok()) return makeError(rgba.error());
    const MethodInfo* method = findMethod(c.renderer.id());
    if (req.debug == DebugView::Regions && method && method->family == MethodFamily::Hybrid)
        out.regions = countHybridRegions(rgba.value(), W, H);
    bool rgbOut = colour || !overlays.empty();
    if (!rgbOut) {
        out.channels = 1;
        out.pixels = greyFromRgba(rgba.value(), W, H).pixels;
        return out;
    }
    out.channels = 3;
    out.pixels.resize(static_cast<std::size_t>(W) * H * 3);
    for (std::size_t i = 0; i < static_cast<std::size_t>(W) * H; ++i)
        for (int k = 0; k < 3; ++k) out.pixels[3 * i + k] = rgba.value()[4 * i + k];
    if (needError) {
        CoverageImage ref(W, H);
        std::vector<PlacedOutline> placed;
        for (const auto& g : c.text.scene.glyphs) placed.push_back({g.glyph, g.penPx});
        rasterizeScene(c.font, placed, c.text.scene.sizePx, layoutToImage(c.request.transform, W, H), c.maxScale, ref);
        GreyImage grey = greyFromRgba(rgba.value(), W, H);
        ImageError e = compareToReference(grey, 0, 0, ref);
        // Signed error on a faint copy of the reference: red = too light (ink missing),
        // blue = too dark (ink added); full colour at 64 grey levels.
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                double refGrey = 255.0 * (1.0 - ref.at(x, y));
                double d = grey.at(x, y) - refGrey;
                double base = 255.0 - 0.25 * (255.0 - refGrey);
                double t = std::min(1.0, std::abs(d) / 64.0);
                std::size_t i = (static_cast<std::size_t>(y) * W + x) * 3;
                double r = base, g = base, b = base;
                if (d > 0) g = b = base * (1 - t), r = base * (1 - t) + 255 * t;
                if (d < 0) r = g = base * (1 - t), b = base * (1 - t) + 255 * t;
                out.pixels[i] = static_cast<uint8_t>(std::lround(r));
                out.pixels[i + 1] = static_cast<uint8_t>(std::lround(g));
                out.pixels[i + 2] = static_cast<uint8_t>(std::lround(b));
            }
        out.error = e;
    }
    if (std::find(overlays.begin(), overlays.end(), Overlay::Points) != overlays.end()) {
        auto toImage = layoutToImage(c.request.transform, W, H);
        double s = c.text.scene.sizePx;
        for (const auto& g : c.text.scene.glyphs) {
            auto glyph = c.font.glyph(g.glyph);
            if (!glyph.ok()) continue;
            auto place = [&](Vec2 p) { return toImage(Vec2(g.penPx.x + s * p.x, g.penPx.y - s * p.y)); };
            for (const auto& contour : glyph.value()->outline.contours)
                for (const auto& q : contour.curves) {
                    if (!q.isLine()) dot(out.pixels, W, H, place(q.p1), 1, 230, 40, 40);  // off-curve: red
                    dot(out.pixels, W, H, place(q.p0), 1, 20, 160, 40);                    // on-curve: green
                }
        }
    }
    return out;
}

Result<GreyImage> composeLabelledRows(const std::vector<std::pair<std::string, GreyImage>>& rows) {
    // Labels in Open Sans from fonts/, drawn exactly like the reference.
    auto font = Font::load(std::string(GS_SOURCE_DIR) + "/fonts/OpenSans-Regular.ttf");
    if (!font.ok()) return makeError("compare labels: " + font.error());
    const double labelPx = 15;
    int labelH = 24, W = 0, H = 0;
    for (const auto& [label, img] : rows) W = std::max(W, img.width), H += labelH + img.height + 4;
    W = std::max(W, 420);
    GreyImage sheet(W, H, 255);
    int y = 0;
    for (const auto& [label, img] : rows) {
        auto layout = layoutText(*font.value(), decodeUtf8(label), labelPx, Vec2(8, y + 17));
        if (layout.ok()) {
            std::vector<PlacedOutline> placed;
            for (const auto& g : layout.value().glyphs) placed.push_back({g.glyph, g.penPx});
            CoverageImage cov(W, labelH);
            rasterizeScene(*font.value(), placed, labelPx, [y](Vec2 p) { return Vec2(p.x, p.y - y); }, 1.0, cov);
            for (int yy = 0; yy < labelH; ++yy)
                for (int x = 0; x < W; ++x)
                    sheet.pixels[static_cast<std::size_t>(y + yy) * W + x] = static_cast<uint8_t>(
                        std::lround(255.0 - 160.0 * std::clamp(cov.at(x, yy), 0.0, 1.0)));
        }
        y += labelH;
        for (int yy = 0; yy < img.height; ++yy)
            std::copy_n(&img.pixels[static_cast<std::size_t>(yy) * img.width], img.width,
                        &sheet.pixels[static_cast<std::size_t>(y + yy) * W]);
        y += img.height + 4;
    }
    return sheet;
}

}  // namespace gs::cli
