#!/usr/bin/env bash
# dermis-view smoke test: five frames of the default head in a 640x360 window under Xvfb, then a check of the
# screenshot. Usage: smoke_test.sh VIEWER CHECKER OUT.png [REFERENCE.png] [-- VIEWER OPTIONS...]: with
# REFERENCE (another backend's screenshot), the checker also compares the two; the options go to the viewer
# (--backend vulkan --validate). Exits 77 (CTest's skip code here) without Xvfb.
set -euo pipefail
viewer=$1 checker=$2 out=$3
shift 3
reference=()
if [[ $# -gt 0 && $1 != -- ]]; then
  reference=("$1")
  shift
fi
[[ $# -gt 0 && $1 == -- ]] && shift
for tool in xvfb-run xauth; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool not found (Debian packages xvfb and xauth; scripts/install-deps.sh installs them)"
    exit 77
  fi
done
log=${out%.png}.log
rm -f "$out" "$log"
# -a picks a free display number, so parallel runs do not collide. stderr is kept: a validation message
# printed while the viewer shuts down (leaked objects at vkDestroyDevice) cannot change its exit status.
status=0
xvfb-run -a -s "-screen 0 1280x720x24" "$viewer" "$@" --frames 5 --size 640x360 --screenshot "$out" \
  2>"$log" || status=$?
cat "$log" >&2
if [[ $status -ne 0 ]]; then
  echo "FAIL: the viewer exited with status $status"
  exit 1
fi
if grep -q "validation:" "$log"; then
  echo "FAIL: validation messages (above)"
  exit 1
fi
"$checker" "$out" 640 360 "${reference[@]}"
