#!/usr/bin/env bash
# Runs on the NVIDIA device machine: the GPU figures the open issues still lack, highest value
# first, for a call that may be short. Bench steps put the atlas in every run (the ratios' baseline).
#   fields:    every method at its defaults on the three fonts (issue 18's ≤ 2.0× the atlas, and
#              the chart's time axis)
#   exact:     issue 15: Slug wa beside exact, and hybrid-error with hybrid.slug_aa=wa,exact, on
#              the three fonts; exact without its straight and monotone shortcuts on Open Sans
#   quality:   the RMSE protocol of the same configurations on this GPU (the chart's error axis)
#   paths:     mtsdf's filtering paths (8 / 16 bits × gather / hardware), time and quality;
#              the footprint filter from 0 / 1.5 / 3 texels a pixel; the box against the linear
#              step without the footprint filter (the box step's own cost); the initials at 128
#   motion:    the stability suite of every method on the three fonts (the chart's right panel)
#   tolerance: the cubic tolerance's cost on Linux Libertine (5e-4, 1e-4, 5e-5)
# Usage (after `. .gpu-bundle/env.sh`, see README):
#   DEADLINE=400 ARCHIVE=$OUT/results.tgz scripts/gpu-open-issues.sh $OUT/r [PARTS] [quick]
#   PARTS: any of fields,exact,quality,paths,motion,tolerance (default all, in that order)
# Each step has its own time limit; the H100 took 1–70 s a step on 2026-12-13 (status.txt).
set -uo pipefail
GS_DEFAULT_PARTS=fields,exact,quality,paths,motion,tolerance
. "$(dirname "$0")/gpu-common.sh"
[ "$mode" = quick ] || { frames=80; warmup=10; }  # fewer frames than gpu-common.sh's full run; quick as there
budget=0.6
timing="--frames $frames --warmup $warmup --repeats $repeats --budget $budget"
B=glyphscope-bench
slug=(--set slug.aa=wa,exact --set slug.precision=16,32)
hybrid=(--set hybrid.slug_aa=wa,exact)
paths=(--set mtsdf.bits=8,16 --set mtsdf.filter=gather,hardware)
initials=(--font fonts/EBGaramond-Initials.ttf --methods atlas,sdf,mtsdf --set sdf.res=128 --set mtsdf.res=128)
if has fields; then
  for f in $fonts; do
    step "bench-${f%.ttf}" 90 $B bench --font fonts/$f --methods all $timing --json "$out/bench-${f%.ttf}.json"
  done
fi
if has exact; then
  for f in $fonts; do
    step "bench-slug-${f%.ttf}" 70 $B bench --font fonts/$f --methods atlas,slug "${slug[@]}" $timing --json "$out/bench-slug-${f%.ttf}.json"
    step "bench-hybrid-error-${f%.ttf}" 90 $B bench --font fonts/$f --methods atlas,hybrid-error "${hybrid[@]}" $timing \
      --json "$out/bench-hybrid-error-${f%.ttf}.json"
  done
  GS_SLUG_DEFINES=SLUG_EXACT_GENERAL_ONLY step bench-slug-general-only-OpenSans-Regular 60 $B bench \
    --font fonts/OpenSans-Regular.ttf --methods atlas,slug "${slug[@]}" $timing --json "$out/bench-slug-general-only-OpenSans-Regular.json"
fi
if has quality; then
  for f in $fonts; do
    step "quality-${f%.ttf}" 60 $B quality --font fonts/$f --methods all --json "$out/quality-${f%.ttf}.json"
    step "quality-slug-${f%.ttf}" 60 $B quality --font fonts/$f --methods slug "${slug[@]}" \
      --json "$out/quality-slug-${f%.ttf}.json"
    step "quality-hybrid-error-${f%.ttf}" 60 $B quality --font fonts/$f --methods hybrid-error "${hybrid[@]}" \
      --json "$out/quality-hybrid-error-${f%.ttf}.json"
  done
fi
if has paths; then
  step bench-paths-OpenSans-Regular 120 $B bench --font fonts/OpenSans-Regular.ttf --methods atlas,mtsdf "${paths[@]}" $timing \
    --json "$out/bench-paths-OpenSans-Regular.json"
  step quality-paths-OpenSans-Regular 60 $B quality --font fonts/OpenSans-Regular.ttf --methods mtsdf "${paths[@]}" \
    --json "$out/quality-paths-OpenSans-Regular.json"
  step bench-footprint-OpenSans-Regular 90 $B bench --font fonts/OpenSans-Regular.ttf --methods atlas,mtsdf \
    --set mtsdf.footprint_from=0,1.5,3 $timing --json "$out/bench-footprint-OpenSans-Regular.json"
  step bench-step-OpenSans-Regular 60 $B bench --font fonts/OpenSans-Regular.ttf --methods atlas,mtsdf \
    --set mtsdf.step=box,linear --set mtsdf.footprint_from=0 $timing --json "$out/bench-step-OpenSans-Regular.json"
  step bench-initials-128 90 $B bench "${initials[@]}" $timing --json "$out/bench-initials-128.json"
  step quality-initials-128 60 $B quality "${initials[@]}" --json "$out/quality-initials-128.json"
fi
if has motion; then
  for f in $fonts; do
    step "stability-${f%.ttf}" 90 $B stability --font fonts/$f --methods all --json "$out/stability-${f%.ttf}.json"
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
