#!/usr/bin/env bash
# Runs on the NVIDIA device machine: what the cubic tolerance costs and buys on a CFF font
# (issue 15). Linux Libertine's cubics become more quadratics as font.cubic_tolerance_em shrinks
# (RESULTS.md, "Cubic tolerance"): GPU time of the atlas, Slug (avg, wa, exact) and two hybrids,
# and quality of Slug and hybrid-error, at the old default 0.001, the default 0.0005, and 0.0001
# and 0.00005 (what the rule chooses for slug.aa=exact at 16 and 32 bits).
# A run loads its font once, so one tolerance per run.
# Usage: scripts/gpu-cubic-tolerance.sh OUT_DIR [PARTS] [quick]   (after `. .gpu-bundle/env.sh`, see README)
#   PARTS: comma-separated, any of bench,quality (default both)
set -uo pipefail
GS_DEFAULT_PARTS=bench,quality
. "$(dirname "$0")/gpu-common.sh"
font=fonts/LinLibertine_R.otf
for tol in 0.001 0.0005 0.0001 0.00005; do
  has bench && step "bench-$tol" 300 glyphscope-bench bench --font $font \
    --methods atlas,slug,hybrid-combined,hybrid-error --set slug.aa=avg,wa,exact \
    --set font.cubic_tolerance_em=$tol $timing --json "$out/bench-$tol.json"
  has quality && step "quality-$tol" 300 glyphscope-bench quality --font $font --methods slug,hybrid-error \
    --set slug.aa=avg,wa,exact --sizes 12,24,48,96,192,1024 --set font.cubic_tolerance_em=$tol \
    --json "$out/quality-$tol.json"
done
pack
