#!/usr/bin/env bash
# Runs on the NVIDIA device machine: every font, method and size in one call, JSON into OUT.
# Usage: scripts/gpu-run.sh OUT_DIR [quick]   (after `. .gpu-bundle/env.sh`, see README)
set -uo pipefail
out=${1:?output folder}; mode=${2:-full}
mkdir -p "$out"
frames=200; warmup=20; repeats=3; budget=1.5
[ "$mode" = quick ] && frames=30 && warmup=5 && repeats=1
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1 || true
for f in OpenSans-Regular.ttf Blankenburg_UNZ1A.ttf EBGaramond-Initials.ttf; do
  base=${f%.ttf}
  timeout 170 glyphscope-bench bench --font fonts/$f --methods all --set slug.aa=avg,ss,wa \
    --frames $frames --warmup $warmup --repeats $repeats --budget $budget \
    --json "$out/bench-$base.json" 2> "$out/bench-$base.log"
  echo "bench $f rc=$?" >> "$out/status.txt"
done
# Quality on the NVIDIA GPU for the thesis's own font, to set beside the llvmpipe run.
timeout 90 glyphscope-bench quality --font fonts/OpenSans-Regular.ttf --methods all --set slug.aa=avg,ss,wa \
  --json "$out/quality-OpenSans-Regular.json" 2> "$out/quality-OpenSans-Regular.log"
echo "quality OpenSans rc=$?" >> "$out/status.txt"
