#!/usr/bin/env bash
# Packaging check for integrators: installs the built tree (cmake --install) into a scratch prefix, then builds
# and runs tests/consumer against it with find_package(dermis CONFIG); as a GL-only host asking for
# COMPONENTS gl toolkit while Vulkan's and GLFW's packages cannot be found; and with add_subdirectory of the
# source tree (libraries only: no import, GLFW, tests or examples). Every build compiles host code that uses
# glm's .r/.g/.b and .s/.t members. Called by scripts/test.sh after the tests.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DERMIS_BUILD_DIR:-$root/build}
work="$build/consumer"
rm -rf "$work"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$root/tests/consumer" -B "$work/package" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" "${launcher[@]}" >/dev/null
cmake --build "$work/package" -j "$(nproc)" >/dev/null
"$work/package/dermis_consumer"

# A GL-only host: the package's Vulkan and GLFW components exist, but this host has neither library, so any
# search for them would fail (and since nothing searches, the two variables go unused: no warning for that).
cmake -S "$root/tests/consumer" -B "$work/gl-only" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DDERMIS_CONSUMER_COMPONENTS="gl;toolkit" \
  -DCMAKE_DISABLE_FIND_PACKAGE_Vulkan=ON -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON --no-warn-unused-cli \
  "${launcher[@]}" >/dev/null
cmake --build "$work/gl-only" -j "$(nproc)" >/dev/null
gl_only=$("$work/gl-only/dermis_consumer")
echo "$gl_only"
if grep -q "vulkan" <<<"$gl_only"; then
  echo "test-consumer: error: the GL-only consumer rendered through Vulkan" >&2
  exit 1
fi
# The same host asking for the vulkan component must fail to configure: the hidden package is really hidden.
if cmake -S "$root/tests/consumer" -B "$work/vulkan-hidden" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DDERMIS_CONSUMER_COMPONENTS="gl;toolkit;vulkan" -DCMAKE_DISABLE_FIND_PACKAGE_Vulkan=ON >/dev/null 2>&1; then
  echo "test-consumer: error: find_package(dermis COMPONENTS vulkan) succeeded with Vulkan hidden" >&2
  exit 1
fi

cmake -S "$root/tests/consumer" -B "$work/subdirectory" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DDERMIS_CONSUMER_SOURCE_TREE="$root" "${launcher[@]}" >/dev/null
cmake --build "$work/subdirectory" -j "$(nproc)" --target dermis_consumer >/dev/null
"$work/subdirectory/dermis_consumer"
echo "test-consumer: find_package (all components, GL only) and add_subdirectory consumers built and rendered"
