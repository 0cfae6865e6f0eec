#!/usr/bin/env bash
# Runs on the NVIDIA device machine (after `. .gpu-bundle/env.sh`, see README): the distance-field
# methods' filtering paths in one call, time and quality of the same configurations, JSON into OUT.
# Usage: scripts/gpu-field-paths.sh OUT_DIR [PARTS]
#   PARTS: comma-separated, any of bench,quads,quality,stability,initials (default all)
#   bench:     atlas, sdf (8 / 16 bits), msdf (8 / 16 bits × gather / hardware filter) and mtsdf
#              (8 / 16 bits × gather / hardware × footprint filter from 0 (never) / 1.5 / 3 texels a
#              pixel) on Open Sans and Blankenburg at 12–192 px, each call with its own atlas
#   quads:     the same methods at their defaults with GS_FIELD_QUADS=box and =field (speed only)
#   quality:   the RMSE protocol of every bench configuration, and of mtsdf with GS_FIELD_QUADS=field
#   stability: the stability suite of sdf, msdf, mtsdf and mtsdf without the footprint filter
#   initials:  EB Garamond Initials: sdf 64 / 128, msdf, mtsdf 64 / 128, hybrid-error (bench, quality)
set -uo pipefail
out=${1:?output folder}; parts=${2:-bench,quads,quality,stability,initials}
has() { [[ ",$parts," == *",$1,"* ]]; }
mkdir -p "$out"
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1 || true
timing="--frames 200 --warmup 20 --repeats 3 --budget 1.5"
paths=(--set sdf.bits=8,16 --set msdf.bits=8,16 --set msdf.filter=gather,hardware
       --set mtsdf.bits=8,16 --set mtsdf.filter=gather,hardware --set mtsdf.footprint_from=0,1.5,3)
step() {  # name, limit in s, command...
  local name=$1 limit=$2; shift 2
  local t0=$SECONDS
  timeout "$limit" "$@" 2> "$out/$name.log"
  echo "$name rc=$? $((SECONDS - t0))s" >> "$out/status.txt"
}
for f in OpenSans-Regular Blankenburg_UNZ1A; do
  has bench && step "bench-$f" 240 glyphscope-bench bench --font fonts/$f.ttf --methods atlas,sdf,msdf,mtsdf \
    "${paths[@]}" $timing --json "$out/bench-$f.json"
  if has quads; then
    for q in box field; do
      GS_FIELD_QUADS=$q step "bench-quads-$q-$f" 90 glyphscope-bench bench --font fonts/$f.ttf \
        --methods atlas,sdf,msdf,mtsdf --set mtsdf.footprint_from=0,3 $timing --json "$out/bench-quads-$q-$f.json"
    done
  fi
  has quality && step "quality-$f" 240 glyphscope-bench quality --font fonts/$f.ttf --methods sdf,msdf,mtsdf \
    "${paths[@]}" --json "$out/quality-$f.json"
  has quality && GS_FIELD_QUADS=field step "quality-quads-field-$f" 60 glyphscope-bench quality --font fonts/$f.ttf \
    --methods mtsdf --json "$out/quality-quads-field-$f.json"
  has stability && step "stability-$f" 180 glyphscope-bench stability --font fonts/$f.ttf --methods sdf,msdf,mtsdf \
    --set mtsdf.footprint_from=0,3 --json "$out/stability-$f.json"
done
if has initials; then
  f=EBGaramond-Initials
  step "bench-$f" 120 glyphscope-bench bench --font fonts/$f.ttf --methods atlas,sdf,msdf,mtsdf,hybrid-error \
    --set sdf.res=64,128 --set mtsdf.res=64,128 --set mtsdf.footprint_from=0,3 $timing --json "$out/bench-$f.json"
  step "quality-$f" 180 glyphscope-bench quality --font fonts/$f.ttf --methods sdf,msdf,mtsdf,hybrid-error \
    --set sdf.res=64,128 --set mtsdf.res=64,128 --set mtsdf.footprint_from=0,3 --json "$out/quality-$f.json"
fi
exit 0
