#!/bin/bash
# A run's name as the tools read it (--run; src/io/run_key.cpp): each tool's files made from a
# name are the files made from the options its fields set, byte for byte (the name is not in the
# header; fn-solve's but for its time fields): fn-generate's seed, density and, with bcper, the
# periodic box of p; fn-prestretch's stretch and the periodic cell's translation and
# renumbering; fn-solve's every field (the matrix, the model's overrides, the solver's settings):
# each field of src/io/run_key.cpp reaches its tool. Refused with one line, exit 2 and no output:
# a token that is no field, a field given twice, a field (or fn-generate's --periodic of bcper)
# whose option is given as well, bcper without p, a value out of range or not a number.
# Usage: run_key.sh BIN
set -u
BIN=$1
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail, expect
same() { if cmp -s "A/$1" "B/$1"; then pass; else fail "$2: A/$1 and B/$1 differ: $(diff "A/$1" "B/$1" | head -4 | tr '\n' ' ')"; fi; }
untimed() { "$BIN/fn-report" mask "$1/$2" --output "$1/$2.untimed"; }  # run times masked
# The same command lines in A (from the name) and B (from the options): their files by the same names.
mkdir A B
solve=s1_d20_p2_bcper_T1_N2_G110_nu0.2_E7e6_B4_L1.05_R30_S300_t1e-8_k2_a0.01_r3
(cd A && "$BIN/fn-generate" --run s1_d20 --points a.pts --output a.net &&
  "$BIN/fn-generate" --run s1_d20_Cdelaunay --points c.pts --output c.net &&
  "$BIN/fn-generate" --run s1_d20_p2_bcper --points p.pts --output p.net &&
  "$BIN/fn-prestretch" --input p.net --run s1_d20_p2_bcper_T1_N2 --output r.net &&
  "$BIN/fn-solve" --network r.net --run $solve --output s.sol) || exit 1
(cd B && "$BIN/fn-generate" --seed 1 --density 20 --points a.pts --output a.net &&
  "$BIN/fn-generate" --seed 1 --density 20 --tessellation delaunay --points c.pts --output c.net &&
  "$BIN/fn-generate" --seed 1 --density 20 --periodic 2 --points p.pts --output p.net &&
  "$BIN/fn-prestretch" --input p.net --stretch 2 --translate-seed 1 --renumber-seed 2 --output r.net &&
  "$BIN/fn-solve" --network r.net --G 110 --nu-m 0.2 --fibre-modulus 7e6 --B 4 --lambda1 1.05 --fibre-radius 30 --side 300 \
    --tol 1e-8 --load-steps 2 --perturb 0.01 --perturb-seed 3 --output s.sol) || exit 1
same a.pts "fn-generate --run s1_d20's points"
same a.net "fn-generate --run s1_d20's network"
same c.net "fn-generate --run s1_d20_Cdelaunay"
same p.net "fn-generate --run s1_d20_p2_bcper (the periodic box of p)"
same r.net "fn-prestretch --run s1_d20_p2_bcper_T1_N2"
untimed A s.sol && untimed B s.sol
same s.sol.untimed "fn-solve --run $solve (time fields aside)"
cp A/r.net ar.net && cp A/a.net a.net

expect 2 "^fn-solve: --run: run 's1_G110_q7': 'q7' is no field of a run" -- "$BIN/fn-solve" --network ar.net --run s1_G110_q7 --output q.sol
expect 2 "^fn-generate: --run: run 's1_s2': the field s given twice$" -- "$BIN/fn-generate" --run s1_s2 --points q.pts --output q.net
expect 2 "^fn-generate: --run: the run 's1_d20' sets --seed \(1\), which is given as well$" -- "$BIN/fn-generate" --run s1_d20 --seed 2 --points q.pts --output q.net
expect 2 "^fn-prestretch: --run: the run 's1_d20_p2' sets --stretch \(2\), which is given as well$" -- "$BIN/fn-prestretch" --input a.net --run s1_d20_p2 --stretch 3 --output q.net
expect 2 "^fn-generate: --run: the run 's1_d20_p2_bcper' sets --periodic \(2\), which is given as well$" -- "$BIN/fn-generate" --run s1_d20_p2_bcper --periodic 3 --points q.pts --output q.net
expect 2 "^fn-generate: --run: run 's1_d20_bcper': bcper without p" -- "$BIN/fn-generate" --run s1_d20_bcper --points q.pts --output q.net
expect 2 "^fn-solve: --tol: must be in " -- "$BIN/fn-solve" --network ar.net --run s1_G110_t2 --output q.sol
expect 2 "^fn-solve: --run: the run 's1_G110_a0x1': .*perturb" -- "$BIN/fn-solve" --network ar.net --run s1_G110_a0x1 --output q.sol
if ls q.* >/dev/null 2>&1; then fail "a refused run left $(ls q.*)"; else pass; fi

[ $fails -eq 0 ] && echo "run_key: $passes checks passed (each tool's files from a run's name the same as from its options; the refusals one line, exit 2, no output)"
exit $((fails > 0))
