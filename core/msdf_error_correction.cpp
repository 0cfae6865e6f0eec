#include "msdf_error_correction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

namespace {

// Distances matter to coverage only near zero: errors are compared after clamping to this
// window (texels); 0.5 covers the one-pixel ramp from the largest sizes down to 1 pixel per
// texel (64 px at 64/em), where a sharper fit at large sizes is worth more than one at small.
constexpr double kWindowTexels = 0.5;
// Cells whose texels come this near zero (texels) are measured; farther ones draw the same
// whatever a step does.
constexpr double kActiveTexels = 0.65;
// Samples per cell side, at (i + 0.5) / n.
constexpr int kSamples = 2;
// A cell with a sample off by this much (clamped, texels) is checked for a clash ...
constexpr double kClashTexels = 0.1;
// ... and corrected only where that lowers the squared error by at least this factor.
constexpr double kImproveRatio = 1.11;
constexpr int kRefinePasses = 2;
// A 16-bit field moves a texel to the error parabola's minimum, at most this far (texels), in
// up to this many passes (each pass visits the texels next to one that moved).
constexpr double kMaxShiftTexels = 0.25;
constexpr int kRefinePasses16 = 4;
// Texels whose four cells already err less than this (squared texels) are left alone.
constexpr double kRefineFloor = 1e-4;

double median3(double a, double b, double c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); }
double clampWindow(double d) { return std::clamp(d, -kWindowTexels, kWindowTexels); }

// Bilinear weights of the four texels (u, v), (u+1, v), (u, v+1), (u+1, v+1) at each sample.
struct SampleWeights {
    double w[kSamples * kSamples][4];
    SampleWeights() {
        for (int s = 0; s < kSamples * kSamples; ++s) {
            double fx = (s % kSamples + 0.5) / kSamples, fy = (s / kSamples + 0.5) / kSamples;
            w[s][0] = (1 - fx) * (1 - fy);
            w[s][1] = fx * (1 - fy);
            w[s][2] = (1 - fx) * fy;
            w[s][3] = fx * fy;
        }
    }
};
const SampleWeights kWeights;

class Fitter {
public:
    Fitter(const FieldGrid& grid, std::vector<uint16_t>& codes, int levels, const std::vector<uint16_t>& trueCodes,
           const ExactFieldFn& exact)
        : codes_(codes), g_(grid), W_(g_.width), H_(g_.height), C_(g_.channels), levels_(levels), true_(trueCodes),
          exact_(exact) {
        val_.resize(static_cast<std::size_t>(W_) * H_ * 3);
        for (std::size_t i = 0; i < true_.size(); ++i)
            for (int c = 0; c < 3; ++c) val_[i * 3 + c] = decode(codes_[i * C_ + c]);
        // Cells (u, v) for u in [−1, W − 1], v in [−1, H − 1]: the ring outside the field is
        // never active, so neighbours need no bounds checks.
        cells_.resize(static_cast<std::size_t>(W_ + 1) * (H_ + 1));
        fallback_.assign(true_.size(), 0);
        std::vector<double> median(true_.size()), nearest(true_.size());
        for (std::size_t i = 0; i < true_.size(); ++i) {
            const double* c = &val_[i * 3];
            median[i] = median3(c[0], c[1], c[2]);
            nearest[i] = std::min({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])});
        }
        for (int v = 0; v + 1 < H_; ++v)
            for (int u = 0; u + 1 < W_; ++u) cells_[cell(u, v)].active = nearZero(u, v, median, nearest);
    }

    int correct() {
        int changed = 0;
        for (int v = 0; v + 1 < H_; ++v)
            for (int u = 0; u + 1 < W_; ++u) {
                if (!cells_[cell(u, v)].active || maxSampleError(u, v) <= kClashTexels) continue;
                changed += correctCell(u, v);
            }
        return changed;
    }

    int refine() {
        // The texels next to measured cells; after the first pass only those next to a texel
        // that moved can gain from another step.
        std::vector<std::size_t> todo;
        for (int v = 0; v < H_; ++v)
            for (int u = 0; u < W_; ++u)
                if (touchesActive(u, v)) todo.push_back(texel(u, v));
        std::vector<uint8_t> moved(true_.size(), 0), queued(true_.size(), 0);
        const int passes = levels_ == 255 ? kRefinePasses : kRefinePasses16;
        for (int pass = 0; pass < passes && !todo.empty(); ++pass) {
            std::vector<std::size_t> next;
            for (std::size_t i : todo) {
                const int u = static_cast<int>(i % W_), v = static_cast<int>(i / W_);
                if (regionError(u - 1, v - 1, u, v) < kRefineFloor) continue;
                // The error as a parabola in the shift s: e(s) = e + g s + c s² / 2. An 8-bit
                // field takes one code against the gradient, tried only where the parabola
                // falls over one code (|g| δ > c δ² / 2); a 16-bit one goes to the minimum
                // −g / c (then half of it), rounded to codes.
                double grad, curvature;
                gradient(u, v, grad, curvature);
                if (std::abs(grad) <= 0.5 * curvature * codeStep_) continue;
                if (levels_ == 255) {
                    if (!tryStep(u, v, grad > 0.0 ? -1 : 1)) continue;
                } else {
                    const double limit = kMaxShiftTexels / codeStep_;
                    const int step = static_cast<int>(std::lround(std::clamp(-grad / curvature / codeStep_, -limit, limit)));
                    if (step == 0 || (!tryStep(u, v, step) && (step / 2 == 0 || !tryStep(u, v, step / 2)))) continue;
                }
                moved[i] = 1;
                for (int dv = -1; dv <= 1; ++dv)
                    for (int du = -1; du <= 1; ++du) {
                        int nu = u + du, nv = v + dv;
                        if (nu < 0 || nv < 0 || nu >= W_ || nv >= H_ || queued[texel(nu, nv)] == pass + 1) continue;
                        queued[texel(nu, nv)] = static_cast<uint8_t>(pass + 1);
                        if (touchesActive(nu, nv)) next.push_back(texel(nu, nv));
                    }
            }
            std::sort(next.begin(), next.end());
            todo = std::move(next);
        }
        return static_cast<int>(std::count(moved.begin(), moved.end(), 1));
    }

