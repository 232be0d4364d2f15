#!/bin/bash
# make bench: the benchmark tables (doc/performance.md). Prints them and writes OUT/bench/bench.txt.
#  1. per-solve wall time of the paper's group runs (BENCH_REPS repetitions each): median, min,
#     max per group, Newton iterations, and the share of time in assembly and factorisation;
#     the same solves with the baseline linear solver (Jacobi-PCG), and the ratio;
#  2. the whole paper reproduction from clean, as the README runs it, and with make -j2;
#  3. scaling: ~1e3, 1e4, 1e5 fibres, NoAg and HiAg: time and peak memory per solve, the fitted
#     exponent of time against fibres; the baseline where it finishes within BENCH_PCG_LIMIT s;
# 3b. the kept factor: the large solves (BENCH_REUSE_DENSITIES) with every step factorised and
#     with steps solved by CG preconditioned by the last factor, in turn, and their answers compared;
# 3c. NoAg by other paths (BENCH_NOAG_DENSITIES; make bench-noag only, not make bench): a
#     continuation in G, more load steps, against one load step: time, iterations, and the
#     minimum each reaches;
#  4. the CHOLMOD backend's orderings (AMD, METIS, CHOLMOD's nested dissection) side by side at
#     1e4 fibres (NoAg, HiAg) and 1e5 (HiAg): time, factorisation time, fill, flops, memory;
# 4b. the two factorisation backends (Eigen's LDL^T, CHOLMOD) on the same solves at the sizes of
#     BENCH_BACKEND_DENSITIES, around fn-solve's crossover (choose_backend): time, best of 3;
#  5. work-precision on measured seconds: the 15 group runs at each tolerance (cold) and the
#     LoAg and HiAg runs started from their nu_m = 0.05 neighbour's equilibrium (warm), R
#     repetitions; errors against the runs at 5e-12 (figures/work-precision.png);
#  6. threads under load: --threads 1 and 2 on a ~6,000-fibre network beside a busy core.
# With BENCH_BASE=REV (a git revision), that revision's fn-solve is built into OUT/bench/base and
# timed beside the current one, interleaved, in sections 1, 1b and 3 (up to 1e4 fibres): the
# before/after pairs of one run.
# Usage: bench.sh OUT [process|load|backends|reuse|noag] (run by make bench, which builds the tools and
# networks first; "process": section 1b alone, make bench-process; "load": section 6 alone, make
# bench-load; "backends": section 4b alone, make bench-backends; "reuse": 3b, make bench-reuse;
# "noag": 3c, make bench-noag, ~20 minutes).
set -eu
OUT=$1 BIN=build/bin
R=${BENCH_REPS:-5} PCG_LIMIT=${BENCH_PCG_LIMIT:-120} LIMIT=${BENCH_LIMIT:-1200}
W=$OUT/bench
# The solves of this run, kept for inspection, each section run alone in its own folder (so that
# make bench-amg does not remove make bench-million's): out/bench/solves/<section>, or all.
S=$W/solves/${2:-all}
rm -rf "$S" && mkdir -p "$S"
# The revision to compare with, built once per revision (its sources from git, not the work tree).
BASE=${BENCH_BASE:-}
if [ -n "$BASE" ]; then
  rev=$(git rev-parse --short "$BASE^{commit}") || { echo "bench: BENCH_BASE=$BASE: not a revision" >&2; exit 2; }
  if [ ! -x "$W/base/$rev/stage/fn-solve" ]; then
    echo "bench: building fn-solve at $rev (BENCH_BASE) into $W/base/$rev" >&2
    rm -rf "$W/base/$rev" && mkdir -p "$W/base/$rev/src"
    git archive "$rev" | tar -x -C "$W/base/$rev/src"
    cmake -S "$W/base/$rev/src" -B "$W/base/$rev" -DBUILD_TESTING=OFF >/dev/null
    cmake --build "$W/base/$rev" -j"$(nproc)" --target fn-solve >/dev/null
  fi
  BASE_BIN=$W/base/$rev/stage/fn-solve
fi
# The study's values, from make (mk/bench.mk's BENCH): fn-solve's flags, the groups
# (data/groups.txt, "label:G" in order of G) and their nu_m (the first has no matrix, the last the
# stiffest; the scaling and orderings take those two, the warm starts the matrix groups), the
# network's name, the seeds, the prestretch.
for v in BENCH_SOLVE_FLAGS BENCH_GROUPS BENCH_NU_M BENCH_NET BENCH_SEEDS BENCH_PRESTRETCH; do
  [ -n "${!v:-}" ] || { echo "bench.sh: $v is not set: bench.sh is run by make bench (mk/bench.mk), which gives it the values of the study" >&2; exit 2; }
