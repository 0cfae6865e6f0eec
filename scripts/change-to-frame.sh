#!/usr/bin/env bash
# The inspector's time from a parameter change to the first frame that draws it (the stats
# panel's "change to frame ms", the screenshot JSON's change_ms), with the build cache
# (docs/architecture.md, "Data flow") and without it (GS_BUILD_CACHE=0, every stage rebuilt as
# before the cache): hybrid-combined on the benchmark paragraph, Open Sans, 24 px, hybrid.theta_max
# moved through new values (new regions over the same SDFs) and then back to earlier ones.
# Prints one line per change and cache setting: the value, change_ms, and the stages built.
# Needs an X server (xvfb-run -a scripts/change-to-frame.sh). Usage, from the repository root:
#   scripts/change-to-frame.sh [glyphscope binary]
set -euo pipefail
G=${1:-./build/glyphscope}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
paragraph="Typography is the art and technique of arranging type to make written language legible, readable and \
appealing when displayed. The arrangement of type involves selecting typefaces, point sizes, line lengths, \
line spacing, and letter spacing, and adjusting the space between pairs of letters. Quick zephyrs blow, \
vexing daft Jim; THE FIVE BOXING WIZARDS JUMP QUICKLY. 0123456789 (x+y)*z = 42; \"quoted\" & [bracketed]!"
values=(120 130 140 150 160 170 120 140 160)
for cache in 1 0; do
  script="wait 2; idle; wait 2"
  for i in "${!values[@]}"; do
    script="$script; ctrlclick param.0.hybrid.theta_max; key ctrl+a; type ${values[$i]}; key enter; idle; wait 2; shot $out/c$cache-$i.png"
  done
  GS_BUILD_CACHE=$cache XDG_CONFIG_HOME="$out" timeout 600 "$G" --reset --no-save --window 1400x900 --panel-width 420 \
    --font fonts/OpenSans-Regular.ttf --method hybrid-combined --size 24 --text "$paragraph" \
    --ui-script "$script" --screenshot "$out/end-$cache.png" > "$out/log-$cache.txt" 2>&1 || { cat "$out/log-$cache.txt"; exit 1; }
  for i in "${!values[@]}"; do
    python3 - "$out/c$cache-$i.png.json" "$cache" "${values[$i]}" <<'EOF'
import json, sys
p = json.load(open(sys.argv[1]))["panes_status"][0]
built = ", ".join(f"{s['name']} {s['built']}/{s['built'] + s['reused']} {s['ms']:.1f} ms" for s in p["stages"])
print(f"cache={sys.argv[2]} theta_max={sys.argv[3]:>3} change_ms={p['change_ms']:.1f} glyphs={p['glyph_count']} | {built}")
EOF
  done
done
