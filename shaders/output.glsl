// Shared fragment output: premultiplied text colour × coverage, blended ONE, ONE_MINUS_SRC_ALPHA.
uniform vec4 uColor;
out vec4 fragColor;

void writeCoverage(float coverage) {
    float a = uColor.a * clamp(coverage, 0.0, 1.0);
    fragColor = vec4(uColor.rgb * a, a);
}
