// Dynamic dilation of a glyph quad (thesis 4; Lengyel's dynamic dilation): moves one corner of
// the glyph's em box outward so that on screen every edge of the box moves out by half a pixel
// (the extent of a pixel square along the edge's normal), and moves the em coordinate with it.
// Exact under a perspective transform: the new corner is projected back onto the text plane.
// For the vertex stage; it does not clip or cull.

/// `pos`: layout px of the corner, `em`: its em coordinate, `outwardEm`: (±1, ±1), the em
/// directions away from the box; `layoutPerEm` = d(layout)/d(em), e.g. (size, −size);
/// `m`: layout px → clip; `viewport`: target size, px.
void slugDilate(inout vec2 pos, inout vec2 em, vec2 outwardEm, vec2 layoutPerEm, mat4 m, vec2 viewport) {
    vec4 c = m * vec4(pos, 0.0, 1.0);
    if (c.w <= 0.0) return;
    vec2 halfVp = 0.5 * viewport;
    vec2 screen = c.xy / c.w * halfVp;  // px, relative to the viewport centre
    // Jacobian of screen px with respect to layout x and y at this corner.
    vec2 jx = halfVp * (m[0].xy * c.w - c.xy * m[0].w) / (c.w * c.w);
    vec2 jy = halfVp * (m[1].xy * c.w - c.xy * m[1].w) / (c.w * c.w);
    // On screen, moving outward along em x and along em y (the box's edge tangents).
    vec2 tx = jx * layoutPerEm.x * outwardEm.x;
    vec2 ty = jy * layoutPerEm.y * outwardEm.y;
    if (dot(tx, tx) < 1e-12 || dot(ty, ty) < 1e-12) return;
    // Edge A runs along em x; its outward normal is perpendicular to tx, on ty's side. Likewise B.
    vec2 nA = normalize(vec2(-tx.y, tx.x));
    if (dot(nA, ty) < 0.0) nA = -nA;
    vec2 nB = normalize(vec2(-ty.y, ty.x));
    if (dot(nB, tx) < 0.0) nB = -nB;
    float hA = 0.5 * (abs(nA.x) + abs(nA.y)), hB = 0.5 * (abs(nB.x) + abs(nB.y));
    // The corner d where both offset edges meet: nA·d = hA, nB·d = hB.
    float det = nA.x * nB.y - nA.y * nB.x;
    if (abs(det) < 1e-3) return;  // the plane is seen edge-on
    vec2 d = vec2(hA * nB.y - hB * nA.y, hB * nA.x - hA * nB.x) / det;
    float len = length(d);
    if (len > 4.0) d *= 4.0 / len;  // grazing views: no more than 4 px
    // Back onto the plane z = 0: (layout x, y, 1) → (clip x, clip y, clip w) is the homography H.
    mat3 H = mat3(vec3(m[0].x, m[0].y, m[0].w), vec3(m[1].x, m[1].y, m[1].w), vec3(m[3].x, m[3].y, m[3].w));
    if (abs(determinant(H)) < 1e-30) return;
    vec3 v = inverse(H) * vec3((screen + d) / halfVp, 1.0);
    if (v.z <= 0.0) return;  // v.z = 1/w of the new corner: it must stay in front of the eye
    vec2 moved = v.xy / v.z;
    em += (moved - pos) / layoutPerEm;
    pos = moved;
}
