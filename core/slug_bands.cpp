#include "slug_bands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "overlap_removal.h"
#include "parallel.h"
#include "slug_cells.h"

namespace gs {

// [SECTION] half floats

uint16_t halfFromFloat(float f) {
    uint32_t x;
    std::memcpy(&x, &f, 4);
    uint32_t sign = (x >> 16) & 0x8000u;
    uint32_t mag = x & 0x7FFFFFFFu;
    if (mag >= 0x7F800000u) return static_cast<uint16_t>(sign | 0x7C00u | (mag > 0x7F800000u ? 0x200u : 0u));
    if (mag >= 0x477FF000u) return static_cast<uint16_t>(sign | 0x7C00u);  // rounds past 65504: infinity
    if (mag < 0x38800000u) {
        // Subnormal half (or zero): value = m · 2^-24; round the float's significand to that grid.
        if (mag < 0x33000000u) return static_cast<uint16_t>(sign);  // below half the smallest subnormal
        int e = static_cast<int>(mag >> 23);
        uint32_t m = (mag & 0x7FFFFFu) | 0x800000u;
        int shift = 126 - e;  // 14 + (127 - 1 - e): bits dropped to reach 2^-24 units
        uint32_t kept = m >> shift, rest = m & ((1u << shift) - 1), halfway = 1u << (shift - 1);
        if (rest > halfway || (rest == halfway && (kept & 1u))) ++kept;
        return static_cast<uint16_t>(sign | kept);
    }
    // Normal: rebias the exponent, round 13 dropped bits to nearest even (a carry may bump the exponent).
    uint32_t h = ((mag - 0x38000000u) >> 13);
    uint32_t rest = mag & 0x1FFFu;
    if (rest > 0x1000u || (rest == 0x1000u && (h & 1u))) ++h;
    return static_cast<uint16_t>(sign | h);
}

float floatFromHalf(uint16_t h) {
    uint32_t sign = static_cast<uint32_t>(h & 0x8000u) << 16;
    uint32_t e = (h >> 10) & 0x1Fu, m = h & 0x3FFu;
    uint32_t x;
    if (e == 0) {
        float v = std::ldexp(static_cast<float>(m), -24);
        std::memcpy(&x, &v, 4);
        x |= sign;
    } else if (e == 31) {
        x = sign | 0x7F800000u | (m << 13);
    } else {
        x = sign | ((e + 112u) << 23) | (m << 13);
    }
    float f;
    std::memcpy(&f, &x, 4);
    return f;
}

float quantiseSlug(double v, int precision) {
    float f = static_cast<float>(v);
    return precision == 32 ? f : floatFromHalf(halfFromFloat(f));
}

// [SECTION] quantised outline

Vec2 slugCurveOrigin(const Outline& outline) {
    Box b = outline.bounds();
    if (b.empty()) return Vec2(0.0);
    auto grid = [](double v) { return std::round(v * 64.0) / 64.0; };
    return Vec2(grid(0.5 * (b.lo.x + b.hi.x)), grid(0.5 * (b.lo.y + b.hi.y)));
}

namespace {

// The curves as the texture stores them: relative to `origin`, quantised.
std::vector<std::vector<QuadCurve>> quantiseRelative(const Outline& outline, int precision, Vec2 origin) {
    std::vector<std::vector<QuadCurve>> out;
    auto q = [precision, origin](Vec2 p) {
        return Vec2(quantiseSlug(p.x - origin.x, precision), quantiseSlug(p.y - origin.y, precision));
    };
    for (const auto& contour : outline.contours) {
        const auto& cs = contour.curves;
        std::vector<QuadCurve> qc;
        for (std::size_t i = 0; i < cs.size(); ++i) {
            // The end point is the next curve's quantised start, so contours close exactly.
            QuadCurve c{q(cs[i].p0), q(cs[i].p1), q(cs[(i + 1) % cs.size()].p0)};
            if (c.p0 == c.p1 && c.p1 == c.p2) continue;  // a point: no crossing, no area
            qc.push_back(c);
        }
        if (!qc.empty()) out.push_back(std::move(qc));
    }
    return out;
}

}  // namespace

std::vector<std::vector<QuadCurve>> quantiseOutline(const Outline& outline, int precision) {
    const Vec2 origin = slugCurveOrigin(outline);
    auto out = quantiseRelative(outline, precision, origin);
    for (auto& contour : out)
        for (auto& c : contour) c = {c.p0 + origin, c.p1 + origin, c.p2 + origin};  // exact in double
    return out;
}

// [SECTION] bands

namespace {

struct Extent {
    double lo, hi;
};

// Curve lists of `n` bands along one axis. `ext[i]` is curve i's control-point range on the band
// axis, `order` the curves sorted by descending key (max along the ray), `skip[i]` a straight
// line parallel to the rays (never crossed). Band b holds the samples with
// floor(em · scale + offset) = b (the end bands reach to infinity), grown by `growEm`.
struct BandRanges {
    int n;
    float scale, offset;
    double growEm;
    double lo(int b) const {
        return b == 0 ? -std::numeric_limits<double>::infinity() : (b - double(offset)) / double(scale) - growEm;
    }
    double hi(int b) const {
        return b == n - 1 ? std::numeric_limits<double>::infinity() : (b + 1 - double(offset)) / double(scale) + growEm;
    }
    bool meets(const Extent& e, int b) const { return e.hi >= lo(b) && e.lo <= hi(b); }
    // The bands a range meets: solved in closed form, then settled with the exact test above.
    void span(const Extent& e, int& first, int& last) const {
        first = std::clamp(static_cast<int>(std::ceil((e.lo - growEm) * scale + offset - 1.0)), 0, n - 1);
        last = std::clamp(static_cast<int>(std::floor((e.hi + growEm) * scale + offset)), 0, n - 1);
        while (first > 0 && meets(e, first - 1)) --first;
        while (first < n - 1 && !meets(e, first)) ++first;
        while (last < n - 1 && meets(e, last + 1)) ++last;
        while (last > first && !meets(e, last)) --last;
    }
};

std::vector<std::vector<int>> bandLists(const std::vector<Extent>& ext, const std::vector<int>& order,
                                        const std::vector<bool>& skip, const BandRanges& r) {
    std::vector<std::vector<int>> lists(static_cast<std::size_t>(r.n));
    for (int i : order) {
        if (skip[i]) continue;
        int first, last;
        r.span(ext[i], first, last);
        for (int b = first; b <= last; ++b)
            if (r.meets(ext[i], b)) lists[static_cast<std::size_t>(b)].push_back(i);
    }
    return lists;
}

void bandTransform(double lo, double hi, int n, float& scale, float& offset) {
    double size = std::max(hi - lo, 1e-6);
    scale = static_cast<float>(n / size);
    offset = static_cast<float>(-lo * double(scale));
}

struct Axis {
    std::vector<Extent> ext;
    std::vector<double> key;
    std::vector<bool> skip;
    std::vector<int> order;  // by descending key, ties by index
};

// Axis data for horizontal bands (band axis y, ray axis x) or vertical bands (swap).
Axis axisOf(const std::vector<QuadCurve>& curves, bool horizontal) {
    Axis a;
    for (const auto& c : curves) {
        auto along = [horizontal](Vec2 p) { return horizontal ? p.y : p.x; };
        auto ray = [horizontal](Vec2 p) { return horizontal ? p.x : p.y; };
        double y0 = along(c.p0), y1 = along(c.p1), y2 = along(c.p2);
        a.ext.push_back({std::min({y0, y1, y2}), std::max({y0, y1, y2})});
        a.key.push_back(std::max({ray(c.p0), ray(c.p1), ray(c.p2)}));
        a.skip.push_back(y0 == y1 && y1 == y2);
    }
    a.order.resize(curves.size());
    for (std::size_t i = 0; i < a.order.size(); ++i) a.order[i] = static_cast<int>(i);
    std::stable_sort(a.order.begin(), a.order.end(), [&a](int p, int q) { return a.key[p] > a.key[q]; });
    return a;
}

double growOf(double expandEm) { return kSlugBandOverlapEm + expandEm; }

// Auto count: the smallest largest list within the entry budget, then the smallest mean, then
// the fewest bands (only list sizes are needed: counted with a difference array per count).
int autoBandCount(const Axis& a, double lo, double hi, double expandEm, double budget) {
    int relevant = 0;
    for (bool s : a.skip) relevant += !s;
    int best = 1;
    long bestMax = std::numeric_limits<long>::max();
    double bestMean = std::numeric_limits<double>::infinity();
    std::vector<long> diff(kSlugMaxBands + 1);
    for (int n = 1; n <= kSlugMaxBands; ++n) {
        BandRanges r{n, 0, 0, growOf(expandEm)};
        bandTransform(lo, hi, n, r.scale, r.offset);
        std::fill(diff.begin(), diff.end(), 0);
        for (std::size_t i = 0; i < a.ext.size(); ++i) {
            if (a.skip[i]) continue;
            int first, last;
            r.span(a.ext[i], first, last);
            ++diff[static_cast<std::size_t>(first)];
            --diff[static_cast<std::size_t>(last) + 1];
        }
        long total = 0, largest = 0, running = 0;
        for (int b = 0; b < n; ++b) {
            running += diff[static_cast<std::size_t>(b)];
            total += running;
            largest = std::max(largest, running);
        }
        if (n > 1 && static_cast<double>(total) > budget * relevant + n) continue;
        double mean = static_cast<double>(total) / n;
        if (largest < bestMax || (largest == bestMax && mean < bestMean - 1e-9)) {
            bestMax = largest;
            bestMean = mean;
            best = n;
        }
    }
    return best;
}

}  // namespace

Result<void> checkSlugSettings(const SlugSettings& s) {
    for (int n : {s.hbands, s.vbands})
        if (n < 0 || n > kSlugMaxFixedBands)
            return makeError("Slug: " + std::to_string(n) + " bands; counts are 1–32, or 0 for auto.");
    if (s.precision != 16 && s.precision != 32)
        return makeError("Slug: curve precision " + std::to_string(s.precision) + " bits; it is 16 or 32.");
    if (!(s.ssMinPx > 0)) return makeError("Slug: ss_min_px must be a positive size.");
    return {};
}

double slugBandGrowthEm(const SlugSettings& s) {
    return s.aa == SlugAa::Ss || s.aa == SlugAa::Exact ? 0.5 / s.ssMinPx : 0.0;
}

void chooseSlugBandCounts(const std::vector<QuadCurve>& curves, const Box& emBox, const SlugSettings& s,
                          double autoBudget, int& hbands, int& vbands) {
    double grow = slugBandGrowthEm(s);
    hbands = s.hbands > 0 ? s.hbands : autoBandCount(axisOf(curves, true), emBox.lo.y, emBox.hi.y, grow, autoBudget);
    vbands = s.vbands > 0 ? s.vbands : autoBandCount(axisOf(curves, false), emBox.lo.x, emBox.hi.x, grow, autoBudget);
}

SlugGlyphBands buildGlyphBands(const std::vector<QuadCurve>& curves, const Box& emBox, int hbands, int vbands,
                               double expandEm, float& scaleX, float& scaleY, float& offsetX, float& offsetY) {
    SlugGlyphBands b;
    bandTransform(emBox.lo.y, emBox.hi.y, hbands, scaleY, offsetY);
    bandTransform(emBox.lo.x, emBox.hi.x, vbands, scaleX, offsetX);
    Axis h = axisOf(curves, true), v = axisOf(curves, false);
    b.h = bandLists(h.ext, h.order, h.skip, {hbands, scaleY, offsetY, growOf(expandEm)});
    b.v = bandLists(v.ext, v.order, v.skip, {vbands, scaleX, offsetX, growOf(expandEm)});
    // The reverse lists: ascending min along the ray (ties by index), for rays towards −x / −y.
    auto reversed = [&curves](const std::vector<std::vector<int>>& lists, bool vertical) {
        std::vector<std::vector<int>> out = lists;
        auto minOf = [&curves, vertical](int i) {
            const QuadCurve& c = curves[static_cast<std::size_t>(i)];
            return vertical ? std::min({c.p0.y, c.p1.y, c.p2.y}) : std::min({c.p0.x, c.p1.x, c.p2.x});
        };
        for (auto& l : out) {
            std::sort(l.begin(), l.end());
            std::stable_sort(l.begin(), l.end(), [&](int p, int q) { return minOf(p) < minOf(q); });
        }
        return out;
    };
    b.hRev = reversed(b.h, false);
    b.vRev = reversed(b.v, true);
    return b;
}

// [SECTION] textures

namespace {

// One glyph's share of the textures before placement.
struct GlyphBuild {
    std::vector<std::vector<QuadCurve>> contours;
    SlugGlyphInfo info;
    SlugGlyphBands bands;
    std::vector<SlugCell> cells;
};

GlyphBuild buildGlyph(const Outline& outline, uint32_t id, const SlugSettings& o, double autoBudget) {
    GlyphBuild g;
    g.info.glyph = id;
    // Exact sums areas: a region covered twice would count twice, so it stores the boundary of
    // the filled region instead (the other modes keep the font's contours, as the thesis).
    Outline removed;
    if (o.aa == SlugAa::Exact) removed = removeOverlaps(outline, {.evenOdd = o.evenOdd}).outline;
    const Outline& drawn = o.aa == SlugAa::Exact ? removed : outline;
    // Relative to the curve origin from here on: the texture's values, bands and cells.
    const Vec2 origin = slugCurveOrigin(drawn);
    g.contours = quantiseRelative(drawn, o.precision, origin);
    std::vector<QuadCurve> flat;
    for (const auto& c : g.contours) flat.insert(flat.end(), c.begin(), c.end());
    g.info.curves = static_cast<int>(flat.size());
    if (flat.empty()) return g;
    Box box;
    for (const auto& c : flat) box.add(curveBounds(c));
    g.info.originEm = origin;
    g.info.emBox = {box.lo + origin, box.hi + origin};
    g.info.empty = false;
    int hb = 0, vb = 0;
    chooseSlugBandCounts(flat, box, o, autoBudget, hb, vb);
    g.info.hbands = hb;
    g.info.vbands = vb;
    g.bands = buildGlyphBands(flat, box, hb, vb, slugBandGrowthEm(o), g.info.bandScaleX, g.info.bandScaleY,
                              g.info.bandOffsetX, g.info.bandOffsetY);
    auto stats = [](const std::vector<std::vector<int>>& lists, int& mx, double& mean) {
        std::size_t total = 0;
        for (const auto& l : lists) {
            total += l.size();
            mx = std::max(mx, static_cast<int>(l.size()));
        }
        mean = lists.empty() ? 0 : static_cast<double>(total) / static_cast<double>(lists.size());
    };
    stats(g.bands.h, g.info.hMaxCurves, g.info.hMeanCurves);
    stats(g.bands.v, g.info.vMaxCurves, g.info.vMeanCurves);
    g.cells = buildSlugCells(flat, box, {vb, g.info.bandScaleX, g.info.bandOffsetX},
                             {hb, g.info.bandScaleY, g.info.bandOffsetY}, g.bands.h, g.bands.v);
    for (const auto& c : g.cells) {
        g.info.solidCells += !c.mixed && c.winding != 0;
        g.info.emptyCells += !c.mixed && c.winding == 0;
    }
    return g;
}

class CurveWriter {
public:
    explicit CurveWriter(int precision) : precision_(precision) {}
    // Writes a contour; `where` receives each curve's first texel index.
    void contour(const std::vector<QuadCurve>& curves, std::vector<uint32_t>& where) {
        // pos_ is where the next curve starts; within a contour it already holds that curve's
        // start point (the previous end point), which the write below repeats bit for bit.
        for (const auto& c : curves) {
            if (pos_ % kSlugTextureWidth == kSlugTextureWidth - 1) {
                // One texel left in the row: it keeps the end point alone; the contour resumes below.
                pos_ += 1;
            }
            set(pos_, c.p0, c.p1);
            where.push_back(static_cast<uint32_t>(pos_));
            set(pos_ + 1, c.p2, Vec2(0.0));
            pos_ += 1;
        }
        pos_ += 1;
    }
    int rows() const { return static_cast<int>(pos_ / kSlugTextureWidth) + 1; }
    void finish(SlugData& d) {
        d.curveRows = rows();
        std::size_t n = static_cast<std::size_t>(d.curveRows) * kSlugTextureWidth * 4;
        values_.resize(n, 0.0f);
        if (precision_ == 32) {
            d.curveFloat = std::move(values_);
        } else {
            d.curveHalf.resize(n);
            for (std::size_t i = 0; i < n; ++i) d.curveHalf[i] = halfFromFloat(values_[i]);
        }
    }

private:
    void set(std::size_t texel, Vec2 a, Vec2 b) {
        if (values_.size() < (texel + 1) * 4) values_.resize((texel + 1) * 4 + 4 * kSlugTextureWidth, 0.0f);
        float* t = &values_[texel * 4];
        t[0] = static_cast<float>(a.x);
        t[1] = static_cast<float>(a.y);
        t[2] = static_cast<float>(b.x);
        t[3] = static_cast<float>(b.y);
    }
    int precision_;
    std::size_t pos_ = 0;
    std::vector<float> values_;
};

}  // namespace

std::size_t SlugData::gpuBytes() const {
    return curveHalf.size() * 2 + curveFloat.size() * 4 + bandTexels.size() * 2 + inlineTexels.size() * 4;
}

Result<SlugData> buildSlugData(const std::vector<const Outline*>& outlines, const std::vector<uint32_t>& ids,
                               const SlugSettings& o, const std::string& where, double autoBudget) {
    auto valid = checkSlugSettings(o);
    if (!valid.ok()) return makeError(where + ": " + valid.error());
    std::vector<GlyphBuild> built(outlines.size());
    parallelFor(outlines.size(), [&](std::size_t i) { built[i] = buildGlyph(*outlines[i], ids[i], o, autoBudget); });

    SlugData d;
    d.precision = o.precision;
    d.expandEm = static_cast<float>(slugBandGrowthEm(o));
    CurveWriter curves(o.precision);
    std::vector<uint16_t>& bands = d.bandTexels;
    std::vector<std::pair<std::size_t, uint32_t>> entries;  // (band texel, curve texel) of every list entry
    for (auto& g : built) {
        SlugGlyphInfo& info = g.info;
        if (info.empty) {
            d.glyphs.push_back(info);
            continue;
        }
        std::vector<uint32_t> loc;
        for (const auto& c : g.contours) curves.contour(c, loc);
        // Headers, cells, then lists (each followed by its reverse); a list equal to the
        // previous band's is shared, not repeated.
        std::size_t start = bands.size() / 2;
        int headers = info.hbands + info.vbands;
        std::vector<uint16_t> local(static_cast<std::size_t>(headers) * 2, 0);
        for (const auto& cell : g.cells) {
            uint16_t r, gg;
            encodeSlugCell(cell, r, gg);
            local.push_back(r);
            local.push_back(gg);
        }
        auto emit = [&](const std::vector<std::vector<int>>& lists, const std::vector<std::vector<int>>& rev,
                        int headerBase) -> bool {
            const std::vector<int>* prev = nullptr;
            uint32_t prevOffset = 0;
            for (std::size_t b = 0; b < lists.size(); ++b) {
                const auto& list = lists[b];
                uint32_t offset = static_cast<uint32_t>(local.size() / 2);
                if (prev && *prev == list) {
                    offset = prevOffset;
                } else {
                    for (const auto* l : {&list, &rev[b]})
                        for (int c : *l) {
                            uint32_t t = loc[static_cast<std::size_t>(c)];
                            entries.push_back({start + local.size() / 2, t});
                            local.push_back(static_cast<uint16_t>(t % kSlugTextureWidth));
                            local.push_back(static_cast<uint16_t>(t / kSlugTextureWidth));
                        }
                }
                if (offset > 0xFFFFu || list.size() > 0xFFFFu) return false;
                local[(headerBase + b) * 2] = static_cast<uint16_t>(list.size());
                local[(headerBase + b) * 2 + 1] = static_cast<uint16_t>(offset);
                prev = &list;
                prevOffset = offset;
            }
            return true;
        };
        if (!emit(g.bands.h, g.bands.hRev, 0) || !emit(g.bands.v, g.bands.vRev, info.hbands) ||
            local.size() / 2 > 0x10000u)
            return makeError(where + ", glyph " + std::to_string(info.glyph) +
                             ": its Slug band data passes 65,536 texels; use fewer bands.");
        info.bandStart = static_cast<uint32_t>(start);
        info.bandTexels = static_cast<int>(local.size() / 2);
        bands.insert(bands.end(), local.begin(), local.end());
        d.glyphs.push_back(info);
    }
    curves.finish(d);
    std::size_t texels = bands.size() / 2;
    d.bandRows = static_cast<int>(texels / kSlugTextureWidth) + 1;
    bands.resize(static_cast<std::size_t>(d.bandRows) * kSlugTextureWidth * 2, 0);
    // Inline lists: each entry's curve, copied bit for bit from the curve texture.
    const std::size_t stride = d.precision == 32 ? 2 : 1;
    d.inlineRows = d.bandRows * static_cast<int>(stride);
    d.inlineTexels.assign(static_cast<std::size_t>(d.inlineRows) * kSlugTextureWidth * 4, 0);
    for (const auto& [e, t] : entries) {
        uint32_t* out = &d.inlineTexels[e * stride * 4];
        std::size_t c = static_cast<std::size_t>(t) * 4;
        if (d.precision == 32) {
            std::memcpy(out, &d.curveFloat[c], 6 * sizeof(float));  // p0.x p0.y p1.x p1.y | p2.x p2.y
        } else {
            auto pack = [&](std::size_t i) { return uint32_t(d.curveHalf[i]) | uint32_t(d.curveHalf[i + 1]) << 16; };
            out[0] = pack(c);
            out[1] = pack(c + 2);
            out[2] = pack(c + 4);
        }
    }
    // Cells, inline: each cell's texel also gets (cell RG, h list start, v list start, counts),
    // the lists already turned the way the cell chose, so a pixel needs one fetch to start.
    for (const auto& info : d.glyphs) {
        if (info.empty) continue;
        std::size_t start = info.bandStart, headers = static_cast<std::size_t>(info.hbands + info.vbands);
        for (int by = 0; by < info.hbands; ++by)
            for (int bx = 0; bx < info.vbands; ++bx) {
                std::size_t ci = start + headers + static_cast<std::size_t>(by * info.vbands + bx);
                uint32_t r = bands[ci * 2], g = bands[ci * 2 + 1];
                std::size_t hh = start + static_cast<std::size_t>(by), vh = start + static_cast<std::size_t>(info.hbands + bx);
                uint32_t hCount = bands[hh * 2], hOff = bands[hh * 2 + 1];
                uint32_t vCount = bands[vh * 2], vOff = bands[vh * 2 + 1];
                uint32_t* out = &d.inlineTexels[ci * stride * 4];
                out[0] = r | g << 16;
                out[1] = static_cast<uint32_t>(start) + hOff + ((r & 1u) ? hCount : 0u);
                out[2] = static_cast<uint32_t>(start) + vOff + ((r & 2u) ? vCount : 0u);
                out[3] = hCount | vCount << 16;
            }
    }
    return d;
}

Result<std::shared_ptr<const Font>> slugCurvesFont(const std::shared_ptr<const Font>& font, const FontSettings& fontSettings,
                                                   const SlugSettings& slug) {
    if (slug.aa != SlugAa::Exact) return font;
    return font->withCubicTolerance(exactCurveToleranceEm(fontSettings, slug.precision));
}

Result<SlugData> buildSlugData(const Font& font, const std::vector<uint32_t>& glyphs, const SlugSettings& settings,
                               double autoBudget) {
    std::vector<const Outline*> outlines;
    for (uint32_t g : glyphs) {
        auto glyph = font.glyph(g);
        if (!glyph.ok()) return makeError(glyph.error());
        outlines.push_back(&glyph.value()->outline);
    }
    return buildSlugData(outlines, glyphs, settings, font.fileName(), autoBudget);
}

std::string slugDataKey(const SlugSettings& s, double autoBudget) {
    // buildGlyph and buildSlugData read the counts, the precision, the growth and, for exact
    // alone, the fill rule; every other difference of the AA modes is the shader's.
    const bool exact = s.aa == SlugAa::Exact;
    char key[160];
    std::snprintf(key, sizeof key, "h=%d|v=%d|p=%d|grow=%.17g|budget=%.17g|overlaps=%s", s.hbands, s.vbands,
                  s.precision, slugBandGrowthEm(s), autoBudget, !exact ? "kept" : s.evenOdd ? "even-odd" : "nonzero");
    return key;
}

}  // namespace gs
