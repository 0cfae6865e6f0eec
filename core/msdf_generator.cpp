#include "msdf_generator.h"

#include <array>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "curve_math.h"
#include "edge_coloring.h"
#include "msdf_distance.h"
#include "msdf_error_correction.h"
#include "overlap_removal.h"
#include "scanline_winding.h"
#include "sdf_generator.h"
#include "stopwatch.h"

namespace gs {

namespace {

// Edges closer than this (texels) get different colours where the corners allow: across a
// gap this narrow, bilinear filtering of a channel shared by both sides would thin it.
constexpr double kProximityTexels = 2.5;
// Texels farther than this from every edge (texels; a cell's corners lie within √2 of any
// point of it) hold the true distance in every channel.
constexpr double kFarTexels = 2.0;

// Nonzero fill at arbitrary points, one sorted list of ray crossings per distinct y: the
// error correction samples many points on few rows.
class RowWinding {
public:
    explicit RowWinding(const Outline& outline) : pieces_(monotonePieces(outline)) {}

    bool inside(Vec2 p) {
        // Samples come row by row: the last few rows answer most lookups.
        const RowCrossings* found = nullptr;
        for (const auto& [y, r] : recent_)
            if (r && y == p.y) found = r;
        if (!found) {
            auto it = rows_.find(p.y);
            if (it == rows_.end()) {
                it = rows_.emplace(p.y, RowCrossings()).first;
                it->second.build(pieces_, p.y);
            }
            found = &it->second;
            recent_[next_] = {p.y, found};
            next_ = (next_ + 1) % recent_.size();
        }
        return found->windingRightOf(p.x) != 0;
    }

private:
    std::vector<QuadCurve> pieces_;
    std::unordered_map<double, RowCrossings> rows_;  // node-based: pointers to rows stay valid
    std::array<std::pair<double, const RowCrossings*>, 4> recent_{};
    std::size_t next_ = 0;
};

// The channels of one point, em: a channel with no edge in reach holds the true distance.
std::array<double, 3> channelValues(const ChannelDistances& q, double sign) {
    std::array<double, 3> v{};
    for (int c = 0; c < 3; ++c) v[c] = q.found[c] ? q.channel[c] : sign * q.trueDistance;
    return v;
}

}  // namespace

DistanceField generateMsdf(const Outline& outline, const MsdfSettings& settings, MsdfStats* stats) {
    auto start = std::chrono::steady_clock::now();
    const int C = settings.mtsdf ? 4 : 3;
    DistanceField field;
    field.grid = fieldGridFor(outline, settings.res, settings.spreadTexels, C);
    const FieldGrid& g = field.grid;
    const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
    // The codes of every channel, 0..levels; an 8-bit field's are narrowed at the end.
    const bool wide = settings.bits == 16;
    const int levels = wide ? 65535 : 255;
    auto encode = [&](double texels) -> uint16_t {
        return wide ? encodeDistance16(texels, g.spreadTexels) : encodeDistance(texels, g.spreadTexels);
    };
    std::vector<uint16_t> codes(n * C, encode(-g.spreadTexels));
    MsdfStats st;

    // Edges of the visible boundary, coloured contour by contour.
    std::vector<ColoredEdge> edges;
    for (const auto& cc : colorEdges(filledBoundary(outline), settings.angleDeg, kProximityTexels / g.res)) {
        st.corners += static_cast<int>(cc.corners.size());
        edges.insert(edges.end(), cc.edges.begin(), cc.edges.end());
    }
    st.edges = static_cast<int>(edges.size());

    if (!edges.empty()) {
        // Edges farther than the spread are ignored: every value clamps there, and a channel
        // with no edge in reach holds the true distance, which agrees with the texel's sign.
        const double radiusEm = g.spreadTexels / g.res;
        MsdfEdgeSet set(edges, g, radiusEm);
        std::vector<int8_t> sign = insideMask(outline, g);
        std::vector<uint16_t> trueCodes(n);
        for (int v = 0; v < g.height; ++v)
            for (int u = 0; u < g.width; ++u) {
                std::size_t i = static_cast<std::size_t>(v) * g.width + u;
                ChannelDistances q = set.query(g.texelCenterEm(u, v));
                double s = sign[i];
                double trueTexels = s * q.trueDistance * g.res;
                std::array<double, 3> ch = channelValues(q, s);
                double m = median3(ch[0], ch[1], ch[2]);
                // The winding number is the truth; a median on the wrong side would draw a
                // hole or a blot, so such a texel gets true distance.
                if ((m > 0.0) != (s > 0.0) && m != 0.0) {
                    ch = {s * q.trueDistance, s * q.trueDistance, s * q.trueDistance};
                    ++st.signFixes;
                }
                // Beyond the cells an edge passes through the median only serves a minified
                // pixel's ramp, which true distance serves better.
                if (std::abs(trueTexels) > kFarTexels) ch = {s * q.trueDistance, s * q.trueDistance, s * q.trueDistance};
                trueCodes[i] = encode(trueTexels);
                for (int c = 0; c < 3; ++c) codes[i * C + c] = encode(ch[c] * g.res);
                if (C == 4) codes[i * C + 3] = trueCodes[i];
            }
        RowWinding winding(outline);
        ExactFieldFn exact = [&](Vec2 p) {
            double m = 0.0, d = 0.0, s = winding.inside(p) ? 1.0 : -1.0;
            if (!set.median(p, m, d) || (m > 0.0) != (s > 0.0)) m = s * d;
            return m * g.res;
        };
        FieldFitStats fit = fitMsdfTexels(g, codes, levels, trueCodes, exact, settings.correction, true);
        st.correctedTexels = fit.correctedTexels;
        st.refinedTexels = fit.refinedTexels;
    }
    field.texels.resize(codes.size());
    for (std::size_t i = 0; i < codes.size(); ++i)
        field.texels[i] = wide ? narrowCode(codes[i]) : static_cast<uint8_t>(codes[i]);
    if (wide) field.texels16 = std::move(codes);
    field.buildMs = msSince(start);
    if (stats) *stats = st;
    return field;
}

double reconstructTexels(const DistanceField& field, Vec2 p, int channel) {
    const FieldGrid& g = field.grid;
    if (g.width == 0 || g.height == 0) return -g.spreadTexels;
    // Texel coordinates with texel centres at integers, clamped to the edge like GL_CLAMP_TO_EDGE.
    Vec2 tc = (p - g.originEm) * g.res - 0.5;
    tc.x = std::clamp(tc.x, 0.0, g.width - 1.0);
    tc.y = std::clamp(tc.y, 0.0, g.height - 1.0);
    int u0 = std::min(static_cast<int>(tc.x), g.width - 1), v0 = std::min(static_cast<int>(tc.y), g.height - 1);
    int u1 = std::min(u0 + 1, g.width - 1), v1 = std::min(v0 + 1, g.height - 1);
    double fx = tc.x - u0, fy = tc.y - v0;
    auto value = [&](int c) {
        double a = field.value(u0, v0, c) * (1 - fx) + field.value(u1, v0, c) * fx;
        double b = field.value(u0, v1, c) * (1 - fx) + field.value(u1, v1, c) * fx;
        double enc = a * (1 - fy) + b * fy;
        return (enc - 0.5) * 2.0 * g.spreadTexels;
    };
    if (channel >= 0) return value(channel);
    if (g.channels < 3) return value(0);
    return median3(value(0), value(1), value(2));
}

}  // namespace gs
