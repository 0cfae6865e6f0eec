// The hybrids' vertex shader (thesis 5): one layout for SDF quads, Slug triangles and tiles.
layout(location = 0) in vec2 aPos;    // layout px, y down
layout(location = 1) in vec2 aUv;     // field atlas texels
layout(location = 2) in vec2 aEm;     // em, y up
layout(location = 3) in vec4 aGlyph;  // Slug band start, horizontal bands, vertical bands, 0
layout(location = 4) in vec4 aBand;   // Slug band transform

uniform mat4 uTransform;

out vec2 vUv;
out vec2 vEm;
flat out vec4 vGlyph;
flat out vec4 vBand;

void main() {
    vUv = aUv;
    vEm = aEm;
    vGlyph = aGlyph;
    vBand = aBand;
    gl_Position = uTransform * vec4(aPos, 0.0, 1.0);
}
