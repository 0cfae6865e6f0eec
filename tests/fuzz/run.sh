#!/usr/bin/env bash
# Runs the libFuzzer target gs_fuzz_font for SECONDS (default 60) on one core:
#   tests/fuzz/run.sh [SECONDS] [BUILD_DIR]   (BUILD_DIR default build-fuzz, configured with
#   CXX=clang++ cmake -DGLYPHSCOPE_FUZZ=ON). The growing corpus is BUILD_DIR/fuzz-corpus, seeded
#   from fonts/, tests/bad_input/ and tests/fuzz/seeds/; a crash leaves BUILD_DIR/fuzz-artifacts/
#   crash-* (replay: BUILD_DIR/tests/fuzz/gs_fuzz_font FILE) and makes this script fail.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=${2:-build-fuzz}
corpus=$build/fuzz-corpus
mkdir -p "$corpus" "$build/fuzz-artifacts"
if [ -z "$(ls -A "$corpus")" ]; then
    cp fonts/*.ttf fonts/*.otf tests/bad_input/*.ttf tests/bad_input/*.bdf tests/fuzz/seeds/* "$corpus"/
fi
# -max_len: the largest seed font (LinLibertine_R.otf, 505 KB); -timeout: one input's limit.
ASAN_OPTIONS=halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$build/tests/fuzz/gs_fuzz_font" -max_total_time="$seconds" -max_len=600000 -timeout=20 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/" "$corpus"
