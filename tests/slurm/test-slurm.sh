#!/bin/bash
# The study on Slurm, tested on a one-host cluster that this script starts and stops
# (pipeline/slurm-cluster.sh; every file of it in a scratch folder). The reduced reproduction
# (2 networks, a 3 x 3 sweep, every figure and table) is run three ways:
#   local   make -j2 (RUN empty)
#   srun    make -j8 RUN='srun -N1 -n1 -c1': a step per solve, 8 at once, so that jobs queue
#   array   make array ARRAY_CHUNK=4: the solves as one job array, 4 solves per task (6 tasks,
#           3 waves on 2 cores); and array12, 12 per task (one task per core)
# and checked: every file of each Slurm run equals the local one (wall-clock time_ fields, the
# run-time row and the slurm_job header aside); every solution names the Slurm job that made it
# (a step of a job for srun, an array task for array). Then a solve killed by scancel leaves no
# target and no temporary, and a rerun completes. Prints the wall times and the per-solve
# overhead of each mode. Usage: test-slurm.sh REPO_ROOT (as root).
set -eu
ROOT=$(realpath "$1")
W=$(mktemp -d /tmp/fibnet-slurm.XXXXXX)
chmod 755 "$W"  # munged's socket must be reachable through every folder above it
C=$W/cluster
trap '"$ROOT/pipeline/slurm-cluster.sh" stop "$C"; [ -n "${KEEP:-}" ] || rm -rf "$W"' EXIT
# (SWEEP_CHAIN=0: make array solves the sweep cold, its tasks run in no order; all modes alike)
ARGS=(SEEDS="1 2" SWEEP_G="1 110 1310" SWEEP_NU="0 0.25 0.49" SWEEP_CHAIN=0)
status=0 checks=0
fail() { echo "FAIL: $*"; status=1; }
now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
mk() { local out=$1; shift; make -s -C "$ROOT" OUT="$out" FIG="$out/figures" "${ARGS[@]}" "$@" >"$out.log" 2>&1 || { cat "$out.log"; return 1; }; }
nets() { mk "$1" "$1/rve/s1_d120_p2.5.net" "$1/rve/s2_d120_p2.5.net"; }

# run MODE TARGETS...: networks first (not timed), then the solves (timed), then the rest.
declare -A t_solves t_total
run() {
  local mode=$1 out=$W/$1 a b c
  shift
  mkdir -p "$out"
  a=$(now); nets "$out"; b=$(now)
  mk "$out" "$@"; c=$(now)
  mk "$out" groups sweep figures tables
  t_solves[$mode]=$(secs "$b" "$c")
  t_total[$mode]=$(secs "$a" "$(now)")
}

run local -j2 solves
n=$(find "$W/local/sol" "$W/local/fib" -name '*.sol' | wc -l)

"$ROOT/pipeline/slurm-cluster.sh" start "$C"
# shellcheck disable=SC1091
. "$C/env"
run srun -j8 RUN="srun -N1 -n1 -c1 --quiet" solves
run array ARRAY_CHUNK=4 array
run array12 ARRAY_CHUNK=12 array
# The cost of one step alone, nothing queued: ten srun steps in a row.
a=$(now); for _ in $(seq 10); do srun -N1 -n1 -c1 --quiet true; done; step=$(awk -v a="$a" -v b="$(now)" 'BEGIN { printf "%.0f", 100 * (b - a) }')

