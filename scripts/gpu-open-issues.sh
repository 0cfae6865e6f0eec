#!/usr/bin/env bash
# Runs on the NVIDIA device machine: the GPU figures the open issues still lack, highest value
# first, for a call that may be short. Bench steps put the atlas in every run (the ratios' baseline).
#   1. issue 18: atlas, sdf, msdf, mtsdf at their defaults on Open Sans and Blankenburg (≤ 2.0× atlas)
#   2. issue 15: Slug wa beside exact on the three fonts; hybrid-error with hybrid.slug_aa=wa,exact
#   3. quality of the same on this GPU (mtsdf, msdf; Slug 32-bit wa, exact)
#   4. mtsdf's filtering paths (8 / 16 bits × gather / hardware, and footprint from 0 / 1.5 / 3),
#      time and quality; mtsdf under motion; the cubic tolerance's cost on Linux Libertine
#      (5e-4, 1e-4, 5e-5)
# Usage (after `. .gpu-bundle/env.sh`, see README):
#   DEADLINE=400 ARCHIVE=$OUT/results.tgz scripts/gpu-open-issues.sh $OUT/r [PARTS] [quick]
#   PARTS: any of fields,exact,quality,paths,motion,tolerance (default all, in that order)
set -uo pipefail
GS_DEFAULT_PARTS=fields,exact,quality,paths,motion,tolerance
. "$(dirname "$0")/gpu-common.sh"
frames=80; warmup=10; budget=0.6
[ "$mode" = quick ] && frames=30 && warmup=5
timing="--frames $frames --warmup $warmup --repeats $repeats --budget $budget"
B=glyphscope-bench
two="OpenSans-Regular Blankenburg_UNZ1A"
if has fields; then
  for f in $two; do
    step "bench-fields-$f" 90 $B bench --font fonts/$f.ttf --methods atlas,sdf,msdf,mtsdf $timing --json "$out/bench-fields-$f.json"
  done
fi
if has exact; then
  for f in $fonts; do
    step "bench-slug-${f%.ttf}" 70 $B bench --font fonts/$f --methods atlas,slug --set slug.aa=wa,exact $timing \
      --json "$out/bench-slug-${f%.ttf}.json"
  done
  for f in $two; do
    step "bench-hybrid-error-$f" 90 $B bench --font fonts/$f.ttf --methods atlas,hybrid-error --set hybrid.slug_aa=wa,exact \
      $timing --json "$out/bench-hybrid-error-$f.json"
  done
fi
if has quality; then
  for f in $two; do
    step "quality-fields-$f" 60 $B quality --font fonts/$f.ttf --methods sdf,msdf,mtsdf --json "$out/quality-fields-$f.json"
  done
  step quality-slug-OpenSans-Regular 60 $B quality --font fonts/OpenSans-Regular.ttf --methods slug \
    --set slug.aa=wa,exact --set slug.precision=32 --json "$out/quality-slug-OpenSans-Regular.json"
fi
if has paths; then
  paths=(--set mtsdf.bits=8,16 --set mtsdf.filter=gather,hardware)
  step bench-paths-OpenSans-Regular 120 $B bench --font fonts/OpenSans-Regular.ttf --methods atlas,mtsdf \
    "${paths[@]}" $timing --json "$out/bench-paths-OpenSans-Regular.json"
  step quality-paths-OpenSans-Regular 60 $B quality --font fonts/OpenSans-Regular.ttf --methods mtsdf \
    "${paths[@]}" --json "$out/quality-paths-OpenSans-Regular.json"
  step bench-footprint-OpenSans-Regular 90 $B bench --font fonts/OpenSans-Regular.ttf --methods atlas,mtsdf \
    --set mtsdf.footprint_from=0,1.5,3 $timing --json "$out/bench-footprint-OpenSans-Regular.json"
fi
if has motion; then
  for f in $two; do
    step "stability-$f" 90 $B stability --font fonts/$f.ttf --methods sdf,msdf,mtsdf --json "$out/stability-$f.json"
  done
fi
if has tolerance; then
  for tol in 0.0005 0.0001 0.00005; do
    step "bench-tolerance-$tol" 90 $B bench --font fonts/LinLibertine_R.otf --methods atlas,slug --set slug.aa=wa,exact \
      --set font.cubic_tolerance_em=$tol $timing --json "$out/bench-tolerance-$tol.json"
  done
fi
pack
exit 0
