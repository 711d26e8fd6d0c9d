#!/usr/bin/env bash
# Builds and runs the whole test suite (what CI runs). Installs missing dependencies first, so it works on a fresh
# clone. Tests that need ../shared/assets skip with a message when it is absent (override: DERMIS_ASSETS_DIR).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DERMIS_BUILD_DIR:-$root/build}
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
# No display is needed: GL tests use headless EGL on Mesa llvmpipe.
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 600
# Packaging: the installed tree and add_subdirectory both build and run tests/consumer.
"$root/scripts/test-consumer.sh"
