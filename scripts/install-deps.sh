#!/usr/bin/env bash
# Installs every Debian 12 package Dermis needs to build, test and run headless.
# Idempotent: re-running it on a machine that already has everything is quick.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang-format
  # GL loader generator (glad 2, multi-context tables)
  python3-glad
  # plugin dependencies
  libglm-dev libosd-dev libtinygltf-dev nlohmann-json3-dev libopenimageio-dev libstb-dev
  # windowing and the example host
  libglfw3-dev libimgui-dev xvfb xauth
  # OpenGL through EGL, rendered by Mesa llvmpipe
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libglx-mesa0
  # Vulkan through Mesa lavapipe, with the Khronos validation layers
  libvulkan-dev glslang-tools spirv-tools mesa-vulkan-drivers vulkan-validationlayers
  # tests
  libgtest-dev libgmock-dev
  # the accuracy plot of dermis-bench sweep (scripts/plot_accuracy.py)
  python3-matplotlib
  # fuzzing (scripts/fuzz.sh): clang 14 with libFuzzer and the sanitizer runtimes
  clang libclang-rt-14-dev libfuzzer-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if ((${#missing[@]})); then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "dermis: installing ${#missing[@]} Debian packages: ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "dermis: all Debian packages already installed"
fi
