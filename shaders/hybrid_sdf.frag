// The SDF part of hybrid-stencil and hybrid-tiles: sdf.frag's coverage (thesis 3.3).
uniform sampler2D uField;
#include "field_common.glsl"
#include "output.glsl"
#include "hybrid_common.glsl"

void main() {
    float d = decodeTexels(texture(uField, vUv / uAtlasSize).r);
    writeHybrid(stepCoverage(d / texelsPerPixel(vUv)), false);
}
