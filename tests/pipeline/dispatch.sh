#!/bin/bash
# Every solve of the pipeline goes through $(RUN): a small study run with RUN set to a wrapper
# that records each invocation (as srun would run it) must record exactly the solves it made,
# each an fn-solve writing its own output beside its target (no shared temporary directory).
# Usage: dispatch.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cat >"$W/record.sh" <<'WRAP'
#!/bin/bash
# a stand-in for "srun -N1 -n1": log the command (one line, atomically), then run it
printf '%s\n' "$*" >>"$(dirname "$0")/invocations.log"
exec "$@"
WRAP
chmod +x "$W/record.sh"
make -s -C "$ROOT" -j4 OUT="$W/out" FIG="$W/fig" SEEDS=1 SWEEP_G=110 SWEEP_NU="0.1 0.3" RUN="$W/record.sh" "$W/out/tables/groups.tsv" "$W/out/tables/sweep.tsv" >"$W/make.log" 2>&1 || { cat "$W/make.log"; exit 1; }
made=$(find "$W/out" -name '*.sol' | wc -l)
recorded=$(wc -l <"$W/invocations.log")
status=0
[ "$made" -eq 5 ] || { echo "FAIL: expected 5 solves, made $made"; status=1; }
[ "$recorded" -eq "$made" ] || { echo "FAIL: $made solves, $recorded went through RUN"; status=1; }
if grep -v '/fn-solve --network ' "$W/invocations.log"; then echo "FAIL: RUN ran something other than fn-solve"; status=1; fi
for f in $(find "$W/out" -name '*.sol'); do
  grep -q -- "--output $f" "$W/invocations.log" || { echo "FAIL: $f was not made through RUN"; status=1; }
done
[ $status -eq 0 ] && echo "dispatch: $made solves, all through RUN; 1 passed, 0 failed"
exit $status
