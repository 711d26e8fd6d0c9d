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
# The same suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan), then a short libFuzzer run of
# each fuzz target (build-fuzz, DERMIS_FUZZ_SECONDS each, 30 by default). DERMIS_SANITIZERS=0 or DERMIS_FUZZ=0
# skips them on a developer machine; CI runs both.
[ "${DERMIS_SANITIZERS:-1}" = 0 ] || "$root/scripts/test-sanitizers.sh"
[ "${DERMIS_FUZZ:-1}" = 0 ] || "$root/scripts/fuzz.sh"
