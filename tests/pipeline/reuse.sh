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
  if awk 'NR == FNR { v[$1] = $2; next } { w[$1] = $2 } END {
        u = v["lateral_correction"] + w["lateral_correction"] + 1e-14
        for (k = 2; k <= 3; k++) { d = w["lambda" k] - v["lambda" k]; if (d < 0) d = -d; if (d > u) { print "lambda" k, v["lambda" k], w["lambda" k], "beyond", u; bad = 1 } }
        e = (w["energy"] - v["energy"]) / v["energy"]; if (e < 0) e = -e; if (e > 1e-12) { print "energy", v["energy"], w["energy"]; bad = 1 }
        exit bad }' "$W/off.sol" "$W/auto.sol"; then ok; else fail "G $G: the kept factor's answer is not the fresh one's"; fi
done
echo "reuse: $pass passed, $failed failed"
[ "$failed" -eq 0 ]