done
FLAGS=$BENCH_SOLVE_FLAGS GROUP_LIST=$BENCH_GROUPS NU_M=$BENCH_NU_M NET=$BENCH_NET SEEDS=$BENCH_SEEDS PRESTRETCH=$BENCH_PRESTRETCH
BARE=${GROUP_LIST%% *} STIFFEST=${GROUP_LIST##* } MATRIX=${GROUP_LIST#* }
# That revision's fn-solve reads its own tree's model file where ours reads the repository's (the
# same model: a parameter added since, such as compression = 1, is the law it had; a value changed
# shows in the answers' comparison); another model (a variant's MODEL) is handed to both as it is.
BASE_FLAGS=$FLAGS
if [ -n "$BASE" ] && [ -f "$W/base/$rev/src/data/model.txt" ]; then
  BASE_FLAGS=${FLAGS/--config data\/model.txt/--config $W/base/$rev/src/data/model.txt}
fi
# ---- 1b. the whole process, as make runs it ------------------------------------------------------
# Wall time of each fn-solve process (bash's EPOCHREALTIME: no process of its own) over the 15
# group runs x R, each run timed twice in turn: as it is, and with CHOLMOD's chain preloaded
# (LD_PRELOAD), which is what every process paid when the tools linked CHOLMOD directly.
# Interleaved, so that the machine's load falls on both alike; medians.
process_times() {
  local chain
  chain=$(ldconfig -p | awk '/libcholmod\.so\./ { print $NF; exit }')
  : >"$W/process.txt"
  for rep in $(seq 1 "$R"); do
    for g in $GROUP_LIST; do
      for s in $SEEDS; do
        for mode in plugin linked ${BASE:+before}; do
          local pre=() solver=$BIN/fn-solve flags=$FLAGS
          [ $mode = linked ] && pre=(LD_PRELOAD="$chain")
          [ $mode = before ] && solver=$BASE_BIN flags=$BASE_FLAGS
          a=$EPOCHREALTIME
          env "${pre[@]}" "$solver" --network "$OUT/rve/s${s}_$NET.net" $flags --G "${g#*:}" --nu-m "$NU_M" --output "$S/proc.sol"
          b=$EPOCHREALTIME
          echo "$mode $a $b" >>"$W/process.txt"
        done
      done
    done
  done
  echo "## 1b. whole-process wall time per solve (15 group runs x $R, interleaved, median)"
  for mode in plugin linked ${BASE:+before}; do
    awk -v m=$mode '$1 == m { print 1000 * ($3 - $2) }' "$W/process.txt" | sort -g |
      awk -v m=$mode -v c="$chain" -v b="$BASE" '{ a[NR] = $1 } END {
        what["plugin"] = "(as built now; CHOLMOD a plugin, not loaded for these systems)"
        what["linked"] = "(as built now, with CHOLMOD'"'"'s chain loaded at start: LD_PRELOAD=" c ")"
        what["before"] = "(fn-solve at " b ", BENCH_BASE)"
        printf "%-7s %6.1f ms  %s\n", m, NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2, what[m] }'
  done
  echo
}
# ---- 6. threads under load ----------------------------------------------------------------------
# A shared machine: a ~6,000-fibre network (network 1 at seed density BENCH_LOAD_DENSITY, 1000,
# p 2.5: ~8,000 unknowns, the CHOLMOD backend), the group without a matrix, solved with --threads 1 and 2 while a busy
# loop occupies one core; each run in turn (with BENCH_BASE, that revision's fn-solve too), the
# solve time (time_solve_s), median and range over BENCH_LOAD_REPS (5) runs (fn-report timing).
threads_under_load() {
  local rve=$OUT/rve/s1_d${BENCH_LOAD_DENSITY:-1000}_p$PRESTRETCH.net reps=${BENCH_LOAD_REPS:-5} mode
  ( while :; do :; done ) &
  local busy=$!
  for rep in $(seq 1 "$reps"); do
    for mode in now ${BASE:+$rev}; do
      for t in 1 2; do
        local solver=$BIN/fn-solve flags=$FLAGS sol=$S/load_${mode}_t${t}_$rep.sol
        [ $mode = now ] || solver=$BASE_BIN flags=$BASE_FLAGS
        env -u MAKEFLAGS "$solver" --network "$rve" $flags --G "${BARE#*:}" --nu-m "$NU_M" --threads $t --label "$mode-threads$t" --output "$sol"
      done
    done
  done
  kill "$busy"
  wait "$busy" 2>/dev/null || true  # (killed: its status is 143)
  local one=$S/load_now_t1_1.sol
  echo "## 6. threads under load: network 1 at density ${BENCH_LOAD_DENSITY:-1000} ($(field fibres "$one") fibres, $(field dofs "$one") unknowns), ${BARE%:*}, beside a busy loop on one of the $(nproc) cores ($reps runs each, interleaved; a group per fn-solve and thread count)"
  # (a table per fn-solve: another revision's solutions may have other fields, and one summary
  # holds solutions of one field set)
  for mode in now ${BASE:+$rev}; do
    "$BIN/fn-summarize" --output "$W/load-$mode.tsv" "$S"/load_"${mode}"_t*.sol
    "$BIN/fn-report" timing "$W/load-$mode.tsv" --output -
  done
  echo
}
# ---- 7. a million fibres (make bench-million only) -----------------------------------------------
# The HiAg solve of network 1 at BENCH_MILLION_DENSITY (~1e6 fibres) by each path of
# BENCH_MILLION_PATHS, the network made by make before (its generation and prestretch are not
# timed here): each solve's time, iterations, factorisations, the factor's size, the process's
# peak memory (/usr/bin/time), and its answer against the first path's (energy_rel_diff,
# answer_rel_diff: as section 3b's).
million() {
  local d=${BENCH_MILLION_DENSITY:-170000}
  local rve=$OUT/rve/s1_d${d}_p$PRESTRETCH.net
  # The paths by name (as section 3d's): the default direct step, and the regularised step
  # preconditioned by multigrid by axis, whose V-cycles need no factor (the certificate's one
  # factorisation of H at the end still does), on one rank or on 2 MPI ranks (mpirun -np 2: the
  # hierarchy shared, hypre_backend.cpp; its peak is the larger rank's, rank 0's, which /usr/bin/time
  # reports for the launcher's children).
  local paths=${BENCH_MILLION_PATHS:-direct regularised-cg-amg} name flags launch
  echo "## 7. a million fibres (network 1, ${STIFFEST%:*}, density $d; one solve per path, limit $LIMIT s)"
  echo "density fibres    dofs group path                         time_s  iters  factorisations  factorise_s  nnz(L)        status      peak_MiB  energy_rel_diff  answer_rel_diff"
  local first=
  for name in $paths; do
    launch=
    case $name in
      direct) flags= ;;
      regularised-cg-amg) flags="--step regularised-cg --preconditioner amg" ;;
      regularised-cg-amg-2ranks) flags="--step regularised-cg --preconditioner amg" launch=$MPI2 ;;
      *) echo "bench: BENCH_MILLION_PATHS: no path named $name" >&2; return 2 ;;
    esac
    local sol=$S/million_d${d}_$name.sol mem
    rm -f "$sol" "$sol.out" "$sol.mem"
    /usr/bin/time -f "%M" -o "$sol.mem" timeout "$LIMIT" $launch $BIN/fn-solve --network "$rve" $FLAGS --G "${STIFFEST#*:}" --nu-m "$NU_M" $flags \
      --output "$sol" --outcome "$sol.out" >/dev/null 2>&1 || true
    mem=$(tail -n 1 "$sol.mem")
    if [ -f "$sol" ]; then
      local diffs="- -"
      if [ -z "$first" ]; then first=$sol diffs="0.00e+00 0.00e+00"; else diffs=$(answer_diffs "$first" "$sol"); fi
      printf "%7s %7s %7s %-5s %-25s %9.1f %6s  %14s  %11.1f  %-12.6g  %-10s  %8.0f  %15s  %15s\n" "$d" "$(field fibres "$sol")" "$(field dofs "$sol")" "${STIFFEST%:*}" \
        $name "$(field time_solve_s "$sol")" "$(field iterations "$sol")" "$(field factorisations "$sol")" "$(field time_factorisation_s "$sol")" \
        "$(field factor_nonzeros "$sol")" "$(field status "$sol")" "$((mem / 1024))" ${diffs% *} ${diffs#* }
    else
      printf "%7s %7s %7s %-5s %-25s  not solved: %s (peak %s MiB)\n" "$d" - - "${STIFFEST%:*}" $name \
        "$( [ -f "$sol.out" ] && field status "$sol.out" || echo "timeout or killed at $LIMIT s")" "$((mem / 1024))"
    fi
  done
  echo
}
# A path named ...-2ranks runs on 2 MPI ranks (multigrid's hierarchy shared; Open MPI refuses root
# without the first two variables, and 2 ranks on fewer cores without the third; --bind-to none:
# mpirun would bind each rank to one core, and rank 0's factorisation would have one thread).
MPI2="env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 mpirun -np 2 --bind-to none"
# ---- 6b. the thread rule --------------------------------------------------------------------------
# --threads 1, 2 and auto (at most the cores, each factorisation taking them only where it is
# large and the other cores are free: src/solver/factorisation.hpp) on the HiAg solve of network 1
# at BENCH_THREAD_DENSITIES (~1e4, 1e5 fibres), alone and beside a busy loop on one core, each
# setting in turn; solve time, the threads the last factorisation used, and auto against 1.
threads_rule() {
  echo "## 6b. the thread rule (network 1, ${STIFFEST%:*}; fn-solve --threads 1 | 2 | auto, in turn; a busy loop on one core for 'loaded')"
  echo "density fibres  load    threads  time_s  factorise_s  used  auto/1"
  for d in ${BENCH_THREAD_DENSITIES:-1700 17000}; do
    rve=$OUT/rve/s1_d${d}_p$PRESTRETCH.net
    for load in alone loaded; do
      local busy=
      if [ $load = loaded ]; then ( while :; do :; done ) & busy=$!; fi
      for t in 1 2 auto; do
        env -u MAKEFLAGS -u OMP_THREAD_LIMIT -u SLURM_CPUS_PER_TASK $BIN/fn-solve --network "$rve" $FLAGS --G "${STIFFEST#*:}" --nu-m "$NU_M" \
          --threads $t --output "$S/thr_d${d}_${load}_$t.sol" >/dev/null 2>&1
      done
      if [ -n "$busy" ]; then kill "$busy"; wait "$busy" 2>/dev/null || true; fi
      for t in 1 2 auto; do
        sol=$S/thr_d${d}_${load}_$t.sol
        ratio=-
        [ $t = auto ] && ratio=$(awk -v a="$(field time_solve_s "$sol")" -v b="$(field time_solve_s "$S/thr_d${d}_${load}_1.sol")" 'BEGIN { printf "%.2f", a / b }')
        printf "%7s %6s  %-7s %-7s %7.2f %11.2f  %4s  %s\n" "$d" "$(field fibres "$sol")" $load $t "$(field time_solve_s "$sol")" \
          "$(field time_factorisation_s "$sol")" "$(field factorisation_threads "$sol")" "$ratio"
      done
    done
  done
  echo
}
# ---- 1c. the answers against BENCH_BASE (make bench-answers) -------------------------------------
# Every group run (the seeds x the groups, the paper's networks) and network 1 at
# BENCH_ANSWER_DENSITIES with each matrix group, solved by fn-solve now and by BENCH_BASE's: each
# answer's differences (answer_diffs), the iterations of both, and whether the answer is the same
# (lambda2, lambda3, poisson, energy, sigma_tot_11_Pa and mean_fibre_stretch within 1e-9
# relative, 1e-12 absolute: fn-report diff-fields; the iterations apart, a path and not an answer).
answers() {
  [ -n "$BASE" ] || { echo "bench: make bench-answers compares with a revision: give BENCH_BASE" >&2; exit 2; }
  local densities=${BENCH_ANSWER_DENSITIES:-1700 17000} same=0 all=0
  echo "## 1c. the answers against fn-solve at $rev (BENCH_BASE): the group runs, and network 1 at densities $densities with a matrix"
  echo "density seed group  iters_before  iters_now  energy_rel_diff  answer_rel_diff  same"
  local runs=() s g d
  for s in $SEEDS; do for g in $GROUP_LIST; do runs+=("${NET%%_*}|$s|${g%:*}|${g#*:}|$OUT/rve/s${s}_$NET.net"); done; done
  for d in $densities; do for g in $MATRIX; do runs+=("d$d|1|${g%:*}|${g#*:}|$OUT/rve/s1_d${d}_p$PRESTRETCH.net"); done; done
  local r G rve
  for r in "${runs[@]}"; do
    IFS='|' read -r d s g G rve <<<"$r"
    local a=$S/ans_${d}_s${s}_${g}_before.sol b=$S/ans_${d}_s${s}_${g}_now.sol ok=no
    $BASE_BIN --network "$rve" $BASE_FLAGS --G "$G" --nu-m "$NU_M" --output "$a" >/dev/null 2>&1 || { echo "bench: $rev's fn-solve failed on $rve at G $G" >&2; exit 1; }
    $BIN/fn-solve --network "$rve" $FLAGS --G "$G" --nu-m "$NU_M" --output "$b" >/dev/null 2>&1 || { echo "bench: fn-solve failed on $rve at G $G" >&2; exit 1; }
    $BIN/fn-report diff-fields "$a" "$b" --fields lambda2,lambda3,poisson,energy,sigma_tot_11_Pa,mean_fibre_stretch \
      --rtol 1e-9 --atol 1e-12 --output - >/dev/null 2>&1 && ok=yes && same=$((same + 1))
    all=$((all + 1))
    local diffs
    diffs=$(answer_diffs "$a" "$b")
    printf "%7s %4s %-5s %13s %10s %16s %16s  %s\n" "${d#d}" "$s" "$g" "$(field iterations "$a")" "$(field iterations "$b")" "${diffs% *}" "${diffs#* }" $ok
  done
  echo "the same answer in $same of the $all runs"
  echo
}
field() { "$BIN/fn-report" fields "$2" --fields "$1" --output -; }  # FIELD FILE: a solution's field, as fn-report reads it
# answer_diffs A B: B's answer against A's: the energy (B - A, relative) and the largest relative
# difference of lambda_2, lambda_3, J, Poisson's ratio and sigma^tot_11 (sections 3b, 3c).
# The fields read by fn-report (a solution's reader), the arithmetic in awk.
ANSWER_FIELDS=energy,lambda2,lambda3,J,poisson,sigma_tot_11_Pa
answer_diffs() {
  paste <(tr , '\n' <<<"$ANSWER_FIELDS") <(field "$ANSWER_FIELDS" "$1") <(field "$ANSWER_FIELDS" "$2") | awk '
      { d = ($3 - $2) / ($2 == 0 ? 1 : ($2 < 0 ? -$2 : $2))
        if ($1 == "energy") e = d; else { d = d < 0 ? -d : d; if (d > a) a = d } }
      END { printf "%.2e %.2e", e, a }'
}
# The header of a bench's output (a report, read by no tool but fn-report text): the machine, the
# date, the solver's version.
header() {
  echo "# machine = $(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo), $(lscpu | awk -F: '/Model name/ { gsub(/^ +/, "", $2); print $2; exit }')"
  echo "# date = $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "# version = $($BIN/fn-solve --version), the tree at $(git describe --always --dirty)${BASE:+, before = $BASE}"
  echo "# tools = $(tools_id)"
  echo
}
# The sources the tools are built from (src/ and the build's CMakeLists.txt; make rebuilds the
# tools from them before any bench target runs): blocks with the same id, of whatever commits,
# timed the same tools.
tools_id() {
  local id
  id=$(git ls-tree HEAD src CMakeLists.txt | git hash-object --stdin | cut -c1-12)
  [ -z "$(git status --porcelain -- src CMakeLists.txt)" ] || id="$id-dirty"
  echo "sources $id (src/ and CMakeLists.txt)"
}
# ---- 4b. backends ---------------------------------------------------------------------------------
# fn-solve --factorisation auto takes the LDL^T below a size and CHOLMOD above it: both on the same
# solves around that size, each the best of 3 (the least disturbed by the machine's other load).
best_time() {  # best_time SOL ARGS...: the least time_solve_s of 3 solves
  local sol=$1 b=
  shift
  for _ in 1 2 3; do
    timeout "$LIMIT" $BIN/fn-solve "$@" --output "$sol" >/dev/null 2>&1 || { echo -; return; }
    b=$(awk -v t="$(field time_solve_s "$sol")" -v b="$b" 'BEGIN { print (b == "" || t < b) ? t : b }')
  done
  printf "%.4f" "$b"
}
backends() {
  echo "## 4b. the two backends on the same solves (network 1, fn-solve --factorisation ldlt | cholmod; best of 3); auto: the one fn-solve chooses by size"
  echo "density fibres   dofs group  ldlt_s     cholmod_s  ldlt/cholmod  auto"
  for d in ${BENCH_BACKEND_DENSITIES:-20 120 400 800 1000 1700}; do
    rve=$OUT/rve/s1_d${d}_p$PRESTRETCH.net
    for g in $BARE $STIFFEST; do
      args=(--network "$rve" $FLAGS --G "${g#*:}" --nu-m "$NU_M")
      tl=$(best_time "$S/backend_d${d}_${g%:*}_ldlt.sol" "${args[@]}" --factorisation ldlt)
      tc=$(best_time "$S/backend_d${d}_${g%:*}_cholmod.sol" "${args[@]}" --factorisation cholmod)
      $BIN/fn-solve "${args[@]}" --output "$S/backend_d${d}_${g%:*}_auto.sol" >/dev/null 2>&1 || true
      sol=$S/backend_d${d}_${g%:*}_auto.sol
      ratio=$(awk -v a="$tl" -v b="$tc" 'BEGIN { if (a == "-" || b == "-" || b == 0) print "-"; else printf "%.2f", a / b }')
      printf "%7s %6s %6s %-5s  %-9s  %-9s  %-12s  %s\n" "$d" "$(field fibres "$sol")" "$(field dofs "$sol")" "${g%:*}" "$tl" "$tc" "$ratio" "$(field factorisation "$sol")"
    done
  done
  echo
}
# ---- 3b. the kept factor ---------------------------------------------------------------------------
# The same large solves with every Newton step factorised (--reuse-factor off, as before) and with
# steps solved by conjugate gradients preconditioned by the last factor (on), in turn; each pair's
# answers compared: the energy (on - off, relative: NoAg minima are not unique) and the largest
# relative difference of lambda_2, lambda_3, J, Poisson's ratio and sigma^tot_11.
reuse() {
  echo "## 3b. the kept factor (network 1, fn-solve --reuse-factor off | on; auto: on where the backend is CHOLMOD and G > 0)"
  echo "density fibres group reuse   time_s  iters  factorisations  reused  cg_iters  status      energy_rel_diff  answer_rel_diff  off/on"
  for d in ${BENCH_REUSE_DENSITIES:-1700 17000}; do
    rve=$OUT/rve/s1_d${d}_p$PRESTRETCH.net
    for g in $BARE $STIFFEST; do
      for m in off on; do
        # (section 3's solve of this network and group, where its default was this mode: not again)
        scale=$S/scale_d${d}_${g%:*}.sol
        if [ -f "$scale" ] && [ "$(field factor_reuse "$scale")" = $m ]; then cp "$scale" "$S/reuse_d${d}_${g%:*}_$m.sol"; continue; fi
        timeout "$LIMIT" $BIN/fn-solve --network "$rve" $FLAGS --G "${g#*:}" --nu-m "$NU_M" --reuse-factor $m \
          --output "$S/reuse_d${d}_${g%:*}_$m.sol" >/dev/null 2>&1 || true
      done
      off=$S/reuse_d${d}_${g%:*}_off.sol on=$S/reuse_d${d}_${g%:*}_on.sol
      for m in off on; do
        sol=$S/reuse_d${d}_${g%:*}_$m.sol
        [ -f "$sol" ] || { printf "%7s %6s %-5s %-5s  >%s (not finished)\n" "$d" - "${g%:*}" $m "$LIMIT"; continue; }
        diffs=$(answer_diffs "$off" "$sol" 2>/dev/null)
        ratio=-
        [ $m = on ] && [ -f "$off" ] && ratio=$(awk -v a="$(field time_solve_s "$off")" -v b="$(field time_solve_s "$sol")" 'BEGIN { printf "%.2f", a / b }')
        printf "%7s %6s %-5s %-5s %8.3f %6s  %14s  %6s  %8s  %-10s  %15s  %15s  %s\n" "$d" "$(field fibres "$sol")" "${g%:*}" $m \
          "$(field time_solve_s "$sol")" "$(field iterations "$sol")" "$(field factorisations "$sol")" "$(field reused_steps "$sol")" \
          "$(field cg_iterations "$sol")" "$(field status "$sol")" "${diffs% *}" "${diffs#* }" "$ratio"
      done
    done
  done
  echo
}
# ---- 3d. the steps ------------------------------------------------------------------------------
# Each step strategy (fn-solve --step, --step-matrix, --preconditioner; src/solver/trust_region.hpp)
# on the same solves: network 1 at BENCH_STEP_DENSITIES (~1e3, 1e4, 1e5 fibres), NoAg, LoAg and
# HiAg, clipped and periodic (its _bcper network). Per solve: time (time_solve_s), iterations,
# factorisations and those that failed (not positive definite), conjugate gradient iterations,
# status, and the energy against the default path's (relative: NoAg's minima are not unique, a
# lower energy a deeper minimum). A path more than BENCH_STEP_SKIP (5) times slower than the
# default at the size below (or that did not converge there) is not run at the next: it would
# not end within BENCH_STEP_LIMIT (300 s) either; its row says so. BENCH_STEP_PATHS names the
# paths to run (by default all but multigrid's three, which make bench-amg runs; direct always, the
# reference), BENCH_STEP_GROUPS the groups (all), BENCH_STEP_BCS the boundaries (clipped periodic).
steps() {
  local all="direct:--step=direct direct-convex:--step-matrix=convex regularised-cg:--step=regularised-cg regularised-cg-amg:--step=regularised-cg,--preconditioner=amg
    regularised-cg-amg-scalar:--step=regularised-cg,--preconditioner=amg-scalar truncated-cg:--step=truncated-cg truncated-cg-ichol:--step=truncated-cg,--preconditioner=ichol truncated-cg-amg:--step=truncated-cg,--preconditioner=amg
    regularised-cg-amg-2ranks:--step=regularised-cg,--preconditioner=amg"
  # (by name, direct first: every row's reference; by default all but multigrid's, make bench-amg's)
  local paths= p
  for n in direct ${BENCH_STEP_PATHS:-direct-convex regularised-cg truncated-cg truncated-cg-ichol}; do
    p=$(printf '%s\n' $all | grep "^$n:") || { echo "bench: BENCH_STEP_PATHS: no path named $n" >&2; return 2; }
    [[ " $paths " == *" $p "* ]] || paths="$paths $p"
  done
  local limit=${BENCH_STEP_LIMIT:-300} skip=${BENCH_STEP_SKIP:-5}
  local shown=; for p in $paths; do shown="$shown ${p%%:*}"; done
  echo "## 3d. the steps (network 1; paths:$shown; fn-solve --step, --step-matrix, --preconditioner; limit $limit s)"
  echo "density bc        fibres group path                       time_s  iters  factorisations  failed  cg_iters  status          energy_rel_diff  default/path  peak_MiB"
  declare -A slow=()
  for d in ${BENCH_STEP_DENSITIES:-170 1700 17000}; do
    for bc in ${BENCH_STEP_BCS:-clipped periodic}; do
      suffix=; [ $bc = periodic ] && suffix=_bcper
      rve=$OUT/rve/s1_d${d}_p$PRESTRETCH$suffix.net
      for g in $GROUP_LIST; do
        [ -n "${BENCH_STEP_GROUPS:-}" ] && [[ " $BENCH_STEP_GROUPS " != *" ${g%:*} "* ]] && continue
        ref=$S/step_d${d}_${bc}_${g%:*}_direct.sol
        for p in $paths; do
          name=${p%%:*} flags=${p#*:} flags=${flags//,/ } flags=${flags//=/ } launch=
          [[ $name == *-2ranks ]] && launch=$MPI2
          sol=$S/step_d${d}_${bc}_${g%:*}_$name.sol
          if [ -n "${slow[$bc:${g%:*}:$name]:-}" ]; then
            printf "%7s %-9s %6s %-5s %-25s  (not run: %s at the size below)\n" "$d" $bc - "${g%:*}" $name "${slow[$bc:${g%:*}:$name]}"
            continue
          fi
          rm -f "$sol" "$sol.out" "$sol.mem"  # (.mem: its peak resident memory, from /usr/bin/time: no solution records it)
          /usr/bin/time -f %M -o "$sol.mem" timeout "$limit" $launch $BIN/fn-solve --network "$rve" $FLAGS --G "${g#*:}" --nu-m "$NU_M" $flags --output "$sol" --outcome "$sol.out" >/dev/null 2>&1 || true
          local rec=$sol; [ -f "$sol" ] || rec=$sol.out
          if [ ! -f "$rec" ]; then
            printf "%7s %-9s %6s %-5s %-25s  >%s s (not finished)\n" "$d" $bc - "${g%:*}" $name "$limit"
            slow[$bc:${g%:*}:$name]=">$limit s"
            continue
          fi
          diffs=- ratio=-
          if [ -f "$sol" ] && [ -f "$ref" ]; then
            diffs=$(answer_diffs "$ref" "$sol") diffs=${diffs% *}
            local t_ref t_sol
            t_ref=$(field time_solve_s "$ref") t_sol=$(field time_solve_s "$sol")
            ratio=$(awk -v a="$t_ref" -v b="$t_sol" 'BEGIN { printf "%.2f", a / b }')
            awk -v r="$ratio" -v k="$skip" 'BEGIN { exit !(r < 1 / k) }' &&
              slow[$bc:${g%:*}:$name]="$(awk -v a="$t_ref" -v b="$t_sol" 'BEGIN { printf "%.1fx the default'"'"'s time", b / a }')"
          elif [ ! -f "$sol" ]; then
            slow[$bc:${g%:*}:$name]=$(field status "$rec")
          fi
          mem=-; [ -s "$sol.mem" ] && mem=$(( $(tail -n 1 "$sol.mem") / 1024 ))
          # An outcome (a solve that did not converge) records no network or factorisation counts.
          local fibres=- nf=- failed=- cg=-
          [ "$rec" = "$sol" ] && read -r fibres nf failed cg <<<"$(field fibres,factorisations,not_positive_definite,cg_iterations "$sol" | tr '\n' ' ')"
          printf "%7s %-9s %6s %-5s %-25s %7.3f %6s  %14s  %6s  %8s  %-14s  %15s  %12s  %8s\n" "$d" $bc "$fibres" "${g%:*}" $name \
            "$(field time_solve_s "$rec")" "$(field iterations "$rec")" "$nf" "$failed" "$cg" "$(field status "$rec")" "$diffs" "$ratio" "$mem"
        done
      done
    done
  done
  echo
}
# ---- 3c. NoAg by other paths ------------------------------------------------------------------
# The NoAg solve (G = 0) reached by other paths than one load step from the reference: a
# continuation in G (solved at the stiffest group's G, then from that equilibrium at each lower G
# in turn down to 0, fn-solve --initial) and more load steps. Each method's time (the solves' own
# time_solve_s: process start and files not counted), Newton iterations and factorisations are
# summed over its solves, and given for its last solve alone, the one at G = 0 (the _G0 columns:
# what the path costs where its solves at G > 0 are made anyway); its answer is compared with the
# one-step solve's: the energy (method - one step, relative; NoAg minima are not unique, so a
# lower energy is a deeper minimum) and the largest relative difference of lambda_2, lambda_3, J,
# Poisson's ratio and sigma^tot_11. A solve that ends otherwise than converged (certified) is a
# row with its status (fn-solve --outcome; "timeout" past BENCH_LIMIT).
# "lateral" is not a method but a diagnosis: the solve at G = 0 started from the stiffest group's
# equilibrium with its coordinates along the free axes scaled to the one-step answer's lateral
# stretches (which stay free in the solve). Were the count of iterations set by the lateral
# stretches' distance from the answer, this start would need far fewer than one step.
# BENCH_NOAG_METHODS: the methods (default: one-step, G:G0,0, G:G0,G0/10,G0/100,0, steps:4,
# lateral; the first must be one-step, the reference); above BENCH_NOAG_ALL_MAX (density 1700,
# ~1e4 fibres) the first two only (at 1e4 the others cost more again, steps:4 several times one
# step: too long to run at 1e5 here).
noag_paths() {
  local G0=${STIFFEST#*:}
  echo "## 3c. NoAg by other paths (network 1; continuation in G: fn-solve --initial from the equilibrium at the G before; load steps: --load-steps)"
  echo "density fibres method           solves  time_s  time_G0  iters  iters_G0  factorisations  fact_G0  status      energy_rel_diff  answer_rel_diff  one-step/method"
  for d in ${BENCH_NOAG_DENSITIES:-170 1700 17000}; do
    rve=$OUT/rve/s1_d${d}_p$PRESTRETCH.net
    ref=$S/noag_d${d}_one-step.sol tref=""
    methods=${BENCH_NOAG_METHODS:-one-step G:$G0,0 G:$G0,$(awk -v g="$G0" 'BEGIN { print g / 10 "," g / 100 }'),0 steps:4 lateral}
    [ "$d" -le "${BENCH_NOAG_ALL_MAX:-1700}" ] || methods=$(echo $methods | cut -d' ' -f1-2)
    for m in $methods; do
      name=${m//,/-} name=${name//:/} sol=$S/noag_d${d}_$name.sol prev="" t=0 it=0 nf=0 n=0 failed=""
      case $m in
        one-step) Gs=0 steps=1 ;;
        G:*) Gs=${m#G:} Gs=${Gs//,/ } steps=1 ;;
        steps:*) Gs=0 steps=${m#steps:} ;;
        lateral) Gs="$G0 0" steps=1 ;;
        *) echo "bench: BENCH_NOAG_METHODS: unknown method '$m'" >&2; exit 2 ;;
      esac
      [ $m = one-step ] || [ -n "$tref" ] || { printf "%7s %6s %-16s  (no one-step answer to compare with)\n" "$d" - "$m"; continue; }
      for G in $Gs; do
        n=$((n + 1))
        rc=0
        timeout "$LIMIT" $BIN/fn-solve --network "$rve" $FLAGS --G "$G" --nu-m "$NU_M" --load-steps "$steps" ${prev:+--initial "$prev"} \
          --output "$sol.$n" --state "$sol.$n.state" --outcome "$sol.$n.outcome" >/dev/null 2>&1 || rc=$?
        if [ $rc -ne 0 ]; then
          # (timeout's 124; else the outcome's status, or the exit code where the solve wrote none)
          if [ $rc -eq 124 ]; then failed=timeout; elif [ -s "$sol.$n.outcome" ]; then failed=$(field status "$sol.$n.outcome"); else failed="exit $rc"; fi
          failed="$failed at G = $G"
          break
        fi
        t=$(awk -v a="$t" -v b="$(field time_solve_s "$sol.$n")" 'BEGIN { print a + b }')
        it=$((it + $(field iterations "$sol.$n"))) nf=$((nf + $(field factorisations "$sol.$n"))) prev=$sol.$n.state
        # lateral: the equilibrium at G0, its coordinates along the two free axes (all but the
        # state's "# axis") scaled to the one-step answer's stretches there
        if [ $m = lateral ] && [ $n = 1 ]; then
          awk -v l2="$(field lambda2 "$ref")" -v l3="$(field lambda3 "$ref")" '
            BEGIN { want[2] = l2; want[3] = l3 }
            /^# axis = / { axis = $4 }
            /^# lambda[123] = / { k = substr($2, 7) + 0; if (k != axis) { f[k] = want[k] / $4; $4 = sprintf("%.17g", want[k]) } }
            /^#/ { print; next }
            { printf "%s %.17g %.17g %.17g\n", $1, $2 * (1 in f ? f[1] : 1), $3 * (2 in f ? f[2] : 1), $4 * (3 in f ? f[3] : 1) }' "$prev" >"$sol.lateral.state"
          prev=$sol.lateral.state
        fi
      done
      if [ -n "$failed" ]; then printf "%7s %6s %-16s %6s  %s\n" "$d" - "$m" "$n" "$failed"; continue; fi
      cp "$sol.$n" "$sol"
      [ $m = one-step ] && tref=$t
      diffs=$(answer_diffs "$ref" "$sol")
      printf "%7s %6s %-16s %6s %7.3f  %7.3f %6s  %8s  %14s  %7s  %-10s  %15s  %15s  %.2f\n" "$d" "$(field fibres "$sol")" "$m" "$n" "$t" \
        "$(field time_solve_s "$sol")" "$it" "$(field iterations "$sol")" "$nf" "$(field factorisations "$sol")" \
        "$(field status "$sol")" "${diffs% *}" "${diffs#* }" "$(awk -v a="$tref" -v b="$t" 'BEGIN { print a / b }')"
    done
  done
  echo
}
if [ "${2:-}" = reuse ]; then reuse; exit 0; fi  # make bench-reuse: this section alone
if [ "${2:-}" = noag ]; then header; noag_paths; exit 0; fi  # make bench-noag: this section alone
if [ "${2:-}" = process ]; then process_times; exit 0; fi  # make bench-process: this section alone
if [ "${2:-}" = load ]; then threads_under_load; exit 0; fi  # make bench-load: this section alone
if [ "${2:-}" = backends ]; then backends; exit 0; fi  # make bench-backends: this section alone
if [ "${2:-}" = steps ]; then header; steps; exit 0; fi  # make bench-steps: this section alone
if [ "${2:-}" = threads ]; then header; threads_rule; exit 0; fi  # make bench-threads: this section alone
if [ "${2:-}" = million ]; then header; million; exit 0; fi  # make bench-million: this section alone (not in make bench)
if [ "${2:-}" = answers ]; then header; answers; exit 0; fi  # make bench-answers: this section alone (not in make bench)
exec > >(tee "$W/bench.txt.tmp")
header

