#!/bin/sh
# dermis-render's --out: refused before rendering when the name cannot be written, an error (exit 1) when the
# write fails at the end, and the extension matched in any case. Usage: out_path_test.sh DERMIS_RENDER
set -u
render=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failed=0
small="--size 32x32 --level 0 --light-texture 64"

# expect RC PATTERN ARGS...: the exit code and a fragment of stderr.
expect() {
  want=$1 pattern=$2
  shift 2
  "$render" "$@" >"$dir/stdout" 2>"$dir/stderr"
  rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -q -- "$pattern" "$dir/stderr"; then
    echo "FAIL: dermis-render $* gave exit $rc (want $want, stderr with '$pattern'):"
    cat "$dir/stderr"
    failed=1
  fi
}

# Refused while parsing options: no device is created, nothing renders.
expect 2 "unsupported extension '.bmp'" --out "$dir/x.bmp"
expect 2 "does not exist" --out "$dir/missing/x.png"
mkdir "$dir/taken.png"
expect 2 "is a directory" --out "$dir/taken.png"

# A full disk fails at the write: exit 1 with the reason, for each container.
for extension in png exr jpg tga; do
  ln -s /dev/full "$dir/full.$extension"
  expect 1 "No space left on device" $small --out "$dir/full.$extension"
done

# Upper case is the same format: the same linear EXR. The first 51 bytes hold the magic and the fixed-length
# capDate attribute, which differs between runs.
expect 0 "" $small --out "$dir/lower.exr"
expect 0 "" $small --out "$dir/upper.EXR"
if ! cmp -s -i 51 "$dir/lower.exr" "$dir/upper.EXR"; then
  echo "FAIL: --out upper.EXR differs from --out lower.exr"
  failed=1
fi
exit $failed
