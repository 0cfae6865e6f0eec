#!/usr/bin/env bash
# Runs on the NVIDIA device machine: every font, method and size in one call, JSON into OUT.
# Usage: scripts/gpu-run.sh OUT_DIR [PARTS] [quick]   (after `. .gpu-bundle/env.sh`, see README)
#   PARTS: comma-separated, any of bench,auto,quality,stability (default bench,auto,quality)
#   bench:     every method, Slug in each AA mode, default bands
#   auto:      Slug (avg, wa) with slug.hbands=auto, slug.vbands=auto, beside its own atlas baseline
#   quality:   the RMSE protocol on the NVIDIA GPU, every method (SDF at 64 and 128), each font
#   stability: the stability suite on the NVIDIA GPU, each font
set -uo pipefail
out=${1:?output folder}; parts=${2:-bench,auto,quality}; mode=${3:-full}
mkdir -p "$out"
frames=200; warmup=20; repeats=3; budget=1.5
[ "$mode" = quick ] && frames=30 && warmup=5 && repeats=1
timing="--frames $frames --warmup $warmup --repeats $repeats --budget $budget"
has() { [[ ",$parts," == *",$1,"* ]]; }
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1 || true
fonts="OpenSans-Regular.ttf Blankenburg_UNZ1A.ttf EBGaramond-Initials.ttf"
step() {  # name, limit in s, command...
  local name=$1 limit=$2; shift 2
  local t0=$SECONDS
  timeout "$limit" "$@" 2> "$out/$name.log"
  echo "$name rc=$? $((SECONDS - t0))s" >> "$out/status.txt"
}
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
exit 0
