#!/bin/bash
# The classes of issue 31, as a user runs the tools and make: what was accepted and should not be,
#   1 a wrong answer certified stable at a large stretch     6 outputs all or nothing under signals
#   2 the periodic format's edges                            7 write errors of long reports
#   3 counts that count a rounding                           8 option names guessed
#   4 keys given twice                                       9 the package lock
#   5 make's own inputs
# (tests/test_newton.cpp, EveryStretch, checks class 1 over lambda_1 and G; this runs the tool.)
# Usage: edges.sh REPO_ROOT
set -u
ROOT=$1
BIN=$ROOT/build/bin
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail, expect
check() { if eval "$1"; then pass; else fail "$2"; fi; }
field() { "$BIN/fn-report" fields "$2" --fields "$1" --output -; }  # FIELD FILE: a solution's field, as fn-report reads it
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; exit !(d <= t && d >= -t) }'; }

# ---- 1. lambda_1 = 4: three fibres along axis 1 in the matrix have the matrix's lateral stretches ----
cat >chain.net <<'EOF'
# fibnet network 1
# side_um = 20
# nodes = 4
# columns = id x y z face
0 -0.5 0 0 1
1 0.5 0 0 2
2 -0.1 0 0 0
3 0.2 0 0 0


# fibres = 3
# columns = id a b
0 0 2
1 2 3
2 3 1
# end
EOF
expect 0 "" -- "$BIN/fn-solve" --network chain.net --G 110 --lambda1 4 --output chain.sol
l2=$(field lambda2 chain.sol) exact=$(awk 'BEGIN { print exp(-0.1 * log(4)) }')
check "near '$l2' $exact 3e-5 && [ \"$(field iterations chain.sol)\" -gt 0 ]" "lambda_1 = 4: lambda_2 $l2 after $(field iterations chain.sol) iterations, the matrix's $exact"

# ---- 2. the periodic format's edges ----
"$BIN/fn-generate" --seed 1 --density 40 --periodic 2.5 --points per.pts --output per-raw.net || exit 1
expect 2 "^fn-prestretch: prestretch 2.5000001 maps the periodic box 0.4 x 1 x 1 to 1.00000004 x 1 x 1, not the unit RVE \(a side off by 3.99999999[0-9]*e-08, more than 1e-09" -- \
  "$BIN/fn-prestretch" --input per-raw.net --stretch 2.5000001 --output x.net
head -3 per-raw.net >twice.net && echo '# period = 0.5 1 1' >>twice.net && tail -n +4 per-raw.net >>twice.net
expect 2 "^fn-prestretch: twice.net:[0-9]+: 'period' is given twice in the header \(first at line [0-9]+\)" -- "$BIN/fn-prestretch" --input twice.net --stretch 2.5 --output x.net
sed 's/^# period = .*/# period = 0.4 one 1/' per-raw.net >badperiod.net
line=$(grep -n '^# period' badperiod.net | cut -d: -f1)
expect 2 "^fn-prestretch: badperiod.net:$line: period is not a number: 'one'" -- "$BIN/fn-prestretch" --input badperiod.net --stretch 2.5 --output x.net
printf '# fibnet network 1\n# period = 1 1 1\n# side_um = 20\n# nodes = 1\n0 0 0 0 0\n\n\n# fibres = 3\n0 0 0 1 0 0\n1 0 0 0 1 0\n2 0 0 0 0 1\n# end\n' >one.net
expect 0 "" -- "$BIN/fn-solve" --network one.net --G 110 --output one.sol
check "grep -q '^stable 1$' one.sol && [ \"$(field lambda2 one.sol)\" = \"$(field lambda3 one.sol)\" ]" "a one-node periodic cell: $(grep -E '^(stable|lambda2|lambda3) ' one.sol 2>&1 | tr '\n' ' ')"

# ---- 3. n load steps are n steps ----
"$BIN/fn-generate" --seed 1 --density 20 --points p.pts --output raw.net && "$BIN/fn-prestretch" --input raw.net --stretch 1.5 --output rve.net || exit 1
for n in 100 1000; do
  expect 0 "" -- "$BIN/fn-solve" --network rve.net --G 110 --load-steps $n --output steps$n.sol
  check "[ \"$(field load_steps steps$n.sol)\" = $n ] && [ \"$(field halvings steps$n.sol)\" = 0 ]" "--load-steps $n: $(grep -E '^(load_steps|halvings) ' steps$n.sol | tr '\n' ' ')"
