// The Slug vertex attributes, shared by slug.vert and hybrid.vert (core/gl/slug_vertex.h is the
// C++ side; keep the two in step), and the dilation corner they carry.
layout(location = 0) in vec2 aPos;    // layout px, y down
layout(location = 1) in vec2 aEm;     // em, y up, relative to the glyph's curve origin (its curves and bands too)
layout(location = 2) in vec4 aGlyph;  // band start, horizontal bands, vertical bands, dilation (0 none, 1 + corner)
layout(location = 3) in vec4 aBand;   // band transform: scale x, y, offset x, y

/// Whether this vertex is to be dilated, and then the em directions away from the box at its
/// corner (bit 0 right, bit 1 top), (±1, ±1).
bool slugDilatedCorner(out vec2 outwardEm) {
    outwardEm = vec2(0.0);
    if (aGlyph.w < 0.5) return false;
    int corner = int(aGlyph.w + 0.5) - 1;
    outwardEm = vec2((corner & 1) != 0 ? 1.0 : -1.0, (corner & 2) != 0 ? 1.0 : -1.0);
    return true;
}
