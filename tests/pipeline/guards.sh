#!/bin/bash
# "Exit 0 means this number is the answer": the guards against awkward input, one section per
# class of issue 8, each run as a user would run the tools.
#   1 an output never overwrites an input        6 statistics that the data cannot define
#   3 an undetermined lateral stretch is exit 1  7 seeds that name distinct networks
#   4 nu_m and tol near their limits             8 labels and paths through the whole chain
#   5 range messages name the flag               9 a failed or killed run leaves nothing
#  10 CRLF line ends and a UTF-8 BOM read as the same file
# Usage: guards.sh BIN_DIR
set -u
BIN=$1
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail, expect
# unchanged FILE SUM: the file still has the checksum taken before.
unchanged() { if [ "$(sha256sum <"$1")" = "$2" ]; then pass; else fail "$1 was changed"; fi; }
# absent FILE...: none of these exist, nor any temporary beside them.
absent() {
  local f
  for f in "$@"; do
    if [ -e "$f" ] || compgen -G "$f.tmp.*" >/dev/null; then fail "$f (or a temporary of it) was left"; else pass; fi
  done
}

"$BIN/fn-generate" --seed 1 --density 20 --points p.pts --output raw.net || exit 1
"$BIN/fn-prestretch" --input raw.net --stretch 1.5 --output rve.net || exit 1
"$BIN/fn-solve" --network rve.net --output a.sol --G 110 --label A || exit 1
"$BIN/fn-solve" --network rve.net --output a2.sol --G 120 --label A || exit 1
"$BIN/fn-solve" --network rve.net --output b.sol --G 720 --label B || exit 1
"$BIN/fn-solve" --network rve.net --output b2.sol --G 730 --label B || exit 1
"$BIN/fn-summarize" --output sum.tsv a.sol a2.sol b.sol b2.sol || exit 1
rve=$(sha256sum <rve.net) raw=$(sha256sum <raw.net) asol=$(sha256sum <a.sol) sum=$(sha256sum <sum.tsv)

# ---- 1. never overwrite an input (resolved paths: ./, .., symbolic and hard links) ----
mkdir sub && ln -s ../rve.net sub/link.net && ln rve.net hard.net
expect 2 "--output: 'rve.net' is the input --network" -- "$BIN/fn-solve" --network rve.net --output rve.net
expect 2 "--output: './sub/../rve.net' is the input --network" -- "$BIN/fn-solve" --network rve.net --output ./sub/../rve.net
expect 2 "--output: 'rve.net' is the input --network" -- "$BIN/fn-solve" --network sub/link.net --output rve.net
expect 2 "--output: 'hard.net' is the input --network" -- "$BIN/fn-solve" --network rve.net --output hard.net
expect 2 "--fibres: 'rve.net' is the input --network" -- "$BIN/fn-solve" --network rve.net --output x.sol --fibres rve.net
expect 2 "--fibres: 'x.sol' is also the output --output" -- "$BIN/fn-solve" --network rve.net --output x.sol --fibres x.sol
expect 2 "--state: 'rve.net' is the input --network" -- "$BIN/fn-solve" --network rve.net --output x.sol --state rve.net
expect 2 "--state: 'a.sol' is the input --initial" -- "$BIN/fn-solve" --network rve.net --output x.sol --initial a.sol --state a.sol
expect 2 "--output: 'raw.net' is the input --input" -- "$BIN/fn-prestretch" --input raw.net --stretch 1.5 --output raw.net
expect 2 "--output: 'a.sol' is the input --inputs" -- "$BIN/fn-summarize" --output a.sol b.sol a.sol
expect 2 "--output: 'sum.tsv' is the input --input" -- "$BIN/fn-stats" --input sum.tsv --output sum.tsv --test poisson --pair-by none
expect 2 "--output: 'q.pts' is also the output --points" -- "$BIN/fn-generate" --seed 1 --density 20 --points q.pts --output q.pts
unchanged rve.net "$rve"; unchanged raw.net "$raw"; unchanged a.sol "$asol"; unchanged sum.tsv "$sum"
absent x.sol q.pts

