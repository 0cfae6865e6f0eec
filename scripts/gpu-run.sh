#!/usr/bin/env bash
# Runs on the NVIDIA device machine: every font, method and size in one call, JSON into OUT.
# Usage: scripts/gpu-run.sh OUT_DIR [PARTS] [quick]   (after `. .gpu-bundle/env.sh`, see README)
#   PARTS: comma-separated, any of bench,auto,quality,stability (default bench,auto,quality)
#   bench:     every method, Slug in each AA mode, default bands
#   auto:      Slug (avg, wa) with slug.hbands=auto, slug.vbands=auto, beside its own atlas baseline
#   quality:   the RMSE protocol on the NVIDIA GPU, every method (SDF at 64 and 128), each font
#   stability: the stability suite on the NVIDIA GPU, each font
set -uo pipefail
GS_DEFAULT_PARTS=bench,auto,quality
. "$(dirname "$0")/gpu-common.sh"
for f in $fonts; do
  base=${f%.ttf}
  has bench && step "bench-$base" 170 glyphscope-bench bench --font fonts/$f --methods all \
    --set slug.aa=avg,ss,wa $timing --json "$out/bench-$base.json"
  has auto && step "bench-auto-$base" 90 glyphscope-bench bench --font fonts/$f --methods slug \
    --set slug.aa=avg,wa --set slug.hbands=auto --set slug.vbands=auto $timing --json "$out/bench-auto-$base.json"
done
for f in $fonts; do
  base=${f%.ttf}
  has quality && step "quality-$base" 120 glyphscope-bench quality --font fonts/$f --methods all \
    --set slug.aa=avg,ss,wa --set sdf.res=64,128 --json "$out/quality-$base.json"
done
for f in $fonts; do
  base=${f%.ttf}
  has stability && step "stability-$base" 90 glyphscope-bench stability --font fonts/$f --methods all \
    --set slug.aa=avg,ss,wa --json "$out/stability-$base.json"
done
pack
exit 0
