#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages, configure, build) and starts the inspector.
# With no display it renders the default comparison headless into screenshots/ and prints the path.
set -euo pipefail
cd "$(dirname "$0")"
. ./scripts/setup-common.sh
gs_install_packages
gs_build build
exec ./build/glyphscope "$@"