# A file without what may differ: the run's folder in paths, wall-clock times, the Slurm job.
strip() {
  case ${1##*/} in
    *.png) cat "$1"; return ;;
    comparison.md | comparison-brief.md) grep -v '^| run time' "$1" ;;
    *.md | *.svg) cat "$1" ;;
    *) "$ROOT/build/bin/fn-report" mask "$1" --output - ;;  # time_ fields, the tool version, the Slurm job
  esac | sed "s|$W/[a-z0-9]*/|OUT/|g"
}
for mode in srun array array12; do
  compared=0
  while IFS= read -r f; do
    rel=${f#"$W/local/"}
    compared=$((compared + 1))
    [ -f "$W/$mode/$rel" ] || { fail "$mode: $rel missing"; continue; }
    cmp -s <(strip "$f") <(strip "$W/$mode/$rel") || fail "$mode: $rel differs from the local run"
  done < <(find "$W/local" -type f ! -name '*.log' | sort)
  checks=$((checks + 1))
  # every solution made on the cluster, by the mode's kind of job
  pattern=$([ "$mode" = srun ] && echo '^# slurm_job = [0-9]+\.[0-9]+$' || echo '^# slurm_job = [0-9]+_[0-9]+$')
  made=$(find "$W/$mode/sol" "$W/$mode/fib" -name '*.sol' | wc -l)
  through=$(find "$W/$mode/sol" "$W/$mode/fib" -name '*.sol' -exec grep -lE "$pattern" {} + | wc -l)
  [ "$made" -eq "$n" ] && [ "$through" -eq "$n" ] || fail "$mode: $made solutions, $through made by a Slurm job ($pattern), $n expected"
  checks=$((checks + 1))
  echo "test-slurm: $mode: $compared files equal to the local run; $through of $n solutions made by Slurm jobs"
done
jobs=$(grep -ohE '^# slurm_job = [0-9]+' "$W"/srun/sol/*.sol "$W"/srun/fib/*.sol | sort -u | wc -l)
[ "$jobs" -eq "$n" ] || fail "srun: $n solves ran in $jobs jobs, not one each"

# A solve killed by Slurm leaves nothing; the rerun completes. The bare ~30,000-fibre RVE takes
# ~10 s: cancelled once its fn-solve is running.
K=$W/kill
mkdir -p "$K"
big=$K/sol/s1_d5000_p2.5_G0_nu0.1.sol
mk "$K" "$K/rve/s1_d5000_p2.5.net"
make -s -C "$ROOT" OUT="$K" RUN="srun -N1 -n1 -c1 --quiet -J fibnet-kill" "$big" >"$K.log" 2>&1 &
pid=$!
for _ in $(seq 300); do [ -n "$(squeue -h -n fibnet-kill -t R -o %i)" ] && pgrep -f "fn-solve .*$K/rve" >/dev/null && break; sleep 0.1; done
scancel -n fibnet-kill
if wait "$pid"; then fail "make succeeded although its solve was cancelled"; fi
[ ! -e "$big" ] && ! compgen -G "$big.tmp.*" >/dev/null || fail "the cancelled solve left $(ls "$K/sol")"
mk "$K" RUN="srun -N1 -n1 -c1 --quiet" "$big" && [ -s "$big" ] || fail "the rerun after scancel did not complete"
checks=$((checks + 2))

over() { awk -v a="$1" -v b="$2" -v n="$n" 'BEGIN { printf "%.1f", 1000 * (a - b) / n }'; }
echo "test-slurm: $n solves; wall time of the solves: local ${t_solves[local]} s, srun ${t_solves[srun]} s, array ${t_solves[array]} s, array12 ${t_solves[array12]} s"
echo "test-slurm: per-solve overhead against local: srun, 8 at once on 2 cores $(over "${t_solves[srun]}" "${t_solves[local]}") ms; array, 4 per task $(over "${t_solves[array]}" "${t_solves[local]}") ms; 12 per task $(over "${t_solves[array12]}" "${t_solves[local]}") ms"
echo "test-slurm: one srun step alone (srun true, 10 in a row): $step ms"
echo "test-slurm: the whole reduced reproduction: local ${t_total[local]} s, srun ${t_total[srun]} s, array ${t_total[array]} s, array12 ${t_total[array12]} s"
[ $status -eq 0 ] && echo "test-slurm: $((checks + 1)) passed, 0 failed"
exit $status
