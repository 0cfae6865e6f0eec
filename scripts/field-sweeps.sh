#!/usr/bin/env bash
# The sweeps that chose mtsdf's defaults (RESULTS.md, issue 18), each parameter around the
# defaults, on Open Sans and Blankenburg: quality at 12–192 px, and for the blend and the
# footprint filter also the scale sweep and the motion tests of the stability suite.
# Runs anywhere glyphscope-bench is on PATH (llvmpipe here; quality there agrees with the H100's).
# Usage: scripts/field-sweeps.sh OUT_DIR   then  glyphscope table OUT_DIR/*.json --tables rmse,stability
set -uo pipefail
out=${1:?output folder}
mkdir -p "$out"
run() {  # name, command...
  local name=$1; shift
  local t0=$SECONDS
  timeout 600 "$@" 2> "$out/$name.log"
  echo "$name rc=$? $((SECONDS - t0))s" >> "$out/status.txt"
}
for f in OpenSans-Regular Blankenburg_UNZ1A; do
  q="glyphscope-bench quality --font fonts/$f.ttf --methods mtsdf"
  run "res-spread-$f" $q --set mtsdf.res=48,64,80,96,128 --set mtsdf.spread=3,4,6,8 --json "$out/res-spread-$f.json"
  run "blend-$f" $q --set mtsdf.blend_from=0,0.25,0.5,1 --set mtsdf.blend_width=0,1,1.5,2 --json "$out/blend-$f.json"
  run "step-$f" $q --set mtsdf.step=linear,smooth,box --set mtsdf.footprint_from=0 --json "$out/step-$f.json"
  run "footprint-$f" $q --set mtsdf.footprint_from=0,1,1.5,2,3,4 --json "$out/footprint-$f.json"
  run "blend-scale-$f" glyphscope-bench stability --font fonts/$f.ttf --methods mtsdf --tests scale \
    --set mtsdf.blend_from=0,0.25,0.5,1 --set mtsdf.blend_width=1,1.5,2 --json "$out/blend-scale-$f.json"
  run "footprint-motion-$f" glyphscope-bench stability --font fonts/$f.ttf --methods sdf,msdf,mtsdf \
    --tests shimmer,rotation,tilt --set mtsdf.footprint_from=0,1.5,3 --set mtsdf.spread=4,6 \
    --json "$out/footprint-motion-$f.json"
done
exit 0
