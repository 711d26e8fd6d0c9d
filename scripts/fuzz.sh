#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, AddressSanitizer and UndefinedBehaviorSanitizer into
# build-fuzz, then runs each for DERMIS_FUZZ_SECONDS (default 30) on a copy of its seed corpus
# (tests/fuzz/corpus/<target>). Fails on the first crash, sanitizer report, leak or timeout; the input that
# caused it is left in build-fuzz/artifacts/. CI runs it from scripts/test.sh.
#
# Long run (new inputs accumulate in build-fuzz/corpus/<target> across runs; -jobs in the background):
#   DERMIS_FUZZ_SECONDS=3600 scripts/fuzz.sh gltf_import_fuzzer
# Reproduce a finding:  build-fuzz/tests/fuzz/<target> build-fuzz/artifacts/<target>-crash-<sha1>
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DERMIS_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${DERMIS_FUZZ_SECONDS:-30}
# Per-input limit before an input counts as a hang. Each input now goes to one reader (src/image/
# image_format.h) and every corpus input runs in well under a second under ASan; 30 s leaves room for a loaded
# 2-core machine. (It was 120 s while OpenImageIO tried every reader it has on damaged data: up to 58 s.)
timeout=${DERMIS_FUZZ_TIMEOUT:-30}
targets=("$@")
((${#targets[@]})) || targets=(gltf_import_fuzzer image_decode_fuzzer)

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" "${launcher[@]}" -DDERMIS_BUILD_FUZZERS=ON \
  -DDERMIS_BUILD_TESTS=OFF -DDERMIS_BUILD_EXAMPLES=OFF -DDERMIS_WITH_GLFW=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
mkdir -p "$build/artifacts"
for target in "${targets[@]}"; do
  corpus=$build/corpus/$target
  mkdir -p "$corpus"
  echo "dermis: fuzzing $target for ${seconds}s"
  # -timeout: see above; -rss_limit_mb: an input may not make the importer
  # allocate without bound (readers cap extents at kMaxImageExtent). The seed directory is only read.
  "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" "$corpus" "$root/tests/fuzz/corpus/$target" \
    2>"$build/$target.log" || {
    tail -n 60 "$build/$target.log"
    echo "dermis: $target found a problem; the input is in $build/artifacts/" >&2
    exit 1
  }
  grep -E "^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)|cov: " \
    "$build/$target.log" | tail -n 5
done
