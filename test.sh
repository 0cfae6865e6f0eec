#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages, configure, build) and runs every test.
set -euo pipefail
cd "$(dirname "$0")"
. ./scripts/setup-common.sh
gs_install_packages
# gs_tests brings what the tests run: glyphscope (and its image module), glyphscope-bench and the
# export loader; the CPU benchmarks (gs_cpu_bench) are not built here.
gs_build build gs_tests
cd build
# Inspector tests need an X server; xvfb-run gives one.
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure --timeout 900 -j"$(nproc)"
cd ..

# Sanitizers (issue 8): the suite again under AddressSanitizer + UndefinedBehaviorSanitizer, without
# the inspector (GLFW, ImGui, OpenImageIO). Tests that spawn the `glyphscope` binary need that build,
# so they are left out here (Cli, InspectorWindow, BadInputCli, ChartCommand, TableCommand);
# glyphscope-bench's tests stay in.
# Mesa's driver is preloaded so it stays mapped until LeakSanitizer runs: once eglTerminate has
# unloaded it, the blocks its globals still point to read as leaks from "<unknown module>" that no
# suppression can name (tests/sanitizer/lsan.supp has the leaks that remain, each with its reason).
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DGLYPHSCOPE_SANITIZE=ON -DGLYPHSCOPE_INSPECTOR=OFF
cmake --build build-asan --target gs_tests glyphscope-bench -j"$(nproc)"
gs_dri=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -n 1)
(
    cd build-asan
    export ASAN_OPTIONS=halt_on_error=1:verify_asan_link_order=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
    export LSAN_OPTIONS=halt_on_error=1:suppressions=$PWD/../tests/sanitizer/lsan.supp
    LD_PRELOAD=$gs_dri ctest --output-on-failure --timeout 900 -j"$(nproc)" \
        -E '^(Cli|InspectorWindow|BadInputCli|ChartCommand|TableCommand)\.'
)

# Fuzzing (issue 8): one minute of the libFuzzer target where clang is installed (README "Fuzzing").
if command -v clang++ >/dev/null 2>&1; then
    CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DGLYPHSCOPE_FUZZ=ON -DGLYPHSCOPE_INSPECTOR=OFF \
        -DBUILD_TESTING=OFF
    cmake --build build-fuzz --target gs_fuzz_font -j"$(nproc)"
    tests/fuzz/run.sh 60
fi
