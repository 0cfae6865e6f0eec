#!/usr/bin/env bash
# Runs on the NVIDIA device machine: Slug's exact-area AA (slug.aa=exact) timed beside Slug + WA in
# the same run, on the three fonts of scripts/gpu-run.sh at every size, and hybrid-error with
# hybrid.slug_aa=exact beside wa; the quality protocol of both pairs on the same GPU.
# Usage: scripts/gpu-exact.sh OUT_DIR [PARTS] [quick]   (after `. .gpu-bundle/env.sh`, see README)
#   PARTS: comma-separated, any of slug,hybrid,quality,precision,variants (default slug,hybrid,quality)
#   slug:      bench, Slug with slug.aa=wa,exact (one run, one atlas baseline per font)
#   hybrid:    bench, hybrid-error with hybrid.slug_aa=wa,exact
#   quality:   RMSE of both pairs (Slug at 16 and 32 bits)
#   precision: bench, Slug wa,exact × slug.precision=16,32 on Open Sans
#   variants:  bench, Slug wa,exact with GS_SLUG_DEFINES=SLUG_EXACT_GENERAL_ONLY (exact without its
#              line and monotone shortcuts; shaders/slug_exact.glsl), Open Sans and the initials
set -uo pipefail
GS_DEFAULT_PARTS=slug,hybrid,quality
. "$(dirname "$0")/gpu-common.sh"
for f in $fonts; do
  base=${f%.ttf}
  has slug && step "bench-slug-$base" 120 glyphscope-bench bench --font fonts/$f --methods slug \
    --set slug.aa=wa,exact $timing --json "$out/bench-slug-$base.json"
  has hybrid && step "bench-hybrid-error-$base" 180 glyphscope-bench bench --font fonts/$f --methods hybrid-error \
    --set hybrid.slug_aa=wa,exact $timing --json "$out/bench-hybrid-error-$base.json"
done
for f in $fonts; do
  base=${f%.ttf}
  has quality && step "quality-slug-$base" 120 glyphscope-bench quality --font fonts/$f --methods slug \
    --set slug.aa=wa,exact --set slug.precision=16,32 --json "$out/quality-slug-$base.json"
  has quality && step "quality-hybrid-error-$base" 240 glyphscope-bench quality --font fonts/$f --methods hybrid-error \
    --set hybrid.slug_aa=wa,exact --json "$out/quality-hybrid-error-$base.json"
done
has precision && step "bench-precision-OpenSans-Regular" 120 glyphscope-bench bench --font fonts/OpenSans-Regular.ttf \
  --methods slug --set slug.aa=wa,exact --set slug.precision=16,32 $timing --json "$out/bench-precision-OpenSans-Regular.json"
if has variants; then
  for f in OpenSans-Regular EBGaramond-Initials; do
    GS_SLUG_DEFINES=SLUG_EXACT_GENERAL_ONLY step "bench-general-only-$f" 120 glyphscope-bench bench --font fonts/$f.ttf \
      --methods slug --set slug.aa=wa,exact $timing --json "$out/bench-general-only-$f.json"
  done
fi
pack
exit 0
