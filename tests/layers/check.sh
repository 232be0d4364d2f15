#!/bin/bash
# The layering holds by construction: each case LAYER:HEADER:EXPECT is a target of one file of
# LAYER that includes HEADER (tests/CMakeLists.txt); "ok" must build, "refused" must fail because
# the header is not on the layer's include path (a higher layer's), and for no other reason.
# Usage: check.sh BUILD_DIR CASE...
set -u
B=$1
shift
status=0 n=0
for c in "$@"; do
  IFS=: read -r layer header expect <<<"$c"
  name=layer_${layer}_${header//./_}
  out=$(cmake --build "$B" --target "$name" 2>&1)
  rc=$?
  n=$((n + 1))
  if [ "$expect" = ok ]; then
    [ $rc -eq 0 ] || { echo "FAIL: $layer including $header does not build:"; tail -n 3 <<<"$out"; status=1; }
  elif [ $rc -eq 0 ]; then echo "FAIL: $layer including $header builds: the layering does not refuse it"; status=1
  elif ! grep -q "$header: No such file or directory" <<<"$out"; then echo "FAIL: $layer including $header fails for another reason:"; tail -n 3 <<<"$out"; status=1
  fi
done
[ $status -eq 0 ] && echo "layers: $n cases, each built or refused as its layer allows"
exit $status
