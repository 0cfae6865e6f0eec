#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages, configure, build) and runs every test.
set -euo pipefail
cd "$(dirname "$0")"
. ./scripts/setup-common.sh
gs_install_packages
gs_build build
cd build
# Inspector tests need an X server; xvfb-run gives one.
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure --timeout 900 -j"$(nproc)"
