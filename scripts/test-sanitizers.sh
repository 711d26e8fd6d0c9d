#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer (gcc, -O1 -g) into build-asan
# and runs all of it. Any ASan report, UB (-fno-sanitize-recover: the first one fails its test) or leak fails
# the run.
# CI runs it from scripts/test.sh. Extra arguments go to ctest (e.g. -L gl, -R Blur).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DERMIS_ASAN_BUILD_DIR:-$root/build-asan}

flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)"

# Libraries that loaders dlopen and dlclose before the exit-time leak check (Mesa's EGL/GLX vendor libraries
# and DRI driver via libglvnd, lavapipe and the validation layer via the Vulkan loader) would leave frames that
# print as "<unknown module>" and cannot be suppressed by name; their globals are no longer scanned either, so
# what only they pointed at shows up as leaked. A preloaded dlclose that keeps every library mapped makes the
# frames resolve and the globals count. scripts/lsan-keep-libraries-mapped.c says why that rather than
# preloading each library, and why libasan is not preloaded with it (hence verify_asan_link_order=0).
keep_mapped=$build/lsan-keep-libraries-mapped.so
cc -shared -fPIC -O2 -Wall -Wextra -Werror -o "$keep_mapped" "$root/scripts/lsan-keep-libraries-mapped.c"
export LD_PRELOAD=$keep_mapped
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_init_order=1:detect_stack_use_after_return=0:verify_asan_link_order=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Leaks inside third-party drivers (named in that file, each with why) are not ours to fix; nothing else is
# suppressed.
export LSAN_OPTIONS=suppressions=$root/scripts/lsan-mesa.supp:print_suppressions=0
# The whole suite, every label (unit, gl, vulkan, view, slow, stability); docs/robustness.md has the counts.
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 1200 "$@"