# ---- 1. the paper's group runs ---------------------------------------------------------------
# Each run with each solver in turn (interleaved, so that the machine's load falls on all alike):
# ours, the PCG baseline, and with BENCH_BASE the same LDL^T solves by that revision's fn-solve.
SOLVERS="ldlt pcg${BASE:+ before}"
for rep in $(seq 1 "$R"); do
  for g in $GROUP_LIST; do
    for s in $SEEDS; do
      for solver in $SOLVERS; do
        bin=$BIN/fn-solve ls=$solver flags=$FLAGS
        [ $solver = before ] && bin=$BASE_BIN ls=ldlt flags=$BASE_FLAGS
        $bin --network "$OUT/rve/s${s}_$NET.net" $flags --G "${g#*:}" --nu-m "$NU_M" --label "${g%:*}" \
          --linear-solver "$ls" --output "$S/${solver}_r${rep}_s${s}_${g%:*}.sol"
      done
    done
  done
done
for solver in $SOLVERS; do $BIN/fn-summarize --output "$W/$solver.tsv" "$S"/"${solver}"_r*.sol; done
echo "## 1. per-solve wall time, the paper's networks ($R repetitions of the 15 group runs)"
echo
echo "sparse LDL^T (ours), then the baseline: Jacobi-preconditioned CG for each Newton step (fn-solve --linear-solver pcg)"
$BIN/fn-report timing "$W/ldlt.tsv" "$W/pcg.tsv" --output -
if [ -n "$BASE" ]; then
  # The answers first: the same solves must give the same numbers, to 1e-9 (the fields both
  # revisions write; a later one adds fields, and since issue 31 the residual is in two parts).
  same=0 all=0
  for f in "$S"/ldlt_r1_*.sol; do
    all=$((all + 1))
    if $BIN/fn-report diff-fields "$f" "${f/ldlt_/before_}" --fields lambda2,lambda3,poisson,energy,sigma_tot_11_Pa,mean_fibre_stretch,iterations \
      --rtol 1e-9 --atol 1e-12 --output - >/dev/null
    then same=$((same + 1))
    else echo "bench: ${f##*/}: the answer differs from fn-solve at $rev's" >&2
    fi
  done
  echo
  echo "before: the same LDL^T solves by fn-solve at $rev (BENCH_BASE), interleaved with ours; the answers of $same of the $all the same (lambda2, lambda3, poisson, energy, sigma_tot_11_Pa, mean_fibre_stretch and iterations within 1e-9 relative, 1e-12 absolute)"
  $BIN/fn-report timing "$W/ldlt.tsv" "$W/before.tsv" --output - | awk 'p; /^$/ { p = 1 }' | sed 's/ratio baseline \/ ours/ratio before \/ now/'
