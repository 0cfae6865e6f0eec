// Pre-rasterized glyphs (thesis 1.4.1): the coverage bitmap, bilinearly filtered.
in vec2 vUv;  // normalised atlas coordinates
uniform sampler2D uAtlas;
#include "output.glsl"

void main() { writeCoverage(texture(uAtlas, vUv).r); }
