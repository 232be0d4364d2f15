#!/bin/bash
# Thread and ordering control of the CHOLMOD backend (fn-solve --threads, --ordering) and its
# loading on demand: a small solve (Eigen's LDL^T) never loads CHOLMOD's chain; a CHOLMOD solve
# uses the threads chosen (--threads N exactly; auto: at most SLURM_CPUS_PER_TASK, 1 under make
# -j, else OMP_THREAD_LIMIT, else every core, and one for a factorisation as small as these),
# CHOLMOD's parallel regions run in the plugin, not through libgomp, and the answer depends
# neither on the threads nor on the ordering (to 1e-9); the multigrid plugin (hypre, MPI) is
# loaded by the solves that ask for it alone; a plugin missing is one line, not an abort.
# Usage: threads.sh BIN_DIR
set -u
BIN=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
pass=0 failed=0
ok() { pass=$((pass + 1)); }
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
cd "$W"
"$BIN/fn-generate" --seed 4 --density 60 --points p.pts --output raw.net && "$BIN/fn-prestretch" --input raw.net --stretch 2.5 --output rve.net || exit 1
check() {  # WANT ENV... -- ARGS...
  local want=$1; shift
  local envs=() args=()
  while [ "$1" != -- ]; do envs+=("$1"); shift; done; shift; args=("$@")
  local got
  got=$(env -u MAKEFLAGS -u SLURM_CPUS_PER_TASK -u OMP_THREAD_LIMIT "${envs[@]}" "$BIN/fn-solve" --network rve.net --G 110 --verbose \
        --output "t$pass$failed.sol" "${args[@]}" 2>&1 >/dev/null | grep '^factorisation:' | sed 's/\(thread(s) of at most [0-9]*\).*/\1/')
  if [ "$got" = "factorisation: $want" ]; then ok; else fail "${envs[*]} ${args[*]}: '$got', want '$want'"; fi
}
check "Eigen simplicial LDL^T, 1 thread(s) of at most 1" -- --threads 2
check "CHOLMOD supernodal LL^T, 1 thread(s) of at most 1" -- --factorisation cholmod --threads 1
check "CHOLMOD supernodal LL^T, 2 thread(s) of at most 2" -- --factorisation cholmod --threads 2
check "CHOLMOD supernodal LL^T, 1 thread(s) of at most 3" OMP_THREAD_LIMIT=3 -- --factorisation cholmod
check "CHOLMOD supernodal LL^T, 1 thread(s) of at most 1" "MAKEFLAGS= -j2 --jobserver-auth=3,4" OMP_THREAD_LIMIT=3 -- --factorisation cholmod
check "CHOLMOD supernodal LL^T, 1 thread(s) of at most 2" SLURM_CPUS_PER_TASK=2 -- --factorisation cholmod
check "CHOLMOD supernodal LL^T, 2 thread(s) of at most 2" OMP_THREAD_LIMIT=3 -- --factorisation cholmod --threads 2
# The answer is the same with 1 and 2 threads and with each ordering (CHOLMOD reuses its factor
# here, --reuse-factor auto), and with the LDL^T on the same path (CHOLMOD factorising every step,
# as the LDL^T does: the kept factor's own answers are tests/test_krylov.cpp's); the fields that
# say how it was found aside (the factorisation's facts and counts).
"$BIN/fn-solve" --network rve.net --G 110 --factorisation cholmod --threads 1 --output c1.sol &&
"$BIN/fn-solve" --network rve.net --G 110 --factorisation cholmod --threads 2 --output c2.sol &&
"$BIN/fn-solve" --network rve.net --G 110 --factorisation cholmod --threads 1 --reuse-factor off --output c0.sol &&
"$BIN/fn-solve" --network rve.net --G 110 --factorisation ldlt --output l.sol || fail "a solve failed"
"$BIN/fn-solve" --network rve.net --G 110 --factorisation cholmod --ordering metis --output m.sol &&
"$BIN/fn-solve" --network rve.net --G 110 --factorisation cholmod --ordering amd --output a.sol || fail "a solve failed"
for p in c1:c2 c1:m c1:a c0:l; do
  if "$BIN/fn-report" diff-fields "${p%:*}.sol" "${p#*:}.sol" --skip 'time_*,factorisation*,factor_nonzeros,flops_per_factorisation,cg_iterations,reused_steps,ordering,factor_reuse' \
      --rtol 1e-9 --atol 1e-12 --output - >diff.txt 2>&1; then ok
  else fail "${p%:*}.sol and ${p#*:}.sol differ beyond 1e-9: $(head -n 3 diff.txt)"; fi
