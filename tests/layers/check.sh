#!/bin/bash
# The layering holds by construction: each case LAYER:HEADER:EXPECT is a target of one file of
# LAYER that includes HEADER (tests/CMakeLists.txt); "ok" must build, "refused" must fail because
# the header is not on the layer's include path (a higher layer's), and for no other reason.
# The "ok" cases are built by one build command (each on its own only if that fails, to name the
# one that does not build); the "refused" by one that keeps going past failures, each case's object
# deleted first (an object left from a build that the layering allowed would say "built").
# Usage: check.sh BUILD_DIR CASE...
set -u
B=$1
shift
status=0 n=0 ok=() refused=()
name_of() { IFS=: read -r layer header expect <<<"$1"; name=layer_${layer}_${header//./_}; }
SRC=$(cd "$(dirname "$0")/../../src" && pwd)
for c in "$@"; do
  name_of "$c"
  n=$((n + 1))
  # A refused case is "No such file" for a header that exists nowhere, whatever the layering.
  [ -n "$(find "$SRC" -name "$header" -print -quit)" ] || { echo "FAIL: case $c names $header, which is in no layer"; status=1; }
  if [ "$expect" = ok ]; then ok+=(--target "$name"); else
    refused+=(--target "$name")
    find "$B" -path "*/$name.dir/*" -name '*.o' -delete
  fi
done
if ! all=$(cmake --build "$B" "${ok[@]}" 2>&1); then
  status=1
  for c in "$@"; do
    name_of "$c"
    [ "$expect" = ok ] || continue
    out=$(cmake --build "$B" --target "$name" 2>&1) || { echo "FAIL: $layer including $header does not build:"; tail -n 3 <<<"$out"; }
  done
  echo "FAIL: the cases that must build did not build together:"; tail -n 3 <<<"$all"
fi
# (keep going past the failures: Ninja's -k 0, Make's -k)
if [ -f "$B/build.ninja" ]; then keep=(-k 0); else keep=(-k); fi
out=$(cmake --build "$B" "${refused[@]}" -- "${keep[@]}" 2>&1)
for c in "$@"; do
  name_of "$c"
  [ "$expect" = refused ] || continue
  if [ -n "$(find "$B" -path "*/$name.dir/*" -name '*.o')" ]; then echo "FAIL: $layer including $header builds: the layering does not refuse it"; status=1
  elif ! grep -q "$name\.cpp:.*$header: No such file or directory" <<<"$out"; then
    echo "FAIL: $layer including $header fails for another reason:"; grep -F "$name" <<<"$out" | tail -n 3; status=1
  fi
done
[ $status -eq 0 ] && echo "layers: $n cases, each built or refused as its layer allows"
exit $status