fi
echo

process_times

# ---- 2. the whole paper from clean ------------------------------------------------------------
# What a fresh clone's make all does once the packages are there, as the README runs it (make
# all: one solve at a time; the build itself runs JOBS=2 compilers), in its parts: the tools
# built into an empty build directory, then into an empty out/ the networks and every solve (make
# solves), the tables (make tables: summaries, statistics, the README's), and what is left of
# make all (the figures); then the same make all with make -j2 into another empty out/.
rm -rf "$W/paper" "$W/paper-j2" "$W/build"
paper=(BUILD="$W/build" OUT="$W/paper" FIG="$W/paper/figures")
t0=$(date +%s.%N)
make -s BUILD="$W/build" tools >/dev/null 2>"$W/build.log"
t1=$(date +%s.%N)
make -s "${paper[@]}" solves >/dev/null 2>"$W/paper.log"
ts=$(date +%s.%N)
make -s "${paper[@]}" tables >/dev/null 2>>"$W/paper.log"
tt=$(date +%s.%N)
make -s "${paper[@]}" all >/dev/null 2>>"$W/paper.log"
t2=$(date +%s.%N)
make -s -j2 BUILD="$W/build" OUT="$W/paper-j2" FIG="$W/paper-j2/figures" all >/dev/null 2>>"$W/paper.log"
t3=$(date +%s.%N)
solves=$(find "$W/paper/sol" "$W/paper/fib" -name '*.sol' | wc -l)
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
before=
if [ -n "$BASE" ]; then  # that revision's tools, built the same way from its own tree
  rm -rf "$W/base-tree" && mkdir -p "$W/base-tree" && git archive "$rev" | tar -x -C "$W/base-tree"
  b0=$(date +%s.%N)
  make -s -C "$W/base-tree" tools >/dev/null 2>"$W/base-build.log"
  before=" ($rev's tools, built the same way: $(secs "$b0" "$(date +%s.%N)") s)"
  rm -rf "$W/base-tree"