private:
    struct Cell {
        bool active = false;   // measured: it can draw something near an edge
        bool valid = false;    // r and error are up to date
        float r[kSamples * kSamples];    // reconstruction at the samples, texels
        float ref[kSamples * kSamples];  // exact reference, clamped; NaN until needed
        double error = 0.0;              // Σ (clamp(r) − ref)²
        Cell() { std::fill(std::begin(ref), std::end(ref), std::numeric_limits<float>::quiet_NaN()); }
    };

    std::size_t texel(int u, int v) const { return static_cast<std::size_t>(v) * W_ + u; }
    std::size_t cell(int u, int v) const { return static_cast<std::size_t>(v + 1) * (W_ + 1) + (u + 1); }
    double decode(int code) const { return (static_cast<double>(code) / levels_ - 0.5) * 2.0 * g_.spreadTexels; }
    const double* channels(int u, int v) const { return &val_[texel(u, v) * 3]; }

    // Whether a cell can draw anything near an edge: a texel median near zero, medians of
    // both signs, or channels that cross (no one channel is the median at all four texels)
    // with one of them near zero. `median` and `nearest` (the channel nearest zero, absolute)
    // are per texel.
    bool nearZero(int u, int v, const std::vector<double>& median, const std::vector<double>& nearest) const {
        const std::size_t idx[4] = {texel(u, v), texel(u + 1, v), texel(u, v + 1), texel(u + 1, v + 1)};
        bool pos = false, neg = false, nearMedian = false, nearChannel = false;
        for (std::size_t i : idx) {
            (median[i] > 0.0 ? pos : neg) = true;
            nearMedian = nearMedian || std::abs(median[i]) < kActiveTexels;
            nearChannel = nearChannel || nearest[i] < kActiveTexels;
        }
        if (nearMedian || (pos && neg)) return true;
        if (!nearChannel) return false;
        for (int mid = 0; mid < 3; ++mid) {
            int a = (mid + 1) % 3, b = (mid + 2) % 3;
            bool up = true, down = true;
            for (std::size_t i : idx) {
                const double* c = &val_[i * 3];
                up = up && c[a] >= c[mid] && c[mid] >= c[b];
                down = down && c[b] >= c[mid] && c[mid] >= c[a];
            }
            if (up || down) return false;  // the filtered median is the filtered medians
        }
        return true;
    }

    bool touchesActive(int u, int v) const {
        for (int dv = -1; dv <= 0; ++dv)
            for (int du = -1; du <= 0; ++du)
                if (cells_[cell(u + du, v + dv)].active) return true;
        return false;
    }

    // Brings a cell's reconstruction and error up to date (the exact reference on first use).
    Cell& measured(int u, int v) {
        Cell& c = cells_[cell(u, v)];
        if (c.valid) return c;
        const double *t[4] = {channels(u, v), channels(u + 1, v), channels(u, v + 1), channels(u + 1, v + 1)};
        c.error = 0.0;
        for (int s = 0; s < kSamples * kSamples; ++s) {
            const double* w = kWeights.w[s];
            double ch[3];
            for (int k = 0; k < 3; ++k) ch[k] = w[0] * t[0][k] + w[1] * t[1][k] + w[2] * t[2][k] + w[3] * t[3][k];
            c.r[s] = static_cast<float>(median3(ch[0], ch[1], ch[2]));
            if (std::isnan(c.ref[s])) {
                double fx = (s % kSamples + 0.5) / kSamples, fy = (s / kSamples + 0.5) / kSamples;
                c.ref[s] = static_cast<float>(clampWindow(exact_(g_.texelCenterEm(u, v) + Vec2(fx, fy) / g_.res)));
            }
            double d = clampWindow(c.r[s]) - c.ref[s];
            c.error += d * d;
        }
        c.valid = true;
        return c;
    }

    double cellError(int u, int v) {
        if (!cells_[cell(u, v)].active) return 0.0;
        return measured(u, v).error;
    }

    // Error of the cells in [u0, u1] × [v0, v1].
    double regionError(int u0, int v0, int u1, int v1) {
        double e = 0.0;
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u) e += cellError(u, v);
        return e;
    }

    double maxSampleError(int u, int v) {
        const Cell& c = measured(u, v);
        double e = 0.0;
        for (int s = 0; s < kSamples * kSamples; ++s) e = std::max(e, std::abs(clampWindow(c.r[s]) - c.ref[s]));
        return e;
    }

    // d(error)/d(shift) of moving every channel of texel (u, v) by a distance, and the
    // curvature of the error in that shift: a uniform shift moves each filtered channel,
    // hence the median, by the texel's bilinear weight.
    void gradient(int u, int v, double& grad, double& curvature) {
        grad = curvature = 0.0;
        for (int dv = -1; dv <= 0; ++dv)
            for (int du = -1; du <= 0; ++du) {
                int cu = u + du, cv = v + dv;
                if (!cells_[cell(cu, cv)].active) continue;
                const Cell& c = measured(cu, cv);
                const int corner = (du == 0 ? 0 : 1) + (dv == 0 ? 0 : 2);
                for (int s = 0; s < kSamples * kSamples; ++s) {
                    if (std::abs(c.r[s]) >= kWindowTexels) continue;
                    double w = kWeights.w[s][corner];
                    grad += 2.0 * (c.r[s] - c.ref[s]) * w;
                    curvature += 2.0 * w * w;
                }
            }
    }

    // The cells using texel (u, v) are out of date.
    void touch(int u, int v) {
        for (int dv = -1; dv <= 0; ++dv)
            for (int du = -1; du <= 0; ++du)
                cells_[cell(u + du, v + dv)].valid = false;
    }

    void setTexel(std::size_t i, const uint16_t code[3]) {
        touch(static_cast<int>(i % W_), static_cast<int>(i / W_));
        for (int c = 0; c < 3; ++c) {
            codes_[i * C_ + c] = code[c];
            val_[i * 3 + c] = decode(code[c]);
        }
    }

    void saveTexel(std::size_t i, uint16_t code[3]) const {
        for (int c = 0; c < 3; ++c) code[c] = codes_[i * C_ + c];
    }

    // Saves the cells of [u0, u1] × [v0, v1] so a rejected change can be undone without
    // measuring again.
    void saveCells(int u0, int v0, int u1, int v1, std::vector<Cell>& out) const {
        out.clear();
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u)
                out.push_back(cells_[cell(u, v)]);
    }
    void restoreCells(int u0, int v0, int u1, int v1, const std::vector<Cell>& in) {
        std::size_t k = 0;
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u)
                cells_[cell(u, v)] = in[k++];
    }

    // Tries true distance in each texel of the cell alone and in all four; keeps the best
    // if it is clearly better over every cell those texels touch.
    int correctCell(int u, int v) {
        const std::size_t idx[4] = {texel(u, v), texel(u + 1, v), texel(u, v + 1), texel(u + 1, v + 1)};
        uint16_t saved[4][3];
        for (int k = 0; k < 4; ++k) saveTexel(idx[k], saved[k]);
        const double before = regionError(u - 1, v - 1, u + 1, v + 1);
        saveCells(u - 1, v - 1, u + 1, v + 1, scratch_);
        int bestMask = 0;
        double best = before;
        for (int mask : {1, 2, 4, 8, 15}) {
            bool useful = false;
            for (int k = 0; k < 4; ++k)
                if ((mask >> k & 1) && !fallback_[idx[k]]) {
                    const uint16_t t[3] = {true_[idx[k]], true_[idx[k]], true_[idx[k]]};
                    setTexel(idx[k], t);
                    useful = true;
                }
            if (useful) {
                double e = regionError(u - 1, v - 1, u + 1, v + 1);
                if (e < best) best = e, bestMask = mask;
            }
            for (int k = 0; k < 4; ++k) setTexel(idx[k], saved[k]);
        }
        restoreCells(u - 1, v - 1, u + 1, v + 1, scratch_);
        if (bestMask == 0 || best * kImproveRatio >= before) return 0;
        int changed = 0;
        for (int k = 0; k < 4; ++k)
            if ((bestMask >> k & 1) && !fallback_[idx[k]]) {
                const uint16_t t[3] = {true_[idx[k]], true_[idx[k]], true_[idx[k]]};
                setTexel(idx[k], t);
                fallback_[idx[k]] = 1;
                ++changed;
            }
        return changed;
    }

    // Moves every channel of texel (u, v) by `step` codes if that lowers the error around it.
    bool tryStep(int u, int v, int step) {
        const std::size_t i = texel(u, v);
        uint16_t saved[3], moved[3];
        saveTexel(i, saved);
        bool possible = false;
        for (int c = 0; c < 3; ++c) {
            int m = saved[c] + step;
            possible = possible || (m >= 0 && m <= levels_);
            moved[c] = static_cast<uint16_t>(std::clamp(m, 0, levels_));
        }
        if (!possible) return false;
        const double before = regionError(u - 1, v - 1, u, v);
        saveCells(u - 1, v - 1, u, v, scratch_);
        setTexel(i, moved);
        if (regionError(u - 1, v - 1, u, v) < before - 1e-12) return true;
        setTexel(i, saved);
        restoreCells(u - 1, v - 1, u, v, scratch_);
        return false;
    }

    std::vector<uint16_t>& codes_;
    const FieldGrid& g_;
    const int W_, H_, C_;
    const int levels_;              // 255 or 65535
    const std::vector<uint16_t>& true_;
    const ExactFieldFn& exact_;
    const double codeStep_ = 2.0 * g_.spreadTexels / levels_;  // texels between codes
    std::vector<double> val_;       // decoded channels, 3 a texel
    std::vector<Cell> cells_;
    std::vector<Cell> scratch_;
    std::vector<uint8_t> fallback_; // texels already holding true distance
};

}  // namespace

FieldFitStats fitMsdfTexels(const FieldGrid& grid, std::vector<uint16_t>& codes, int levels,
                            const std::vector<uint16_t>& trueCodes, const ExactFieldFn& exact, bool correct, bool refine) {
    FieldFitStats st;
    if (grid.width < 2 || grid.height < 2 || grid.channels < 3) return st;
    Fitter fit(grid, codes, levels, trueCodes, exact);
    if (correct) st.correctedTexels = fit.correct();
    if (refine) st.refinedTexels = fit.refine();
    return st;
}

}  // namespace gs
