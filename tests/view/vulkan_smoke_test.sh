#!/usr/bin/env bash
# dermis-view --backend vulkan under Xvfb (lavapipe presents through X11 WSI), with the Khronos validation
# layer on (--validate: any message fails the run):
#   1. five frames of the default head, the screenshot checked and compared with the GL viewer's (REFERENCE);
#   2. two frames of the shadow-map debug view (a depth texture sampled by the presenter) on both backends,
#      compared (intermediate textures keep GL's row order on Vulkan: both must show them the same way up);
#   3. no Vulkan driver (VK_ICD_FILENAMES naming none): a clear error and exit status 1, not a crash.
# Usage: vulkan_smoke_test.sh VIEWER CHECKER OUT.png REFERENCE.png. Exits 77 without Xvfb.
set -euo pipefail
viewer=$1 checker=$2 out=$3 reference=$4
here=$(dirname "$0")
bash "$here/smoke_test.sh" "$viewer" "$checker" "$out" "$reference" -- --backend vulkan --validate

debug_gl=${out%.png}-shadow-map-gl.png debug_vk=${out%.png}-shadow-map.png
rm -f "$debug_gl" "$debug_vk"
xvfb-run -a -s "-screen 0 1280x720x24" "$viewer" --view shadow-map --frames 2 --size 640x360 \
  --screenshot "$debug_gl"
xvfb-run -a -s "-screen 0 1280x720x24" "$viewer" --backend vulkan --validate --view shadow-map --frames 2 \
  --size 640x360 --screenshot "$debug_vk" 2>"$debug_vk.log" || { cat "$debug_vk.log" >&2; exit 1; }
cat "$debug_vk.log" >&2
if grep -q "validation:" "$debug_vk.log"; then
  echo "FAIL: validation messages (above)"
  exit 1
fi
"$checker" "$debug_vk" 640 360 "$debug_gl" --no-head

set +e
message=$(VK_ICD_FILENAMES=/nonexistent/icd.json xvfb-run -a -s "-screen 0 1280x720x24" "$viewer" \
  --backend vulkan --frames 1 --size 64x64 2>&1)
status=$?
set -e
echo "without a driver (exit status $status): $message"
if [[ $status -ne 1 || $message != *rhi.device.no_vulkan_device* ]]; then
  echo "FAIL: expected exit status 1 and an rhi.device.no_vulkan_device error"
  exit 1
fi
echo "PASS"