fi
echo "## 2. make all from clean, as the README runs it: $(secs "$t1" "$t2") s for $solves solves, every figure and table (networks and solves $(secs "$t1" "$ts") s, tables $(secs "$ts" "$tt") s, figures $(secs "$tt" "$t2") s); with make -j2: $(secs "$t2" "$t3") s. Before it, the tools built from an empty build directory: $(secs "$t0" "$t1") s$before"
rm -rf "$W/build" "$W/paper-j2"
echo

# ---- 3. scaling -----------------------------------------------------------------------------
echo "## 3. scaling (network 1, prestretch $PRESTRETCH): time and peak memory per solve"
echo "density fibres   dofs group    time_s  iters  factorisations (not PD in runs)  peak_MiB  pcg_time_s${BASE:+  before_s (at $rev)  answer_rel_diff}"
# (a row per solve: its fibres and time from the solution, its peak memory from /usr/bin/time,
# which no solution records; fn-report tabulate makes them a table)
: >"$W/scaling.rows"
for d in ${BENCH_DENSITIES:-170 1700 17000}; do
  rve=$OUT/rve/s1_d${d}_p$PRESTRETCH.net
  for g in $BARE $STIFFEST; do
    sol=$S/scale_d${d}_${g%:*}.sol
    mem=$( { /usr/bin/time -f "%M" timeout "$LIMIT" $BIN/fn-solve --network "$rve" $FLAGS --G "${g#*:}" --nu-m "$NU_M" --output "$sol" >/dev/null; } 2>&1 | tail -n 1)
    if [ ! -f "$sol" ]; then
      printf "%7s %6s %6s %-5s %9s\n" "$d" "$("$BIN/fn-report" fields "$rve" --fields a --output - | wc -l)" - "${g%:*}" ">$LIMIT (not finished)"
      continue
    fi
    fib=$(field fibres "$sol") dofs=$(field dofs "$sol") t=$(field time_solve_s "$sol") it=$(field iterations "$sol")
    pt=-
    if [ "$d" -le "${BENCH_PCG_MAX_DENSITY:-1700}" ]; then
      if timeout "$PCG_LIMIT" $BIN/fn-solve --network "$rve" $FLAGS --G "${g#*:}" --nu-m "$NU_M" --linear-solver pcg --output "$sol.pcg" 2>/dev/null; then
        pt=$(printf "%.3f" "$(field time_solve_s "$sol.pcg")"); else pt=">$PCG_LIMIT"; fi
    fi
    bt=
    if [ -n "$BASE" ] && [ "$d" -le "${BENCH_BASE_MAX_DENSITY:-1700}" ]; then
      $BASE_BIN --network "$rve" $BASE_FLAGS --G "${g#*:}" --nu-m "$NU_M" --output "$sol.before" >/dev/null
      bt=$(printf "%.3f" "$(field time_solve_s "$sol.before")")
      ad=$(answer_diffs "$sol.before" "$sol") bt="$bt  ${ad#* }"  # (the answer's largest relative change from that revision's)
    elif [ -n "$BASE" ]; then bt="-  -"; fi
    nf="$(field factorisations "$sol") ($(field not_positive_definite "$sol") in $(field not_positive_definite_runs "$sol"))"
    printf "%7s %6s %6s %-5s %9.3f %6s  %-30s %9.0f %11s %11s\n" "$d" "$fib" "$dofs" "${g%:*}" "$t" "$it" "$nf" "$((mem / 1024))" "$pt" "$bt"
    echo "$fib $t $((mem / 1024)) ${g%:*}" >>"$W/scaling.rows"
  done