# ---- 3. a lateral stretch that nothing holds is not a number ----
printf '# fibnet network 1\n# nodes = 3\n0 -0.5 0.1 0.2 1\n1 0 0.1 0.2 0\n2 0.5 0.1 0.2 2\n# fibres = 2\n0 0 1\n1 1 2\n# end\n' >lone.net
expect 1 "lambda_2 or lambda_3 is undetermined" -- "$BIN/fn-solve" --network lone.net --output lone.sol --G 0
absent lone.sol
expect 0 "" -- "$BIN/fn-solve" --network lone.net --output lone.sol --G 110
if grep -Eqi ' (-?nan|-?inf)$' lone.sol; then fail "a non-finite number in lone.sol"; else pass; fi
rm lone.sol
# The termination as data: --outcome is written whether or not the solve converged.
expect 1 "lambda_2 or lambda_3 is undetermined" -- "$BIN/fn-solve" --network lone.net --output lone.sol --outcome lone.out --G 0
if [ ! -e lone.sol ] && grep -q '^status undetermined$' lone.out && grep -q '^reason lambda_2%20or%20lambda_3%20is%20undetermined' lone.out; then pass
else fail "the outcome of an undetermined solve: $(cat lone.out 2>&1 | head -c 300)"; fi
expect 0 "" -- "$BIN/fn-solve" --network lone.net --output lone.sol --outcome lone.out --G 110
if grep -q '^status converged$' lone.out && grep -q '^status converged$' lone.sol && grep -q '^reason -$' lone.out; then pass
else fail "the outcome of a converged solve: $(head -c 300 lone.out)"; fi
expect 2 "--outcome: .* is the input --network" -- "$BIN/fn-solve" --network lone.net --output x.sol --outcome lone.net

# ---- 4. nu_m and tol at their limits: solved, or refused with the reason ----
expect 2 "--nu-m: must be in \(-1, 0.4999\], got 0.49999999999999994 \(the law needs" -- "$BIN/fn-solve" --network rve.net --output x.sol --nu-m 0.49999999999999994
expect 2 "--tol: must be in \(0, 0.01\], got inf" -- "$BIN/fn-solve" --network rve.net --output x.sol --tol inf
expect 2 "--tol: must be in \(0, 0.01\], got 1 \(a looser tolerance would accept the starting guess\)" -- "$BIN/fn-solve" --network rve.net --output x.sol --tol 1
expect 0 "" -- "$BIN/fn-solve" --network rve.net --output nu.sol --G 720 --nu-m 0.4999
J=$("$BIN/fn-report" fields nu.sol --fields J --output -)
if awk -v J="$J" 'BEGIN { exit !(J > 0.999 && J < 1.001) }'; then pass; else fail "nu_m = 0.4999 gives J = $J, not ~1"; fi
absent x.sol

# ---- 4b. --config: each parameter from the file, the command line first, every error with its line ----
printf '# a study\nB = 5   # nonlinearity\n\nfibre-modulus = 1e7\n' >ok.cfg
expect 0 "" -- "$BIN/fn-solve" --network rve.net --output cfg.sol --config ok.cfg --B 4 --G 110
if grep -q '^# param.B = 4$' cfg.sol && grep -q '^# param.fibre-modulus = 1e+07$' cfg.sol && grep -q '^# input_sha256.config = ' cfg.sol; then pass
else fail "config values and the command line: $(grep '^# param.B\|fibre-modulus\|config' cfg.sol)"; fi
printf 'B = 3.8\nfibre-modulu = 1e7\n' >typo.cfg
expect 2 "typo.cfg:2: unknown parameter 'fibre-modulu'" -- "$BIN/fn-solve" --network rve.net --output x.sol --config typo.cfg
printf 'nu-m = 0.5\n' >nu.cfg
expect 2 "nu.cfg:1: nu-m: must be in \(-1, 0.4999\]" -- "$BIN/fn-solve" --network rve.net --output x.sol --config nu.cfg
printf 'B 3.8\n' >eq.cfg
expect 2 "eq.cfg:1: expected 'name = value'" -- "$BIN/fn-prestretch" --input raw.net --stretch 2 --output x.net --config eq.cfg
expect 2 "is the input --config" -- "$BIN/fn-solve" --network rve.net --output ok.cfg --config ok.cfg
absent x.sol x.net

