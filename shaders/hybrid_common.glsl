// Shared by the hybrids' fragment shaders: the output, or with HYBRID_REGIONS the region view
// (thesis figs. 5.1, 5.2, 5.4): Slug pixels blue, SDF pixels red, darker with coverage; opaque,
// so core/gl/hybrid_renderer's countHybridRegions can read the classes back exactly.
in vec2 vUv;          // field atlas texels
in vec2 vEm;          // em
flat in vec4 vGlyph;  // Slug band start, bands
flat in vec4 vBand;   // Slug band transform

void writeHybrid(float coverage, bool slug) {
#ifdef HYBRID_REGIONS
    // Tint 200/255 where nothing is covered, down to 0 at full coverage; the other channel 255.
    float g = (200.0 / 255.0) * (1.0 - clamp(coverage, 0.0, 1.0));
    fragColor = slug ? vec4(g, g, 1.0, 1.0) : vec4(1.0, g, g, 1.0);
    // Overlapping quads of neighbouring glyphs: the more covered pixel wins the depth test.
    gl_FragDepth = 0.9 - 0.8 * clamp(coverage, 0.0, 1.0);
#else
    writeCoverage(coverage);
#endif
}
