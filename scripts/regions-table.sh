#!/usr/bin/env bash
# The share of glyph pixels each hybrid draws with Slug (issue 5), from `glyphscope render
# --overlay regions`, as a Markdown table: three fonts, four hybrids, 48/96/192 px; each cell is
# the share of the pixels with ink, then (in brackets) of all pixels the glyph quads cover.
# Usage: scripts/regions-table.sh [glyphscope binary]   (run from the repository root)
set -euo pipefail
# hybrid-error draws selector tiles from 96 px (their SDF-only tiles cover the whole field box,
# so the bracket's denominator grows while the pixels with ink stay the same): one quad per
# glyph here, so that the brackets compare the rules, not the draw paths.
export GS_HYBRID_SELECTOR_TILES=${GS_HYBRID_SELECTOR_TILES:-0}
G=${1:-./build/glyphscope}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
declare -A text=([OpenSans-Regular]="Hamburgefonstiv 0123" [Blankenburg_UNZ1A]="Hamburgefonstiv 0123" [EBGaramond-Initials]="ADFGLNOQTVX")
echo "| font | method | 48 px | 96 px | 192 px |"
echo "|---|---|---:|---:|---:|"
for f in OpenSans-Regular Blankenburg_UNZ1A EBGaramond-Initials; do
  for m in hybrid-stencil hybrid-tiles hybrid-combined hybrid-error; do
    row="| $f | $m |"
    for s in 48 96 192; do
      err=$("$G" render --font "fonts/$f.ttf" --method "$m" --size "$s" --text "${text[$f]}" --overlay regions \
            --out "$out/r.png" 2>&1 >/dev/null)
      # "regions: Slug a% / SDF b% of the N pixels drawn; of the M with ink, Slug c% (...)"
      ink=$(sed -n 's/.*with ink, Slug \([0-9.]*\)%.*/\1/p' <<< "$err")
      drawn=$(sed -n 's/.*regions: Slug \([0-9.]*\)% .*/\1/p' <<< "$err")
      row="$row ${ink:-?}% (${drawn:-?}%) |"
    done
    echo "$row"
  done
done