# fn-report: its output is never one of the data files it reads, given or by default.
mkdir -p data && printf 'noag_poisson 3\n' >data/paper.txt && printf 'NoAg 0 0.1\n' >data/groups.txt
expect 2 "is the input --paper" -- "$BIN/fn-report" compare - - - - - --output data/paper.txt
expect 2 "is the input --groups" -- "$BIN/fn-report" path x.tsv --output data/groups.txt
if [ "$(cat data/paper.txt)" = "noag_poisson 3" ]; then pass; else fail "data/paper.txt was overwritten"; fi

# ---- 5. every range message names the flag that was given ----
expect 2 "^fn-solve: --concentration: must be in \(0, 1000\], got inf" -- "$BIN/fn-solve" --network rve.net --output x.sol --concentration inf
expect 2 "^fn-solve: --fibre-radius: must be in \(0, 10000\], got 1e\+300" -- "$BIN/fn-solve" --network rve.net --output x.sol --fibre-radius 1e300
expect 2 "^fn-prestretch: --fibre-radius: must be in" -- "$BIN/fn-prestretch" --input raw.net --stretch 1.5 --output x.net --fibre-radius 1e300
expect 2 "^fn-solve: --collagen-density: must be in" -- "$BIN/fn-solve" --network rve.net --output x.sol --collagen-density nan
expect 2 "^fn-solve: --concentration: must be below the collagen density" -- "$BIN/fn-solve" --network rve.net --output x.sol --concentration 999 --collagen-density 0.5
expect 2 "^fn-solve: --axis: must be an integer in \[1, 3\], got 4" -- "$BIN/fn-solve" --network rve.net --output x.sol --axis 4
absent x.sol x.net

# ---- 6. statistics that cannot be computed say so ----
# A summary table of the rows given (values separated by spaces here, by tabs in the file).
table() { printf '# fibnet summary 2\nrun\tlabel\tnetwork\tx\n'; printf '%s\n' "$@" | tr ' ' '\t'; echo '# end'; }
table "r1 A n1 1" "r2 A n2 1" "r3 B n1 1" "r4 B n2 1" >const.tsv
expect 0 "" -- "$BIN/fn-stats" --input const.tsv --output const.txt --test x --columns x
if grep -q $'^oneway\tx\t-\t1\t2\t-$' const.txt && grep -q '^# undefined: oneway x: zero variance within every group' const.txt &&
   grep -q $'^two_sample\tx\tA\tB\t0\t-\t2\t-\t-$' const.txt && ! grep -Eq $'\t0$| p = 0' <(grep -E '^(oneway|repeated|two_sample|paired)' const.txt); then pass
else fail "a constant column: $(grep -v '^# [a-z_.]* = ' const.txt | head -c 600)"; fi
table "r1 A n1 1" "r2 A n2 nan" "r3 B n1 2" "r4 B n2 3" >nan.tsv
expect 2 "nan.tsv:4: column 'x' is not finite: 'nan'" -- "$BIN/fn-stats" --input nan.tsv --output nan.txt --test x --columns x
table "r1 A n1 1" "r2 A n2 2" "r3 B n1 3" "r4 B n2 inf" >inf.tsv
expect 2 "inf.tsv:6: column 'x' is not finite: 'inf'" -- "$BIN/fn-stats" --input inf.tsv --output inf.txt --test x --columns x
absent nan.txt inf.txt

# ---- 7. seeds are distinct networks: 1 .. 2^32 - 1 only ----
for s in 0 -1 4294967296 1.5 abc 18446744073709551615; do
  expect 2 "--seed: must be an integer in \[1, 4294967295\]" -- "$BIN/fn-generate" --seed "$s" --density 5 --points s.pts --output s.net
done
absent s.pts s.net
"$BIN/fn-generate" --seed 4294967295 --density 5 --points s1.pts --output s1.net && "$BIN/fn-generate" --seed 4357 --density 5 --points s2.pts --output s2.net &&
  "$BIN/fn-generate" --seed 1 --density 5 --points s3.pts --output s3.net || fail "valid seeds refused"
if ! cmp -s <(grep -v '^#' s1.pts) <(grep -v '^#' s3.pts) && ! cmp -s <(grep -v '^#' s2.pts) <(grep -v '^#' s3.pts); then pass
else fail "seeds 4294967295, 4357 and 1 do not give distinct points"; fi

