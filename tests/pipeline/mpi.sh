#!/bin/bash
# The multigrid preconditioner on several MPI ranks (mpirun -np 2 fn-solve ... --preconditioner
# amg; src/solver/hypre_backend.cpp): the same equilibrium as on one rank and as the direct step
# (G > 0: it is unique), on a clipped and a periodic network, both multigrid forms and both CG
# steps; the solution's header says it ran on 2 ranks, one rank's says nothing; rank 1 writes
# and prints nothing; a solve that cannot share its work (the direct step, or another
# preconditioner) started on 2 ranks is refused by each rank in one line, exit 2, no output;
# and a failing solve on 2 ranks ends with its own exit and message, not a hang.
# Usage: mpi.sh BIN_DIR
set -u
BIN=$1
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail
command -v mpirun >/dev/null || { echo "FAIL: no mpirun (openmpi-bin: pipeline/install-deps.sh test)"; exit 1; }
# (Open MPI refuses root without these; CI runs as root. --oversubscribe: 2 ranks on any core count.)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpi2() { timeout 120 mpirun -np 2 "$@"; }
# (the clipped network is the paper's network 1, seed 1 at density 120; the periodic one smaller)
"$BIN/fn-generate" --seed 1 --density 120 --points p.pts --output raw.net && "$BIN/fn-prestretch" --input raw.net --stretch 2.5 --output rve.net &&
  "$BIN/fn-generate" --seed 4 --density 60 --periodic 2.5 --points pp.pts --output rawp.net &&
  "$BIN/fn-prestretch" --input rawp.net --stretch 2.5 --output per.net || exit 1
answer=lambda2,lambda3,poisson,sigma_tot_11_Pa,energy,mean_fibre_stretch
for net in rve per; do
  "$BIN/fn-solve" --network $net.net --G 110 --output ${net}_direct.sol || fail "$net: the direct solve failed"
  for path in "regularised-cg amg" "regularised-cg amg-scalar" "truncated-cg amg"; do
    step=${path% *} pre=${path#* } tag=${net}_${step}_$pre
    "$BIN/fn-solve" --network $net.net --G 110 --step $step --preconditioner $pre --output ${tag}_1.sol || fail "$tag: one rank failed"
    mpi2 "$BIN/fn-solve" --network $net.net --G 110 --step $step --preconditioner $pre --verbose --output ${tag}_2.sol 2>${tag}_2.err ||
      fail "$tag: 2 ranks failed: $(tail -n 3 ${tag}_2.err)"
    for other in ${tag}_1 ${net}_direct; do
      "$BIN/fn-report" diff-fields $other.sol ${tag}_2.sol --fields $answer --rtol 1e-9 --atol 1e-12 --output - >diff.txt 2>&1 && pass ||
        fail "$tag: 2 ranks' answer differs from $other's: $(head -n 3 diff.txt)"
    done
    grep -qx '# mpi_ranks = 2' ${tag}_2.sol && pass || fail "$tag: the 2-rank solution's header does not say 2 ranks"
    ! grep -q mpi_ranks ${tag}_1.sol && pass || fail "$tag: a one-rank solution names ranks"
    [ "$(grep -c '^multigrid: hypre.s BoomerAMG on 2 MPI ranks' ${tag}_2.err)" -eq 1 ] && pass || fail "$tag: the trace's rank line is not there once"
  done
done
# The V-cycle itself on 2 ranks: test_preconditioner's checks (every kind symmetric and positive
# on the Laplacian and a network's H+ + mu S; multigrid's iterations that do not grow with the
# grid; the systems form in fewer than half the scalar one's) with the hierarchy shared.
# (BIN is the build's stage, where the unit tests are built beside the tools)
mpi2 --output-filename tp "$BIN/test_preconditioner" --gtest_filter='*Symmetric*:*Laplacian*:*Systems*' >/dev/null 2>&1 &&
  [ "$(grep -c 'OK \]' tp/1/rank.0/stdout)" -eq 3 ] && pass || fail "test_preconditioner on 2 ranks: $(grep -m 3 -i 'fail' tp/1/rank.0/stdout 2>&1)"
# Only rank 0 writes: every output of the 2-rank solve (the solution, its state, its outcome) is
# one file, nothing else in the folder (a stray temporary of rank 1 would be), and rank 1 printed
# nothing, with --verbose (mpirun --output-filename: each rank's streams apart; a rank 1 that
# went on to the end of the solve would print the trace and write the same names).
mkdir only && mpi2 --output-filename logs "$BIN/fn-solve" --network rve.net --G 110 --step regularised-cg --preconditioner amg --output only/a.sol \
  --state only/a.state --outcome only/a.out --verbose 2>/dev/null || fail "the 2-rank solve with every output failed"
[ "$(ls -A only | tr '\n' ' ')" = "a.out a.sol a.state " ] && pass || fail "the 2-rank solve wrote: $(ls -A only | tr '\n' ' ')"
[ -s logs/1/rank.0/stderr ] && [ ! -s logs/1/rank.1/stderr ] && [ ! -s logs/1/rank.1/stdout ] && pass ||
  fail "rank 0 traced nothing, or rank 1 printed: $(head -c 200 logs/1/rank.1/stderr 2>&1)"
# A solve that would run once per rank (the baseline linear solver ignores the preconditioner):
# refused by each rank in one line, before anything is written. Each rank's stderr is read apart
# (mpirun --output-filename): on one stream the two ranks' lines can interleave mid-line. mpirun
# may stop rank 1 before it prints: a rank prints the refusal alone, or nothing.
refusal='fn-solve: started as one of 2 MPI ranks: only the multigrid preconditioner runs on more than one'
for args in "" "--step regularised-cg --preconditioner factor" "--step truncated-cg --preconditioner ichol" \
    "--step regularised-cg --preconditioner amg --linear-solver pcg"; do
  rm -rf refused && mpi2 --output-filename refused "$BIN/fn-solve" --network rve.net --G 110 $args --output r.sol >/dev/null 2>&1
  code=$? refusals=0 other=
  for k in 0 1; do
    e=refused/1/rank.$k/stderr
    [ -s "$e" ] || continue
    if [ "$(wc -l <"$e")" -eq 1 ] && grep -q "^$refusal" "$e"; then refusals=$((refusals + 1)); else other="$other rank $k: $(head -c 200 "$e")"; fi
  done
  if [ $code -eq 2 ] && [ "$refusals" -ge 1 ] && [ -z "$other" ] && [ ! -e r.sol ]; then pass
  else fail "2 ranks with '$args': exit $code, $refusals refusals,$other"; fi
done
# A solve that fails (too few iterations to converge) on 2 ranks: exit 1 with the solver's reason,
# no solution, and rank 1 released (mpirun returns: timeout would give 124).
mpi2 "$BIN/fn-solve" --network rve.net --G 110 --step regularised-cg --preconditioner amg --max-iterations 1 --output f.sol 2>f.err
code=$?
[ $code -eq 1 ] && [ ! -e f.sol ] && grep -q '^fn-solve: ' f.err && pass || fail "a failing 2-rank solve: exit $code, $(head -c 300 f.err)"
echo "mpi: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
