#!/bin/bash
# make variant (doc/variants.md), on a reduced study: the variant's model has the changed value
# and only it; the variant's study and this one's are made apart; the comparison names both and
# shows the change (B = 5 stiffens the fibres' nonlinearity: the matrix groups' stresses move,
# so some group's sigma_tot differs by many standard errors); nothing of the repository's out/,
# figures/ or data/ changes and git status is what it was. Refusals: a key that is not a
# parameter, a value out of range, no VARIANT, nothing varied: exit 2, one line, nothing made.
# Usage: variant.sh REPO_ROOT
set -u
ROOT=$1
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail, expect
check() { if eval "$1"; then pass; else fail "$2"; fi; }
args=(-s -C "$ROOT" VARIANTS="$W/variants" OUT="$W/base" FIG="$W/base/figures" SEEDS="1 2" SWEEP_G="1 110" SWEEP_NU="0.1 0.3")
status_before=$(git -C "$ROOT" status --porcelain)
touch marker

expect 0 "" -- make "${args[@]}" variant VARIANT=b5 SET='B=5'
V=$W/variants/b5
check "[ \"\$(grep -c 'changed (the table' '$V/model.txt')\" = 1 ] && grep -Eq '^B += 5 ' '$V/model.txt'" "the variant's model: $(grep changed "$V/model.txt")"
check "[ -s '$V/out/tables/groups-stats.txt' ] && [ -s '$V/figures/fig3.png' ] && [ -s '$W/base/tables/groups-stats.txt' ]" \
  "the variant's and this study's tables: $(ls "$V/out/tables" "$W/base/tables" 2>&1 | head -5)"
check "grep -q '^# param.config = $V/model.txt\$' '$V'/out/fib/s1_*_G720_*.sol" \
  "the variant's solutions were not made with its model"
check "grep -q '^This study: ' '$V/changes.md' && grep -q '^Variant b5: ' '$V/changes.md' && grep -q '| this study (mean ± 95% CI) | variant b5 (mean ± 95% CI) |' '$V/changes.md'" \
  "changes.md does not name both: $(head -c 300 "$V/changes.md")"
# The stiffest group's total stress moves by many standard errors under B = 5: the two studies'
# group statistics (their describe blocks, read by fn-report), (mean_v - mean) / sqrt(sd^2/n + sd_v^2/n_v).
hiag() { "$ROOT/build/bin/fn-report" fields "$1/groups-stats.txt" --block describe --fields variable,group,n,mean,sd --output - | grep -P '^sigma_tot_11_Pa\tHiAg\t'; }
moved=$(paste <(hiag "$W/base/tables") <(hiag "$V/out/tables") | awk '{ printf "%.1f", ($9 - $4) / sqrt($5 * $5 / $3 + $10 * $10 / $8) }')
check "awk -v z='$moved' 'BEGIN { exit !(z + 0 > 3 || z + 0 < -3) }'" "HiAg sigma_tot under B = 5 moved by '$moved' standard errors"
check "[ -z \"\$(find '$ROOT/out' '$ROOT/figures' '$ROOT/data' -newer marker -print -quit 2>/dev/null)\" ]" \
  "the variant changed the repository: $(find "$ROOT/out" "$ROOT/figures" "$ROOT/data" -newer marker 2>/dev/null | head -3)"
check "[ \"\$(git -C '$ROOT' status --porcelain)\" = \"\$status_before\" ]" "git status changed: $(git -C "$ROOT" status --porcelain | head -3)"

# Refused before anything is made: the tool's one line, then make's own.
refused() {
  local pattern=$1
  shift
  make "${args[@]}" variant VARIANT=bad "$@" >out.txt 2>err.txt
  local got=$?
  if [ $got -eq 2 ] && head -n 1 err.txt | grep -Eq -- "$pattern" && [ "$(wc -l <err.txt)" -eq 2 ]; then pass
  else fail "make variant $* -> exit $got, stderr: $(head -c 300 err.txt)"; fi
}
refused "^fn-report: --set no-such=1: unknown parameter 'no-such'" SET='no-such=1'
refused "^fn-report: --set B=-1: B: must be in " SET='B=-1'
refused "^fn-report: --set G=5: G is each group's" SET='G=5'
refused "^fn-report: --set compression=2: compression: must be in \[0, 1\]" SET='compression=2'
expect 2 "VARIANT=NAME is required" -- make "${args[@]}" variant SET='B=5'
expect 2 "nothing varies" -- make "${args[@]}" variant VARIANT=same
check "[ ! -e '$W/variants/bad/out' ] && [ ! -e '$W/variants/same' ]" "a refused variant made: $(ls "$W/variants")"

echo "variant: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
