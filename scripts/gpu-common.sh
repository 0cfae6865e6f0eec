# Sourced by the scripts/gpu-*.sh runs: OUT and PARTS from the arguments ($1, $2 with the run's
# default parts in GS_DEFAULT_PARTS, $3 full|quick), the timing options, `has PART`, the GPU's
# name and clocks into OUT/gpu.txt, the three fonts, and `step NAME LIMIT COMMAND...` (the command
# under timeout, its stderr in OUT/NAME.log, its exit code and seconds in OUT/status.txt).
# Optional: DEADLINE=S ends the run S seconds after it started (each step's limit is cut to what
# is left; a step with under 15 s left is skipped and says so), and ARCHIVE=FILE.tgz packs OUT
# into FILE after every step, so whatever ran comes back even when the call is cut off.
out=${1:?output folder}; parts=${2:-$GS_DEFAULT_PARTS}; mode=${3:-full}
mkdir -p "$out"
frames=200; warmup=20; repeats=3; budget=1.5
[ "$mode" = quick ] && frames=30 && warmup=5 && repeats=1
timing="--frames $frames --warmup $warmup --repeats $repeats --budget $budget"
has() { [[ ",$parts," == *",$1,"* ]]; }
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1 || true
fonts="OpenSans-Regular.ttf Blankenburg_UNZ1A.ttf EBGaramond-Initials.ttf"
gs_started=$SECONDS
step() {  # name, limit in s, command...
  local name=$1 limit=$2; shift 2
  if [ -n "${DEADLINE:-}" ]; then
    local left=$((DEADLINE - (SECONDS - gs_started)))
    if [ "$left" -lt 15 ]; then echo "$name skipped (deadline)" >> "$out/status.txt"; pack; return; fi
    [ "$limit" -gt "$left" ] && limit=$left
  fi
  local t0=$SECONDS
  timeout "$limit" "$@" 2> "$out/$name.log"
  echo "$name rc=$? $((SECONDS - t0))s" >> "$out/status.txt"
  pack
}
pack() { [ -z "${ARCHIVE:-}" ] || tar czf "$ARCHIVE" -C "$(dirname "$out")" "$(basename "$out")" 2>/dev/null; }
