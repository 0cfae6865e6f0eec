// Single-channel SDF (thesis 3.3): decode the bilinearly filtered distance, step over a pixel.
in vec2 vUv;  // atlas texels
uniform sampler2D uField;
#include "field_common.glsl"
#include "output.glsl"

void main() {
    float d = decodeTexels(texture(uField, vUv / uAtlasSize).r);
    writeCoverage(stepCoverage(d / texelsPerPixel(vUv)));
}
