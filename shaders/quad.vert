// Shared vertex shader of the texture methods (atlas, SDF, MSDF): layout px → clip space.
layout(location = 0) in vec2 aPos;    // layout px, y down
layout(location = 1) in vec2 aUv;     // texture coordinate (method units)
layout(location = 2) in vec4 aExtra;  // per-glyph data

uniform mat4 uTransform;

out vec2 vUv;
flat out vec4 vExtra;

void main() {
    vUv = aUv;
    vExtra = aExtra;
    gl_Position = uTransform * vec4(aPos, 0.0, 1.0);
}
