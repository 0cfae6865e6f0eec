#!/usr/bin/env bash
# Runs on the NVIDIA device machine after scripts/gpu-run.sh: Slug (avg) with shader variants that
# change only speed (SLUG_HEADERS: the cell and both band headers fetched apart) or measure the
# quads alone (SLUG_FLOOR: no curve work, wrong coverage), and the auto band count with a larger
# entry budget; SLUG_PLAIN (the thesis's walk) against the shipped shader; and combined shading
# and hybrid-error drawn as one quad per glyph (GS_HYBRID_SELECTOR_TILES=0), by the shipped rule
# and as selector tiles at every size (=1; core/gl/hybrid_renderer.cpp). Each run has its own atlas baseline. See shaders/slug_common.glsl.
# Usage: scripts/gpu-slug-variants.sh OUT_DIR [PARTS]   (after `. .gpu-bundle/env.sh`)
#   PARTS: comma-separated, any of variants (HEADERS, FLOOR), plain, budget, tiles (default all).
#   plain runs the shipped shader (SHIPPED) and SLUG_PLAIN back to back on three fonts.
set -uo pipefail
out=${1:?output folder}; parts=${2:-variants,plain,budget,tiles}
has() { [[ ",$parts," == *",$1,"* ]]; }
mkdir -p "$out"
timing="--frames 40 --warmup 10 --repeats 1 --budget 0.6"
slugRun() {  # font, define ("" for the shipped shader), name
  GS_SLUG_DEFINES=$2 timeout 40 glyphscope-bench bench --font fonts/$1.ttf --methods slug --set slug.aa=avg,wa \
    $timing --json "$out/$1-$3.json" 2> "$out/$1-$3.log"
  echo "$1 $3 rc=$?" >> "$out/status.txt"
}
if has variants; then
  for f in OpenSans-Regular EBGaramond-Initials; do
    for v in SLUG_HEADERS SLUG_FLOOR; do slugRun $f $v $v; done
  done
fi
if has plain; then
  for f in OpenSans-Regular Blankenburg_UNZ1A EBGaramond-Initials; do
    slugRun $f "" SHIPPED
    slugRun $f SLUG_PLAIN SLUG_PLAIN
  done
fi
has budget && GS_SLUG_AUTO_BUDGET=16 timeout 40 glyphscope-bench bench --font fonts/EBGaramond-Initials.ttf --methods slug \
  --set slug.hbands=auto --set slug.vbands=auto $timing --json "$out/EBGaramond-Initials-auto-budget-16.json" \
  2> "$out/EBGaramond-Initials-auto-budget-16.log"
has budget && echo "auto budget 16 rc=$?" >> "$out/status.txt"
has tiles && for f in OpenSans-Regular Blankenburg_UNZ1A; do
  for tiles in 0 default 1; do  # one quad per glyph, the shipped rule, tiles at every size
    GS_HYBRID_SELECTOR_TILES=${tiles#default} timeout 60 glyphscope-bench bench --font fonts/$f.ttf \
      --methods slug,hybrid-combined,hybrid-error --set slug.aa=wa $timing --json "$out/$f-selector-tiles-$tiles.json" \
      2> "$out/$f-selector-tiles-$tiles.log"
    echo "$f selector tiles $tiles rc=$?" >> "$out/status.txt"
  done
done