done
# Loaded on demand: a small solve maps no CHOLMOD library; a CHOLMOD solve does.
n=$(LD_DEBUG=files "$BIN/fn-solve" --network rve.net --G 110 --output s.sol 2>&1 | grep -c 'file=.*cholmod')
[ "$n" -eq 0 ] && ok || fail "a small solve loaded CHOLMOD ($n)"
n=$(LD_DEBUG=files "$BIN/fn-solve" --network rve.net --G 110 --factorisation cholmod --output s.sol 2>&1 | grep -c 'file=.*libcholmod')
[ "$n" -gt 0 ] && ok || fail "a CHOLMOD solve did not load libcholmod"
# The multigrid plugin likewise: no other solve (a CHOLMOD one included) maps hypre or MPI; a
# solve preconditioned by it does, and reaches the same equilibrium (G > 0: it is unique).
for args in "--factorisation ldlt" "--factorisation cholmod" "--step truncated-cg --preconditioner ichol"; do
  n=$(LD_DEBUG=files "$BIN/fn-solve" --network rve.net --G 110 $args --output s.sol 2>&1 | grep -c 'file=.*\(libHYPRE\|libmpi\)')
  [ "$n" -eq 0 ] && ok || fail "a solve without multigrid ($args) loaded hypre or MPI ($n)"
done
maps=$(LD_DEBUG=files "$BIN/fn-solve" --network rve.net --G 110 --step regularised-cg --preconditioner amg --output g.sol 2>&1)
grep -q 'file=.*libHYPRE' <<<"$maps" && grep -q 'file=.*libmpi' <<<"$maps" && ok || fail "a multigrid solve did not load libHYPRE and libmpi"
"$BIN/fn-report" diff-fields l.sol g.sol --fields lambda2,lambda3,poisson,sigma_tot_11_Pa --rtol 1e-9 --output - >diff.txt 2>&1 && ok ||
  fail "the multigrid solve's answer differs from the direct one's: $(head -n 3 diff.txt)"
# CHOLMOD's parallel regions run serially in the plugin (cholmod_backend.cpp): libcholmod's
# GOMP_parallel binds to the plugin's, not to libgomp's (whose team of one costs a system call).
b=$(LD_DEBUG=bindings "$BIN/fn-solve" --network rve.net --G 110 --factorisation cholmod --output s.sol 2>&1 | grep "normal symbol \`GOMP_parallel" | head -n 1)
[[ "$b" == *libcholmod*"to "*libfibnet_cholmod.so* ]] && ok || fail "GOMP_parallel is not the plugin's: '$b'"
check_bad() { "$BIN/fn-solve" --network rve.net --output x.sol --threads "$1" 2>&1 | grep -q -- "--threads: must be auto or an integer" && [ ! -e x.sol ] && ok || fail "--threads $1 accepted"; }
check_bad 0; check_bad two; check_bad 2x
# The ordering: CHOLMOD's nested dissection for this small system under auto, the one asked for
# otherwise, in the solution's fields.
facts() { "$BIN/fn-report" fields "$1" --fields factorisation,factorisation_threads,ordering --output - | tr '\n' ' '; }
[ "$(facts c1.sol)" = "cholmod 1 nesdis " ] && ok || fail "c1.sol: not cholmod, 1 thread, NESDIS: $(facts c1.sol)"
[[ "$(facts m.sol)" =~ ^cholmod\ [0-9]+\ metis\ $ ]] && ok || fail "m.sol: no METIS ordering: $(facts m.sol)"
[[ "$(facts a.sol)" =~ ^cholmod\ [0-9]+\ amd\ $ ]] && ok || fail "a.sol: no AMD ordering: $(facts a.sol)"
"$BIN/fn-solve" --network rve.net --output x.sol --factorisation cholmod --ordering colamd 2>&1 | grep -q -- "--ordering: must be auto, amd, metis or nesdis" &&
  [ ! -e x.sol ] && ok || fail "--ordering colamd accepted"
# A plugin that is not beside the tool: one line naming it, exit 1, no output (a copy of fn-solve
# alone; the exception was raised inside std::call_once, and unwinding through it aborted the
# process, exit 134, without a word).
mkdir alone && cp "$BIN/fn-solve" alone/
for asked in "--factorisation cholmod:libfibnet_cholmod.so" "--step regularised-cg --preconditioner amg:libfibnet_hypre.so"; do
  alone/fn-solve --network rve.net --G 110 ${asked%%:*} --output alone.sol 2>alone.err
  code=$?
  if [ $code -eq 1 ] && [ "$(wc -l <alone.err)" -eq 1 ] && grep -q "could not be loaded: cannot load ${asked#*:}" alone.err && [ ! -e alone.sol ]; then ok
  else fail "${asked%%:*} without its plugin: exit $code, $(head -c 300 alone.err)"; fi
done
echo "threads: $pass passed, $failed failed"
[ $failed -eq 0 ]
