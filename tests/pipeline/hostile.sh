#!/bin/bash
# The cases of issue 20, each run as a user would run the tools: a wrong answer marked right, a
# record that lies, or a file lost, by class:
#   1 small strains: answered right or refused      5 header text stays one token; exact markers
#   2 text is not read as a number                  6 bounded reading (an endless FIFO)
#   3 the input's hash is of the bytes read         7 threads wait passively (threads.sh)
#   4 outputs that are not regular files            8 the smaller items
# Usage: hostile.sh BIN_DIR
set -u
BIN=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W" || exit 1
fails=0 passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
check() { if eval "$1"; then pass; else fail "$2"; fi; }

# expect CODE PATTERN -- command...: the exit code and a regex the one-line message must match
# (an empty PATTERN: nothing on stderr).
expect() {
  local code=$1 pattern=$2
  shift 3
  "$@" >out.txt 2>err.txt
  local got=$? ok=1
  if [ -z "$pattern" ]; then [ -s err.txt ] && ok=0; else grep -Eq -- "$pattern" err.txt || ok=0; fi
  if [ "$got" -ne "$code" ] || [ "$(wc -l <err.txt)" -gt 1 ] || [ $ok -eq 0 ]; then
    fail "$* -> exit $got (want $code), stderr: $(head -c 300 err.txt)"
  else
    pass
  fi
}
field() { awk -v k="$1" '$1 == k { print $2 }' "$2"; }
# no_temporaries FILE...: no temporary of these was left
no_temporaries() { local f; for f in "$@"; do if compgen -G "$f.tmp.*" >/dev/null; then fail "a temporary of $f was left"; else pass; fi; done; }

"$BIN/fn-generate" --seed 1 --density 20 --points p.pts --output raw.net && "$BIN/fn-prestretch" --input raw.net --stretch 1.5 --output rve.net || exit 1
# A LoAg network of the reduced pipeline (seed 1, density 120, p = 2.5).
"$BIN/fn-generate" --seed 1 --density 120 --points p120.pts --output raw120.net &&
  "$BIN/fn-prestretch" --input raw120.net --stretch 2.5 --output loag.net || exit 1
"$BIN/fn-solve" --network rve.net --output a.sol --G 110 --label A && "$BIN/fn-solve" --network rve.net --output b.sol --G 720 --label B || exit 1

# ---- 1. small strains: the answer at lambda_1 = 1 + h tends to the tangent, or is refused ----
# (tests/test_newton.cpp checks the limit against the linear response and the exact lone fibre.)
"$BIN/fn-solve" --network loag.net --G 110 --lambda1 1.000001 --output tangent.sol || fail "lambda_1 = 1 + 1e-6"
for l in 1.000000001 1.0000000001; do
  for tol in 1e-10 1e-15; do
    expect 0 "" -- "$BIN/fn-solve" --network loag.net --G 110 --lambda1 $l --tol $tol --output "small_${l}_$tol.sol"
    nu=$(field poisson "small_${l}_$tol.sol") nu_t=$(field poisson tangent.sol)
    check "awk -v a='$nu' -v b='$nu_t' 'BEGIN { d = a - b; exit !(d < 1e-5 + 1e-6 && d > -1e-5 - 1e-6) }'" \
      "lambda_1 = $l, tol $tol: Poisson's ratio $nu, at 1 + 1e-6 $nu_t"
  done
done
expect 1 "the strain 1e-14 is below what the tolerance resolves: .*smallest resolvable strain about " -- \
  "$BIN/fn-solve" --network loag.net --G 110 --lambda1 1.00000000000001 --output tiny.sol --outcome tiny.out
check "[ ! -e tiny.sol ] && grep -q '^status unresolved$' tiny.out" "the outcome of an unresolved strain: $(head -c 200 tiny.out 2>&1)"
expect 2 "^fn-solve: --lambda1: must not be 1: no strain" -- "$BIN/fn-solve" --network rve.net --output x.sol --lambda1 1
printf 'lambda1 = 1\n' >one.cfg
expect 2 "^fn-solve: --lambda1: must not be 1" -- "$BIN/fn-solve" --network rve.net --output x.sol --config one.cfg
expect 2 "^fn-solve: --lambda1: must be in \[0.1, 10\], got 1e-300" -- timeout 10 "$BIN/fn-solve" --network rve.net --output x.sol --lambda1 1e-300

echo "hostile: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