# ---- 8. what one tool writes, the next reads: labels are tokens, any path works ----
expect 2 "--label: must be 1 to 64 characters" -- "$BIN/fn-solve" --network rve.net --output x.sol --label "a b"
expect 2 "--label: must be 1 to 64 characters.*got 'A%0AG_Pa 999'" -- "$BIN/fn-solve" --network rve.net --output x.sol --label $'A\nG_Pa 999'
expect 2 "--label: must be 1 to 64 characters" -- "$BIN/fn-solve" --network rve.net --output x.sol --label ""
mkdir "my dir" && cp rve.net "my dir/rve 1.net" && cp rve.net $'my dir/line\nbreak.net'
for G in 110 120; do expect 0 "" -- "$BIN/fn-solve" --network "my dir/rve 1.net" --output "my dir/run A $G.sol" --G $G --label A; done
for G in 720 730; do expect 0 "" -- "$BIN/fn-solve" --network $'my dir/line\nbreak.net' --output "my dir/run B $G.sol" --G $G --label B; done
expect 0 "" -- "$BIN/fn-summarize" --output "my dir/all runs.tsv" "my dir/run A 110.sol" "my dir/run A 120.sol" "my dir/run B 720.sol" "my dir/run B 730.sol"
expect 0 "" -- "$BIN/fn-stats" --input "my dir/all runs.tsv" --output "my dir/stats.txt" --pair-by none --test poisson --columns poisson
if grep -q $'^run%20A%20110\t' "my dir/all runs.tsv" && grep -q $'\tmy%20dir/line%0Abreak.net\t' "my dir/all runs.tsv" &&
   grep -q '^# param.network = my dir/line%0Abreak.net$' "my dir/run B 720.sol" && grep -q $'^two_sample\tpoisson\tA\tB\t' "my dir/stats.txt"; then pass
else fail "paths with a space or a newline: $(grep -v '^#' "my dir/all runs.tsv" | cut -c1-200)"; fi

# ---- 9. a failed run leaves nothing; nor does a killed one ----
expect 2 "--output: 'missing/x.sol': directory .* does not exist" -- "$BIN/fn-solve" --network rve.net --fibres f.fib --output missing/x.sol
expect 2 "--output: 'missing/x.net': directory .* does not exist" -- "$BIN/fn-generate" --seed 1 --density 20 --points g.pts --output missing/x.net
expect 2 "--output: 'sub' is a directory" -- "$BIN/fn-solve" --network rve.net --output sub
absent f.fib g.pts
"$BIN/fn-generate" --seed 3 --density 1700 --points big.pts --output big-raw.net && "$BIN/fn-prestretch" --input big-raw.net --stretch 2.5 --output big.net || exit 1
# (SIGINT is not sent: a background job of a script ignores it, and the tools keep it ignored.)
for sig in TERM HUP; do
  "$BIN/fn-solve" --network big.net --output "big-$sig.sol" --fibres "big-$sig.fib" --G 0 --tol 1e-11 &
  pid=$!
  sleep 0.3  # (within the solve, which takes seconds: the outputs are not written yet)
  kill -"$sig" "$pid"
  wait "$pid" 2>/dev/null
  code=$?
  if [ "$code" -gt 128 ]; then pass; else fail "SIG$sig: fn-solve exited $code, not by the signal"; fi
  absent "big-$sig.sol" "big-$sig.fib"
done

# ---- 10. CRLF and a byte-order mark: the same network ----
{ printf '\xef\xbb\xbf'; sed 's/$/\r/' rve.net; } >crlf.net
expect 0 "" -- "$BIN/fn-solve" --network crlf.net --output crlf.sol --G 110 --label A
strip() { grep -Ev '^(time_|network |# param.network |# param.output |# input_sha256.network )' "$1"; }
if cmp -s <(strip a.sol) <(strip crlf.sol); then pass
else fail "a CRLF network with a BOM solves differently: $(diff <(strip a.sol) <(strip crlf.sol) | head -5)"; fi
sed 's/$/\r/' sum.tsv >crlf.tsv
expect 0 "" -- "$BIN/fn-stats" --input crlf.tsv --output crlf-stats.txt --test poisson --pair-by none

echo "guards: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