done
$BIN/fn-report tabulate "$W/scaling.rows" --kind scaling --fields fibres,time_s,peak_MiB,group --output "$W/scaling.txt"
$BIN/fn-report scaling "$W/scaling.txt" --output -
echo

reuse
steps

# ---- 4. orderings ---------------------------------------------------------------------------------
echo "## 4. the CHOLMOD backend's fill-reducing orderings, side by side (network 1, fn-solve --factorisation cholmod --ordering O)"
echo "density fibres group ordering  time_s  factorise_s  iters  nnz(L)      flops/factorisation  peak_MiB"
for run in ${BENCH_ORDERING_RUNS:-1700:$BARE 1700:$STIFFEST 17000:$STIFFEST}; do
  d=${run%%:*} g=${run#*:}; G=${g#*:} g=${g%:*}
  rve=$OUT/rve/s1_d${d}_p$PRESTRETCH.net
  for o in amd metis nesdis; do
    sol=$S/order_d${d}_${g}_$o.sol
    mem=$( { /usr/bin/time -f "%M" timeout "$LIMIT" $BIN/fn-solve --network "$rve" $FLAGS --G "$G" --nu-m "$NU_M" --factorisation cholmod --ordering $o \
      --output "$sol" >/dev/null; } 2>&1 | tail -n 1)
    [ -f "$sol" ] || { printf "%7s %6s %-5s %-8s  >%s (not finished)\n" "$d" - "$g" $o "$LIMIT"; continue; }
    printf "%7s %6s %-5s %-8s %7.2f %11.2f %6s  %-10.6g  %-19.6g %9.0f\n" "$d" "$(field fibres "$sol")" "$g" $o "$(field time_solve_s "$sol")" \
      "$(field time_factorisation_s "$sol")" "$(field iterations "$sol")" "$(field factor_nonzeros "$sol")" \
      "$(field flops_per_factorisation "$sol")" "$((mem / 1024))"
  done
done
echo

# ---- 4b. backends (the function above) ---------------------------------------------------------
backends

# ---- 5. work-precision on measured seconds --------------------------------------------------------
TOLS=${BENCH_TOLS:-1e-2 1e-3 1e-4 1e-5 1e-6 1e-7 1e-8 1e-10}
REF=5e-12
mkdir -p "$W/wp"
for g in $MATRIX; do  # the warm starts' neighbours: nu_m = 0.05, solved once
  for s in $SEEDS; do
    $BIN/fn-solve --network "$OUT/rve/s${s}_$NET.net" $FLAGS --G "${g#*:}" --nu-m 0.05 --output "$W/wp/n_s${s}_${g%:*}.sol" --state "$W/wp/n_s${s}_${g%:*}.state"
  done
done
for rep in $(seq 1 "$R"); do
  rm -f "$W"/wp/r_*.sol
  for t in $TOLS $REF; do
    for g in $GROUP_LIST; do
      for s in $SEEDS; do
        stem=s${s}_${NET}_G${g#*:}_nu$NU_M
        # (a solve refused, exit 1, at a tolerance too loose to resolve its answer is no run of
        # the table, whose column 'runs' counts those that gave one; any other failure stops)
        $BIN/fn-solve --network "$OUT/rve/s${s}_$NET.net" $FLAGS --G "${g#*:}" --nu-m "$NU_M" --tol "$t" --output "$W/wp/r_${stem}_c$t.sol" 2>/dev/null ||
          [ $? -eq 1 ]
        [ "$g" = "$BARE" ] || [ "$t" = $REF ] ||
          $BIN/fn-solve --network "$OUT/rve/s${s}_$NET.net" $FLAGS --G "${g#*:}" --nu-m "$NU_M" --tol "$t" --initial "$W/wp/n_s${s}_${g%:*}.state" \
            --output "$W/wp/r_${stem}_w$t.sol" 2>/dev/null || [ $? -eq 1 ]
      done
    done
  done
  $BIN/fn-summarize --output "$W/wp/rep$rep.tsv" "$W"/wp/r_*.sol
done
$BIN/fn-report work-precision "$W"/wp/rep*.tsv --reference c$REF --output "$W/work-precision.txt"
echo "## 5. work-precision: largest error over the runs against the solves at tol $REF, and the solve time (median of the runs, median over $R repetitions, [min, max])"
$BIN/fn-report table "$W/work-precision.txt" --output -
echo
threads_under_load
threads_rule
echo "# ended = $(date -u +%Y-%m-%dT%H:%M:%SZ)"
exec >&- 2>&-
