#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install the dependencies, build, and render the embedded default
# scene headless. Prints where the image went.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
"${DERMIS_BUILD_DIR:-$root/build}/examples/render/dermis-render" --out "${1:-$root/dermis-default.png}"
