#!/bin/bash
# case.sh OUT -- fn-solve ARGS...: one case of the stability grid. OUT is fn-solve's --outcome
# record (status, reason, iterations, load steps, residual, time, the certificate: the
# solver's termination as data), and for a case that converged, the results it is judged by.
# The status is converged (a certified minimum), one of the model's own answers where no
# minimum is to be reported (undetermined: a lateral stretch is free; collapsed: without
# matrix the free faces close with E still decreasing), or how the solver failed. Bad usage or
# input (exit 2) is an error of the grid itself and fails the case.
set -u
out=$1
shift 2
tmp=$out.tmp.$$
"$@" --output "$tmp.sol" --outcome "$tmp.out" 2>"$tmp.err"
code=$?
if [ $code -gt 1 ] || [ ! -f "$tmp.out" ]; then
  cat "$tmp.err" >&2
  rm -f "$tmp.sol" "$tmp.out" "$tmp.err"
  exit 2
fi
{
  echo "# fibnet case 1"
  echo "# command = $*"
  grep -v '^#' "$tmp.out"
  [ $code -eq 0 ] && grep -E '^(poisson|sigma_tot_11_Pa|mean_fibre_stretch) ' "$tmp.sol"
} >"$tmp"
rm -f "$tmp.sol" "$tmp.out" "$tmp.err"
mv "$tmp" "$out"
