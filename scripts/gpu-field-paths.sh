#!/usr/bin/env bash
# Runs on the NVIDIA device machine (after `. .gpu-bundle/env.sh`, see README): the distance-field
# methods' filtering paths in one call, time and quality of the same configurations, JSON into OUT.
# Usage: scripts/gpu-field-paths.sh OUT_DIR [PARTS] [quick]
#   PARTS: comma-separated, any of bench,quality,stability (default all, in that order)
#   bench:     atlas, sdf (8 / 16 bits), msdf (8 / 16 bits × gather / hardware filter) and mtsdf
#              (8 / 16 bits × gather / hardware × footprint filter from 0 (never) / 1.5 / 3 texels a
#              pixel) on Open Sans and Blankenburg at 12–192 px, each call with its own atlas; the
#              same methods at their defaults with GS_FIELD_QUADS=box and =field (speed only); EB
#              Garamond Initials: sdf 64 / 128, msdf, mtsdf 64 / 128, hybrid-error
#   quality:   the RMSE protocol of every bench configuration, and of mtsdf with GS_FIELD_QUADS=field
#   stability: the stability suite of sdf, msdf, mtsdf and mtsdf without the footprint filter
# Typical: a few minutes in all on the H100; each step has its own time limit (status.txt).
set -uo pipefail
GS_DEFAULT_PARTS=bench,quality,stability
. "$(dirname "$0")/gpu-common.sh"
fonts="OpenSans-Regular Blankenburg_UNZ1A"
paths=(--set sdf.bits=8,16 --set msdf.bits=8,16 --set msdf.filter=gather,hardware
       --set mtsdf.bits=8,16 --set mtsdf.filter=gather,hardware --set mtsdf.footprint_from=0,1.5,3)
initials=(--font fonts/EBGaramond-Initials.ttf --set sdf.res=64,128 --set mtsdf.res=64,128 --set mtsdf.footprint_from=0,3)
if has bench; then
  for f in $fonts; do
    step "bench-$f" 150 glyphscope-bench bench --font fonts/$f.ttf --methods atlas,sdf,msdf,mtsdf \
      "${paths[@]}" $timing --json "$out/bench-$f.json"
    for q in box field; do
      GS_FIELD_QUADS=$q step "bench-quads-$q-$f" 60 glyphscope-bench bench --font fonts/$f.ttf \
        --methods atlas,sdf,msdf,mtsdf --set mtsdf.footprint_from=0,3 $timing --json "$out/bench-quads-$q-$f.json"
    done
  done
  step "bench-EBGaramond-Initials" 60 glyphscope-bench bench "${initials[@]}" --methods atlas,sdf,msdf,mtsdf,hybrid-error \
    $timing --json "$out/bench-EBGaramond-Initials.json"
fi
if has quality; then
  for f in $fonts; do
    step "quality-$f" 120 glyphscope-bench quality --font fonts/$f.ttf --methods sdf,msdf,mtsdf \
      "${paths[@]}" --json "$out/quality-$f.json"
    GS_FIELD_QUADS=field step "quality-quads-field-$f" 30 glyphscope-bench quality --font fonts/$f.ttf \
      --methods mtsdf --json "$out/quality-quads-field-$f.json"
  done
  step "quality-EBGaramond-Initials" 90 glyphscope-bench quality "${initials[@]}" --methods sdf,msdf,mtsdf,hybrid-error \
    --json "$out/quality-EBGaramond-Initials.json"
fi
if has stability; then
  for f in $fonts; do
    step "stability-$f" 90 glyphscope-bench stability --font fonts/$f.ttf --methods sdf,msdf,mtsdf \
      --set mtsdf.footprint_from=0,3 --json "$out/stability-$f.json"
  done
fi
pack
exit 0
