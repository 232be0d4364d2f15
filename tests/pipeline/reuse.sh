#!/bin/bash
# The kept factor at 1e4 fibres (fn-solve --reuse-factor; doc/model.md 6): on network 1 at 1700
# seeds (10,194 fibres, 14,171 unknowns, the CHOLMOD backend), with the matrix groups' G, a solve
# that solves steps with the last factor (auto) reaches the equilibrium of one that factorises
# every step (off): lambda_2 and lambda_3 within the sum of the two answers' lateral corrections
# (what each is determined to), the energy to 1e-12; it used the kept factor, and fewer
# factorisations.
# Usage: reuse.sh REPO_ROOT
set -eu
ROOT=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
BIN=$ROOT/build/bin
rve=$W/out/rve/s1_d1700_p2.5.net
make -s -C "$ROOT" OUT="$W/out" "$rve" >"$W/log" 2>&1 || { cat "$W/log"; exit 1; }
field() { "$BIN/fn-report" fields "$2" --fields "$1" --output -; }  # FIELD FILE: a solution's field, as fn-report reads it
pass=0 failed=0
ok() { pass=$((pass + 1)); }
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
for G in 110 720; do
  env -u MAKEFLAGS "$BIN/fn-solve" --config "$ROOT/data/model.txt" --network "$rve" --G $G --nu-m 0.1 --reuse-factor off --output "$W/off.sol" >/dev/null
  env -u MAKEFLAGS "$BIN/fn-solve" --config "$ROOT/data/model.txt" --network "$rve" --G $G --nu-m 0.1 --output "$W/auto.sol" >/dev/null
  [ "$(field factorisation "$W/auto.sol")" = cholmod ] && [ "$(field factor_reuse "$W/auto.sol")" = on ] &&
    [ "$(field factor_reuse "$W/off.sol")" = off ] && ok || fail "G $G: backend $(field factorisation "$W/auto.sol"), reuse $(field factor_reuse "$W/auto.sol") / $(field factor_reuse "$W/off.sol")"
  [ "$(field status "$W/off.sol")" = converged ] && [ "$(field status "$W/auto.sol")" = converged ] && ok || fail "G $G: not converged"
  [ "$(field reused_steps "$W/auto.sol")" -gt 0 ] && [ "$(field factorisations "$W/auto.sol")" -lt "$(field factorisations "$W/off.sol")" ] && ok ||
    fail "G $G: reused $(field reused_steps "$W/auto.sol") steps, $(field factorisations "$W/auto.sol") factorisations against $(field factorisations "$W/off.sol")"
  # The lateral stretches within the two answers' own uncertainty (lateral_correction, summed),
  # the energy to 1e-12, as fn-report compares them.
  u=$(awk -v a="$(field lateral_correction "$W/off.sol")" -v b="$(field lateral_correction "$W/auto.sol")" 'BEGIN { printf "%.17g", a + b + 1e-14 }')
  if "$BIN/fn-report" diff-fields "$W/off.sol" "$W/auto.sol" --fields lambda2,lambda3 --rtol 0 --atol "$u" --output - >"$W/diff" &&
     "$BIN/fn-report" diff-fields "$W/off.sol" "$W/auto.sol" --fields energy --rtol 1e-12 --output - >>"$W/diff"; then ok
  else fail "G $G: the kept factor's answer is not the fresh one's: $(head -n 3 "$W/diff")"; fi
done
echo "reuse: $pass passed, $failed failed"
[ "$failed" -eq 0 ]