done

# ---- 4. keys given twice: a name, a header key, an input by another path or as a copy ----
cp rve.net copy.net
expect 2 "^fn-report: --inputs: 'copy.net' is the same input as 'rve.net' \(the same bytes\)" -- "$BIN/fn-report" alignment rve.net copy.net --output x.md
expect 2 "^fn-report: --inputs: './rve.net' is the same input as 'rve.net'" -- "$BIN/fn-report" alignment rve.net ./rve.net --output x.md
expect 0 "" -- "$BIN/fn-solve" --network rve.net --G 110 --output a.sol
cp a.sol c.sol
expect 2 "^fn-summarize: --inputs: 'c.sol' is the same input as 'a.sol' \(the same bytes\)" -- "$BIN/fn-summarize" --output x.tsv a.sol c.sol
D=$ROOT/data
make_data() { "$BIN/fn-report" make-data "$D/calibration.txt" "$1" "$D/groups.txt" "$2" "$D/paper.txt" "$3" --output x.mk; }
{ cat "$D/readings.txt"; grep '^as-read ' "$D/readings.txt"; } >readings.txt
n=$(wc -l <readings.txt) first=$(grep -n '^as-read ' "$D/readings.txt" | cut -d: -f1)
expect 2 "^fn-report: readings.txt:$n: 'as-read' given twice \(first on line $first\)" -- make_data "$D/seeds.txt" "$D/sweep.txt" readings.txt
{ cat "$D/seeds.txt"; echo 1; } >seeds.txt
expect 2 "^fn-report: seeds.txt:$(wc -l <seeds.txt): '1' given twice \(first on line [0-9]+\)" -- make_data seeds.txt "$D/sweep.txt" "$D/readings.txt"
sed 's/^G *= *\(.*\)$/G = \1 110/' "$D/sweep.txt" >sweep.txt
expect 2 "^fn-report: sweep.txt:[0-9]+: G: '110' given twice" -- make_data "$D/seeds.txt" sweep.txt "$D/readings.txt"
sed 's/^# seed = 1$/# seed = 1\n# seed = 2/' rve.net >seed2.net
expect 2 "^fn-solve: seed2.net:[0-9]+: 'seed' is given twice in the header" -- "$BIN/fn-solve" --network seed2.net --output x.sol
[ ! -e x.md ] && [ ! -e x.tsv ] && [ ! -e x.mk ] && [ ! -e x.sol ] && [ ! -e x.net ] || fail "a refused run left an output"

# ---- 5. make's own inputs: refused before anything is made, nothing made outside OUT ----
mkdir -p mk-out
for v in "OUT=$W/mk-out/my runs" "OUT=$W/mk-out/a:b" "FIG=$W/mk-out/f g" "JOBS=0"; do
  expect 2 "^mk/variables.mk:[0-9]+: \*\*\* ${v%%=*}='.*': " -- make -s -C "$ROOT" "$v" all
done
for v in "BC=" "BC=periodic affine" "BC=clipped"; do
  expect 2 "^mk/variables.mk:[0-9]+: \*\*\* BC='${v#BC=}': one of: affine periodic" -- make -s -C "$ROOT" OUT="$W/mk-out/o" "$v" rve-size
done
for v in "SEEDS=" "SEEDS=1 two" "DENSITY=120 40" "SEEDS=1"; do
  expect 2 "^Makefile:[0-9]+: \*\*\* ${v%%=*}='.*': " -- make -s -C "$ROOT" OUT="$W/mk-out/o" "$v" all
done
# A new build directory (the tools in it, as a fresh clone's first make leaves them, but no
# data.mk yet): make's first pass, before data.mk, must not judge the numbers read from it.
mkdir nb && cp -a "$ROOT/build/bin" "$ROOT/build/deps.stamp" "$ROOT/build/tools.stamp" nb/
seeds=$(make -s -C "$ROOT" print-seeds)
expect 0 "" -- make -s -C "$ROOT" BUILD="$W/nb" print-seeds
check "[ \"\$(cat out.txt)\" = '$seeds' ] && [ -s nb/data.mk ]" "a new build directory: make print-seeds printed '$(cat out.txt)', not '$seeds'"
rm nb/data.mk
expect 2 "^Makefile:[0-9]+: \*\*\* SEEDS='': " -- make -s -C "$ROOT" BUILD="$W/nb" OUT="$W/mk-out/o" SEEDS= all
check "[ -z \"\$(ls -A mk-out)\" ] && [ ! -e '$ROOT/runs' ] && [ ! -e '$ROOT/my' ]" "a refused make created: $(ls -A mk-out; ls -d "$ROOT/runs" "$ROOT/my" 2>/dev/null)"

