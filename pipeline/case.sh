#!/bin/bash
# case.sh OUT -- fn-solve ARGS...: one case of the stability grid. Runs the solver and writes
# OUT, a "key value" record: status, iterations, load steps, residual, time (of a case that did
# not converge: the process's wall time), the certificate.
# The status is converged (a certified minimum); or, with the solver's reason, one of the two
# answers the model itself gives where no minimum is to be reported: undetermined (a lateral
# stretch is free: the network deforms at zero energy) and collapsed (without matrix, the free
# faces close with E still decreasing); or failed (the solver did not find the answer); a
# result with a non-finite number is "nonfinite". Bad usage or input (exit 2) is an error of
# the grid itself and fails the case.
set -u
out=$1
shift 2
tmp=$out.tmp.$$
start=$(date +%s.%N)
"$@" --output "$tmp.sol" 2>"$tmp.err"
code=$?
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
{
  echo "# fibnet case 1"
  echo "# command = $*"
  if [ $code -eq 0 ]; then
    if grep -v '^#' "$tmp.sol" | awk '{ print $2 }' | grep -Eqi '^[-+]?(nan|inf)'; then echo "status nonfinite"; else echo "status converged"; fi
    grep -E '^(iterations|load_steps|halvings|escapes|residual|time_solve_s|lambda_min|inertia_negative|poisson|sigma_tot_11_Pa|mean_fibre_stretch) ' "$tmp.sol"
    echo "reason -"
  elif [ $code -eq 1 ]; then
    reason=$(sed 's/^fn-solve: numerical failure: //' "$tmp.err" | head -n 1)
    case $reason in
      "lambda_2 or lambda_3 is undetermined"*) echo "status undetermined" ;;
      "lateral collapse"*) echo "status collapsed" ;;
      *) echo "status failed" ;;
    esac
    echo "iterations $(sed -n 's/.* \([0-9]*\) iterations$/\1/p' <<<"$reason")"
    echo "time_solve_s $wall"
    echo "reason $reason"
  else
    cat "$tmp.err" >&2
    rm -f "$tmp.sol" "$tmp.err"
    exit 2
  fi
} >"$tmp"
rm -f "$tmp.sol" "$tmp.err"
mv "$tmp" "$out"
