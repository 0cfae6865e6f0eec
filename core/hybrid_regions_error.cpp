#include "hybrid_regions_error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "hybrid_regions.h"
#include "overlap_removal.h"
#include "reference_rasterizer.h"
#include "slug_bands.h"
#include "slug_exact.h"
#include "stopwatch.h"

namespace gs {

// [SECTION] SDF model (hybrid_sdf.frag)

namespace {

// Channel 0 of texel (u, v), clamped to the grid as GL's CLAMP_TO_EDGE reads it.
double clampedValue(const HybridField& field, int u, int v) {
    return field.value(std::clamp(u, 0, field.grid.width - 1), std::clamp(v, 0, field.grid.height - 1));
}

// A (filtered) field value decoded to a signed distance in pixels at `pxPerEm`, inside positive.
double valueToPx(const FieldGrid& g, double value, double pxPerEm) {
    return (value - 0.5) * 2.0 * g.spreadTexels * pxPerEm / g.res;
}

}  // namespace

namespace {

// Channel 0 at em point p as GL's bilinear filter reads it (clamp to edge), 0–1.
double filteredValue(const HybridField& field, Vec2 p) {
    const FieldGrid& g = field.grid;
    // Texel-centre coordinates: GL's bilinear filter blends the four centres around p.
    Vec2 t = (p - g.originEm) * g.res - 0.5;
    double fu = std::floor(t.x), fv = std::floor(t.y);
    double ax = t.x - fu, ay = t.y - fv;
    int u0 = static_cast<int>(fu), v0 = static_cast<int>(fv);
    auto at = [&](int u, int v) { return clampedValue(field, u, v); };
    return (1 - ay) * ((1 - ax) * at(u0, v0) + ax * at(u0 + 1, v0)) + ay * ((1 - ax) * at(u0, v0 + 1) + ax * at(u0 + 1, v0 + 1));
}

}  // namespace

double hybridSdfTexels(const HybridField& field, Vec2 p) {
    return (filteredValue(field, p) - 0.5) * 2.0 * field.grid.spreadTexels;
}

double sdfModelCoverage(const HybridField& field, Vec2 p, double pxPerEm, bool smoothStep) {
    double dPx = valueToPx(field.grid, filteredValue(field, p), pxPerEm);
    if (smoothStep) {
        double x = std::clamp(dPx + 0.5, 0.0, 1.0);
        return x * x * (3 - 2 * x);
    }
    return std::clamp(dPx + 0.5, 0.0, 1.0);
}

// [SECTION] Slug model (slug_common.glsl)

namespace {

constexpr int kModelBins = 128;

// Which roots of the ray's crossing count, from the signs of the three control points' y
// (thesis Table 4.1 with the errata): bit 0 → t1 (falling), bit 1 → t2 (rising).
unsigned rootCode(double y0, double y1, double y2) {
    unsigned shift = (y0 > 0 ? 2u : 0u) + (y1 > 0 ? 4u : 0u) + (y2 > 0 ? 8u : 0u);
    return (0x2E74u >> shift) & 3u;
}

// Roots of a t² − 2b t + c, each in the form that does not cancel; a line has t = c / (2b).
void roots(double a, double b, double c, double& t1, double& t2) {
    if (std::abs(a) <= 1e-12 * std::abs(b)) {
        t1 = t2 = c / (2 * b);
        return;
    }
    double d = std::sqrt(std::max(b * b - a * c, 0.0));
    if (b >= 0) {
        double q = b + d;
        t1 = q != 0 ? c / q : 0, t2 = q / a;
    } else {
        double q = b - d;
        t1 = q / a, t2 = c / q;
    }
}

double fill(double w) { return std::min(std::abs(w), 1.0); }

}  // namespace

struct SlugModel::Ray {
    double w = 0;
    double nearest = std::numeric_limits<double>::infinity();
    Vec2 slope{0.0};
};

SlugModel::SlugModel(const Outline& outline) {
    for (const auto& k : outline.contours)
        for (const auto& c : k.curves) {
            curves_.push_back(c);
            box_.add(c.p0), box_.add(c.p1), box_.add(c.p2);
        }
    if (curves_.empty()) return;
    bins_ = kModelBins;
    rows_.assign(bins_, {});
    cols_.assign(bins_, {});
    Vec2 size = glm::max(box_.size(), Vec2(1e-9));
    auto bin = [&](double x, double lo, double len) {
        return std::clamp(static_cast<int>(std::floor((x - lo) / len * bins_)), 0, bins_ - 1);
    };
    for (std::size_t i = 0; i < curves_.size(); ++i) {
        const QuadCurve& c = curves_[i];
        double y0 = std::min({c.p0.y, c.p1.y, c.p2.y}), y1 = std::max({c.p0.y, c.p1.y, c.p2.y});
        double x0 = std::min({c.p0.x, c.p1.x, c.p2.x}), x1 = std::max({c.p0.x, c.p1.x, c.p2.x});
        for (int b = bin(y0, box_.lo.y, size.y); b <= bin(y1, box_.lo.y, size.y); ++b) rows_[b].push_back(static_cast<int>(i));
        for (int b = bin(x0, box_.lo.x, size.x); b <= bin(x1, box_.lo.x, size.x); ++b) cols_[b].push_back(static_cast<int>(i));
    }
}

void SlugModel::castRay(Vec2 p, double ppe, double offsetEm, bool vertical, bool wa, Ray& r) const {
    // In the ray's frame the sample is at the origin and the ray runs along +x.
    Vec2 o = vertical ? Vec2(p.y, p.x + offsetEm) : Vec2(p.x, p.y + offsetEm);
    double lo = vertical ? box_.lo.x : box_.lo.y, len = std::max(vertical ? box_.size().x : box_.size().y, 1e-9);
    double across = o.y;
    if (across < lo || across > lo + len) return;  // outside every curve's control points
    int b = std::clamp(static_cast<int>(std::floor((across - lo) / len * bins_)), 0, bins_ - 1);
    for (int i : (vertical ? cols_ : rows_)[b]) {
        const QuadCurve& c = curves_[i];
        Vec2 p0 = (vertical ? Vec2(c.p0.y, c.p0.x) : c.p0) - o;
        Vec2 p1 = (vertical ? Vec2(c.p1.y, c.p1.x) : c.p1) - o;
        Vec2 p2 = (vertical ? Vec2(c.p2.y, c.p2.x) : c.p2) - o;
        unsigned code = rootCode(p0.y, p1.y, p2.y);
        if (code == 0) continue;
        double ay = p0.y - 2 * p1.y + p2.y, by = p0.y - p1.y, ax = p0.x - 2 * p1.x + p2.x, bx = p0.x - p1.x;
        double t[2];
        roots(ay, by, p0.y, t[0], t[1]);
        for (int j = 0; j < 2; ++j) {
            bool counts = j == 0 ? (code & 1u) != 0 : code > 1;
            if (!counts) continue;
            double x = ((ax * t[j] - 2 * bx) * t[j] + p0.x) * ppe;  // crossing, px along the ray
            double cover = std::clamp(x + 0.5, 0.0, 1.0);
            r.w += j == 0 ? -cover : cover;
            if (wa && std::abs(x) < r.nearest) {
                r.nearest = std::abs(x);
                Vec2 s(ax * t[j] - bx, ay * t[j] - by);
                r.slope = vertical ? Vec2(s.y, s.x) : s;
            }
        }
    }
}

double SlugModel::coverage(Vec2 p, double pxPerEm, SlugAa aa) const {
    if (curves_.empty()) return 0;
    const double ppe = pxPerEm;
    if (aa == SlugAa::Exact) return exactCoverage(p, ppe);
    if (aa == SlugAa::Ss) {
        double sum = 0;
        for (double off : {0.0, -0.25, 0.25}) {
            Ray rx, ry;
            castRay(p, ppe, off / ppe, false, false, rx);
            castRay(p, ppe, off / ppe, true, false, ry);
            sum += fill(rx.w) + fill(ry.w);
        }
        return sum / 6.0;
    }
    bool wa = aa == SlugAa::Wa;
    Ray rx, ry;
    castRay(p, ppe, 0, false, wa, rx);
    castRay(p, ppe, 0, true, wa, ry);
    if (!wa) return 0.5 * (fill(rx.w) + fill(ry.w));
    // Eq. 4.4 corrected: the horizontal ray is exact for a vertical edge (|C'y| large).
    Vec2 s = glm::abs(rx.nearest <= ry.nearest ? rx.slope : ry.slope);
    double sum = s.x + s.y;
    double wx = sum > 0 ? s.y / sum : 0.5;
    return wx * fill(rx.w) + (1 - wx) * fill(ry.w);
}

double SlugModel::exactCoverage(Vec2 p, double ppe) const {
    // The pixel's rows cut at the bins' boundaries, each bin integrating its own heights
    // (slug_exact.glsl, step 6); the frame is the pixel's: (em − p) · ppe, the square [−½, ½]².
    const double half = 0.5 / ppe, lo = box_.lo.y, len = std::max(box_.size().y, 1e-9);
    auto bin = [&](double y) { return std::clamp(static_cast<int>(std::floor((y - lo) / len * bins_)), 0, bins_ - 1); };
    const int b0 = bin(p.y - half), b1 = bin(p.y + half);
    double sum = 0, y0 = -0.5;
    for (int b = b0; b <= b1; ++b) {
        double y1 = b == b1 ? 0.5 : (lo + (b + 1) * len / bins_ - p.y) * ppe;
        const ExactSlab slab{y0, y1, 0, -0.5, 0, 0.5};
        for (int i : rows_[b]) {
            const QuadCurve& c = curves_[i];
            QuadCurve q{(c.p0 - p) * ppe, (c.p1 - p) * ppe, (c.p2 - p) * ppe};
            if (std::max({q.p0.x, q.p1.x, q.p2.x}) <= -0.5) continue;
            sum += exactSlabArea(q, slab);
        }
        y0 = y1;
    }
    return exactFill(sum, false);
}

// [SECTION] Error mask

PhasedReference::PhasedReference(const Outline& outline, Vec2 pen0, double sizePx, int width, int height, int phases,
                                 std::size_t maxSummedCells)
    : outline_(outline), pen0_(pen0), size_(sizePx), n_(phases), image_(width, height) {
    // A margin of n cells low, so that phase (a, b) of pixel (i, j) is cells [n·i − a + n, +n) × [n·j − b + n, +n).
    const int Wf = n_ * width + n_, Hf = n_ * height + n_;
    if (static_cast<std::size_t>(Wf) * Hf > maxSummedCells) return;  // phase() rasterizes each phase
    CoverageImage fine(Wf, Hf);
    rasterizeReference(outline, placeGlyph(pen0 * static_cast<double>(n_) + static_cast<double>(n_), n_ * sizePx), n_ * sizePx, fine);
    // In place: cell (x, y) becomes the sum over [0, x] × [0, y].
    sat_ = std::move(fine.coverage);
    stride_ = Wf;
    for (int y = 0; y < Hf; ++y)
        for (int x = 0; x < Wf; ++x) {
            double& c = sat_[static_cast<std::size_t>(y) * Wf + x];
            if (x > 0) c += sat_[static_cast<std::size_t>(y) * Wf + x - 1];
            if (y > 0) c += sat_[static_cast<std::size_t>(y - 1) * Wf + x];
            if (x > 0 && y > 0) c -= sat_[static_cast<std::size_t>(y - 1) * Wf + x - 1];
        }
}

const CoverageImage& PhasedReference::phase(int a, int b) {
    if (sat_.empty()) {
        rasterizeReference(outline_, placeGlyph(pen0_ + Vec2(a, b) / static_cast<double>(n_), size_), size_, image_);
        return image_;
    }
    auto S = [&](int x, int y) { return sat_[static_cast<std::size_t>(y) * stride_ + x]; };
    const double cell = 1.0 / (static_cast<double>(n_) * n_);
    for (int j = 0; j < image_.height; ++j)
        for (int i = 0; i < image_.width; ++i) {
            // The block's low corner is at least one cell in (the margin), so x0 − 1, y0 − 1 ≥ 0.
            const int x0 = n_ * i - a + n_, y0 = n_ * j - b + n_, x1 = x0 + n_ - 1, y1 = y0 + n_ - 1;
            double r = (S(x1, y1) - S(x0 - 1, y1) - S(x1, y0 - 1) + S(x0 - 1, y0 - 1)) * cell;
            // The sums' round-off must not turn an empty or a full pixel into an edge one.
            image_.at(i, j) = r < 1e-9 ? 0.0 : r > 1 - 1e-9 ? 1.0 : r;
        }
    return image_;
}

ErrorMask measureSdfError(const Outline& outline, const HybridField& field, const ErrorMaskOptions& options) {
    auto start = std::chrono::steady_clock::now();
    ErrorMask mask;
    mask.grid = field.grid;
    mask.grid.channels = 1;
    const FieldGrid& g = mask.grid;
    const std::size_t texels = static_cast<std::size_t>(g.width) * g.height;
    mask.marked.assign(texels, 0);
    if (g.width == 0 || outline.empty()) return mask;
    // Slug as the GPU sees it: control points rounded to the curve texture's precision; exact
    // draws the filled region's boundary (core/slug_bands.cpp, buildGlyph).
    Outline quantised;
    Outline removed;
    if (options.slugAa == SlugAa::Exact) removed = removeOverlaps(outline, {}).outline;
    const Outline& drawn = options.slugAa == SlugAa::Exact ? removed : outline;
    for (auto& k : quantiseOutline(drawn, options.slugPrecision)) quantised.contours.push_back({std::move(k)});
    SlugModel slug(quantised);
    const Vec2 extentEm = Vec2(g.width, g.height) / g.res;
    std::vector<double> sdfSq(texels, 0.0), slugSq(texels, 0.0);
    std::vector<int> count(texels, 0);
    for (double scale : options.scales) {
        // Pixel grids at n × n sub-pixel phases (a/n, b/n), a, b < n: the protocol's and the
        // user's text sits anywhere, so a mask fitted to one phase misleads at the others.
        const int n = errorMaskPhases(scale);
        const double S = scale * g.res;
        const Vec2 pen0(-g.originEm.x * S, (g.originEm.y + extentEm.y) * S);
        const int W = static_cast<int>(std::ceil(extentEm.x * S)) + 1, H = static_cast<int>(std::ceil(extentEm.y * S)) + 1;
        PhasedReference ref(outline, pen0, S, W, H, n);
        // Per bilinear cell (the four texel centres around a point; clamped at the border): 0 or 1
        // where all four corners already give that coverage at this size, so that every point
        // blended from them does too; -1 otherwise. Most pixels are far from the outline, and this
        // spares them the filter.
        const int CW = g.width + 1, CH = g.height + 1;
        std::vector<int8_t> settled(static_cast<std::size_t>(CW) * CH);
        for (int cv = 0; cv < CH; ++cv)
            for (int cu = 0; cu < CW; ++cu) {
                int state = -2;
                for (int dv = 0; dv < 2; ++dv)
                    for (int du = 0; du < 2; ++du) {
                        double dPx = valueToPx(g, clampedValue(field, cu - 1 + du, cv - 1 + dv), S);
                        int corner = dPx <= -0.5 ? 0 : dPx >= 0.5 ? 1 : -1;
                        state = state == -2 || state == corner ? corner : -1;
                    }
                settled[static_cast<std::size_t>(cv) * CW + cu] = static_cast<int8_t>(state);
            }
        for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b) {
                const Vec2 pen = pen0 + Vec2(a, b) / static_cast<double>(n);
                const CoverageImage& reference = ref.phase(a, b);
                for (int j = 0; j < H; ++j)
                    for (int i = 0; i < W; ++i) {
                        Vec2 p((i + 0.5 - pen.x) / S, (pen.y - (j + 0.5)) / S);
                        Vec2 t = (p - g.originEm) * g.res;
                        if (t.x < 0 || t.y < 0 || t.x >= g.width || t.y >= g.height) continue;
                        std::size_t k = static_cast<std::size_t>(t.y) * g.width + static_cast<std::size_t>(t.x);
                        ++count[k];
                        ++mask.samples;
                        const double r = reference.at(i, j);
                        // Far from any edge both are exactly empty or full: Slug has nothing to win.
                        int cu = static_cast<int>(std::floor(t.x - 0.5)) + 1, cv = static_cast<int>(std::floor(t.y - 0.5)) + 1;
                        int state = settled[static_cast<std::size_t>(cv) * CW + cu];
                        if ((r == 0 || r == 1) && state == static_cast<int>(r)) continue;
                        double cs = state >= 0 ? state : sdfModelCoverage(field, p, S, options.smoothStep);
                        if ((r == 0 || r == 1) && cs == r) continue;
                        double es = 255.0 * (cs - r), el = 255.0 * (slug.coverage(p, S, options.slugAa) - r);
                        sdfSq[k] += es * es;
                        slugSq[k] += el * el;
                    }
            }
    }
    for (std::size_t k = 0; k < texels; ++k) {
        if (count[k] == 0) continue;
        double es = std::sqrt(sdfSq[k] / count[k]), el = std::sqrt(slugSq[k] / count[k]);
        if (es - el > options.maxErrorGrey) mask.marked[k] = 1, ++mask.markedTexels;
    }
    mask.buildMs = msSince(start);
    return mask;
}

int errorMaskPhases(double scale) { return std::max(2, static_cast<int>(std::ceil(4.0 / scale - 1e-9))); }

std::vector<uint8_t> errorSelector(const ErrorMask& mask) {
    std::vector<Vec2> seeds;
    for (int v = 0; v < mask.grid.height; ++v)
        for (int u = 0; u < mask.grid.width; ++u)
            if (mask.marked[static_cast<std::size_t>(v) * mask.grid.width + u]) seeds.push_back(mask.grid.texelCenterEm(u, v));
    return seedSelector(mask.grid, seeds, kErrorReachTexels);
}

}  // namespace gs