# ---- 6. two outputs, both or neither, when a file-size limit stops the tool ----
code=$(bash -c 'ulimit -f 200; "$0" --seed 1 --density 120 --points xfsz.pts --output xfsz.net; echo $?' "$BIN/fn-generate" 2>/dev/null)
check "[ $code -ne 0 ] && [ ! -e xfsz.pts ] && [ ! -e xfsz.net ]" "ulimit -f 200 (the points fit, the network does not): exit $code, left $(ls xfsz.* 2>/dev/null | tr '\n' ' ')"
check "! compgen -G 'xfsz.*.tmp.*' >/dev/null" "a temporary was left: $(ls xfsz.* 2>/dev/null)"

# ---- 7. a report longer than a stream's buffer, to a full device ----
awk 'BEGIN { for (i = 0; i < 20000; i++) print "line " i }' >long.txt
"$BIN/fn-report" text long.txt --output - >/dev/full 2>err.txt; code=$?
check "[ $code -eq 3 ] && grep -q '^fn-report: output failed: standard output: write error' err.txt" "fn-report text --output - >/dev/full: exit $code, $(head -c 200 err.txt)"

# ---- 8. an option is its whole name, in every tool ----
expect 2 "unrecognised option '--point'|unrecognized option '--point'" -- "$BIN/fn-generate" --seed 1 --density 20 --point x.pts --output x.net
expect 2 "unrecognised option '--stretc'|unrecognized option '--stretc'" -- "$BIN/fn-prestretch" --input raw.net --stretc 1.5 --output x.net
expect 2 "unrecognised option '--netw'|unrecognized option '--netw'" -- "$BIN/fn-solve" --netw rve.net --output x.sol
expect 2 "unrecognised option '--out'|unrecognized option '--out'" -- "$BIN/fn-summarize" --out x.tsv a.sol
expect 2 "unrecognised option '--inp'|unrecognized option '--inp'" -- "$BIN/fn-stats" --inp x.tsv --output x.txt
expect 2 "unrecognised option '--outp'|unrecognized option '--outp'" -- "$BIN/fn-report" text long.txt --outp x.md

# ---- 9. the package lock: waited for, a bounded time, saying so ----
# Stand-ins on PATH: every package missing, and an apt-get that finds the lock held for its
# first HOLD calls (a counter file), as apt-get does when another package manager runs.
mkdir -p fake
cat >fake/dpkg-query <<'EOF'
#!/bin/sh
echo "unknown ok not-installed"
EOF
cat >fake/apt-get <<'EOF'
#!/bin/sh
n=$(cat "$COUNT" 2>/dev/null || echo 0); echo $((n + 1)) >"$COUNT"
if [ "$n" -lt "$HOLD" ]; then
  echo "E: Could not get lock /var/lib/dpkg/lock-frontend. It is held by process 4242 (apt-get)" >&2; exit 100
fi
echo "$*" >>"$LOG"
EOF
chmod +x fake/*
deps() { env PATH="$W/fake:$PATH" COUNT="$W/count" LOG="$W/apt.log" HOLD=$1 FIBNET_LOCK_WAIT=$2 sh "$ROOT/pipeline/install-deps.sh"; }
rm -f count apt.log
deps 2 30 >out.txt 2>err.txt; code=$?
check "[ $code -eq 0 ] && grep -q 'another package manager holds the package lock (held by process 4242 (apt-get)); waiting for it, up to 30 s' err.txt && grep -q '^install ' apt.log" \
  "a lock held for two tries: exit $code, $(tail -c 300 err.txt)"
rm -f count apt.log
start=$(date +%s)
deps 1000 2 >out.txt 2>err.txt; code=$?
check "[ $code -ne 0 ] && grep -q 'still holds the package lock after 2 s (held by process 4242 (apt-get)); run make again when it is done' err.txt && [ ! -e apt.log ] && [ \$((\$(date +%s) - start)) -lt 20 ]" \
  "a lock never released: exit $code, $(tail -c 300 err.txt)"

echo "edges: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
