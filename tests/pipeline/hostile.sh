#!/bin/bash
# The cases of issue 20, each run as a user would run the tools: a wrong answer marked right, a
# record that lies, or a file lost, by class:
#   1 small strains: answered right or refused      5 header text stays one token; exact markers
#   2 text is not read as a number                  6 bounded reading (an endless FIFO)
#   3 the input's hash is of the bytes read         7 threads wait passively (threads.sh)
#   4 outputs that are not regular files            8 the smaller items
# Usage: hostile.sh BIN_DIR
set -u
BIN=$1
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail, expect
# check CONDITION WHAT: the condition (evaluated) holds, else WHAT failed.
check() { if eval "$1"; then pass; else fail "$2"; fi; }
field() { "$BIN/fn-report" fields "$2" --fields "$1" --output -; }  # FIELD FILE: a solution's field, as fn-report reads it
# no_temporaries FILE...: no temporary of these was left
no_temporaries() { local f; for f in "$@"; do if compgen -G "$f.tmp.*" >/dev/null; then fail "a temporary of $f was left"; else pass; fi; done; }

"$BIN/fn-generate" --seed 1 --density 20 --points p.pts --output raw.net && "$BIN/fn-prestretch" --input raw.net --stretch 1.5 --output rve.net || exit 1
# A LoAg network of the reduced pipeline (seed 1, density 120, p = 2.5).
"$BIN/fn-generate" --seed 1 --density 120 --points p120.pts --output raw120.net &&
  "$BIN/fn-prestretch" --input raw120.net --stretch 2.5 --output loag.net || exit 1
"$BIN/fn-solve" --network rve.net --output a.sol --G 110 --label A && "$BIN/fn-solve" --network rve.net --output b.sol --G 720 --label B || exit 1

# ---- 1. small strains: the answer at lambda_1 = 1 + h tends to the tangent, or is refused ----
# (tests/test_newton.cpp checks the limit against the linear response and the exact lone fibre.)
"$BIN/fn-solve" --network loag.net --G 110 --lambda1 1.000001 --output tangent.sol || fail "lambda_1 = 1 + 1e-6"
for l in 1.000000001 1.0000000001; do
  for tol in 1e-10 1e-15; do
    expect 0 "" -- "$BIN/fn-solve" --network loag.net --G 110 --lambda1 $l --tol $tol --output "small_${l}_$tol.sol"
    nu=$(field poisson "small_${l}_$tol.sol") nu_t=$(field poisson tangent.sol)
    check "awk -v a='$nu' -v b='$nu_t' 'BEGIN { d = a - b; exit !(d < 1e-5 + 1e-6 && d > -1e-5 - 1e-6) }'" \
      "lambda_1 = $l, tol $tol: Poisson's ratio $nu, at 1 + 1e-6 $nu_t"
  done
done
expect 1 "the strain 1e-14 is below what the tolerance resolves: .*a strain above about " -- \
  "$BIN/fn-solve" --network loag.net --G 110 --lambda1 1.00000000000001 --output tiny.sol --outcome tiny.out
check "[ ! -e tiny.sol ] && grep -q '^status unresolved$' tiny.out" "the outcome of an unresolved strain: $(head -c 200 tiny.out 2>&1)"
expect 2 "^fn-solve: --lambda1: must be in \[0.1, 10\] except 1, got 1 " -- "$BIN/fn-solve" --network rve.net --output x.sol --lambda1 1
printf 'lambda1 = 1\n' >one.cfg
expect 2 "^fn-solve: one.cfg:1: lambda1: must be in \[0.1, 10\] except 1, got 1" -- "$BIN/fn-solve" --network rve.net --output x.sol --config one.cfg
expect 2 "^fn-solve: --lambda1: must be in \[0.1, 10\] except 1, got 1e-300" -- timeout 10 "$BIN/fn-solve" --network rve.net --output x.sol --lambda1 1e-300

# ---- 2. text is text: the non-finite check reads numbers only ----
cp rve.net infarct.net && cp rve.net nanofibre.net
expect 0 "" -- "$BIN/fn-solve" --network infarct.net --output inf.sol --G 110 --label Infarct
expect 0 "" -- "$BIN/fn-solve" --network nanofibre.net --output nan.sol --G 110 --label nano
check "grep -q '^label Infarct$' inf.sol && grep -q '^network nanofibre.net$' nan.sol" "the runs infarct and nano"

# ---- 3. the record of the input is the input, as it was read ----
want=$(sha256sum <rve.net | cut -d' ' -f1)
expect 0 "" -- "$BIN/fn-solve" --network <(cat rve.net) --output pipe.sol --G 110
check "grep -q '^# input_sha256.network = $want$' pipe.sol" "a network from a pipe records $(grep input_sha256.network pipe.sol), not $want"
cp rve.net moving.net
"$BIN/fn-solve" --network moving.net --output moving.sol --G 110 --load-steps 2000 &
pid=$!
sleep 0.3
cp raw.net moving.new && mv moving.new moving.net  # replaced while it solves
wait $pid || fail "the solve of a network replaced under it"
check "grep -q '^# input_sha256.network = $want$' moving.sol" "a network replaced during the solve records $(grep input_sha256.network moving.sol), not the solved one's $want"
printf 'B = 3.8\n' >b.cfg
expect 0 "" -- "$BIN/fn-solve" --network rve.net --output cfg.sol --G 110 --config <(cat b.cfg)
check "grep -q \"^# input_sha256.config = $(sha256sum <b.cfg | cut -d' ' -f1)$\" cfg.sol" "a config from a pipe: $(grep input_sha256.config cfg.sol)"

# ---- 4. an output that exists and is not a regular file is refused, before any work ----
mknod null c 1 3 && mkfifo fifo && mkdir dir
perl -MIO::Socket::UNIX -e 'IO::Socket::UNIX->new(Local => $ARGV[0], Listen => 1) or die' sock 2>/dev/null
for o in null:"a character device" fifo:"a FIFO" dir:"a directory" sock:"a socket"; do
  [ -e "${o%%:*}" ] || { echo "(skipped: no ${o%%:*})"; continue; }
  expect 2 "^fn-solve: --output: '${o%%:*}' is ${o#*:}: an output is a regular file" -- "$BIN/fn-solve" --network rve.net --output "${o%%:*}"
  expect 2 "^fn-solve: --state: '${o%%:*}' is ${o#*:}" -- "$BIN/fn-solve" --network rve.net --output x.sol --state "${o%%:*}"
  no_temporaries "${o%%:*}"
done
check "[ -c null ] && [ -p fifo ] && [ -d dir ]" "an output that was not a regular file was replaced: $(ls -l null fifo 2>&1)"
ln -s null link
expect 2 "^fn-summarize: --output: 'link' is a character device" -- "$BIN/fn-summarize" --output link a.sol
check "[ -c null ] && [ -L link ]" "the link to a device, or the device, was replaced"
# A legal name of 254 bytes: its temporary would exceed NAME_MAX. Refused before the solve (1.3 s).
long=$(printf 'a%.0s' $(seq 250)).sol
start=$(date +%s%N)
expect 2 "^fn-solve: --output: '$long': its temporary '$long.tmp.[0-9]+.[0-9]+' \([0-9]+ bytes\) is longer than a name in its directory may be \(255 bytes\)" -- \
  "$BIN/fn-solve" --network rve.net --output "$long" --G 110 --load-steps 2000
check "[ $(( ($(date +%s%N) - start) / 1000000 )) -lt 1000 ]" "the long name was refused after the solve, not before"

# ---- 5. header text that travels into a record stays one token; markers match exactly ----
# header NAME VALUE: rve.net with the seed recorded as VALUE (a line as the file holds it)
header() { sed "s|^# seed = .*|# seed = $2|" rve.net >"$1"; }
header hand.net '7 (by hand)'
expect 0 "" -- "$BIN/fn-solve" --network hand.net --output hand.sol --G 110
expect 0 "" -- "$BIN/fn-summarize" --output hand.tsv hand.sol a.sol
check "grep -q '^seed 7%20(by%20hand)$' hand.sol && grep -q $'\t7%20(by%20hand)\t' hand.tsv" "a seed with spaces: $(grep '^seed' hand.sol)"
header forged.net '7%0AG_Pa 999'
expect 0 "" -- "$BIN/fn-solve" --network forged.net --output forged.sol --G 110
check "[ \$(grep -c '^G_Pa ' forged.sol) -eq 1 ] && grep -q '^G_Pa 110$' forged.sol && grep -q '^seed 7%0AG_Pa%20999$' forged.sol" \
  "an encoded newline in a header forged a line: $(grep -n 'G_Pa\|^seed' forged.sol | tr '\n' ' ')"
header pct.net '100%'
expect 0 "" -- "$BIN/fn-solve" --network pct.net --output pct.sol --G 110
check "grep -q '^seed 100%25$' pct.sol" "a seed with '%': $(grep '^seed' pct.sol)"
# A comment that begins like the end marker, an end marker with a trailing blank, trailing
# blanks on every line: the same network.
awk '/^# columns = id x y z face/ { print; print "# end of the -x face"; next } { print }' rve.net >comment.net
sed 's/^# end$/# end /' rve.net >endblank.net
sed 's/$/ \t /' rve.net >blanks.net
strip() { grep -Ev '^(time_|network |# param.network |# param.output |# input_sha256.network )' "$1"; }
for n in comment endblank blanks; do
  expect 0 "" -- "$BIN/fn-solve" --network $n.net --output $n.sol --G 110 --label A
  check "cmp -s <(strip a.sol) <(strip $n.sol)" "$n.net solves differently: $(diff <(strip a.sol) <(strip $n.sol) 2>&1 | head -3)"
done
sed 's/$/ /' a.sol >ablank.sol
expect 0 "" -- "$BIN/fn-summarize" --output ablank.tsv ablank.sol

# ---- 6. bounded reading: an endless stream ends with a clear error, in bounded memory ----
mkfifo endless.net
(ulimit -v 2000000; exec timeout 20 "$BIN/fn-solve" --network endless.net --output x.sol) >out.txt 2>err.txt &
pid=$!
timeout 20 yes >endless.net 2>/dev/null
wait $pid
code=$?
check "[ $code -eq 2 ] && grep -q 'endless.net:1: not a fibnet network file' err.txt" "a FIFO fed by yes: exit $code, $(head -c 200 err.txt)"
(ulimit -v 2000000; exec timeout 20 "$BIN/fn-solve" --network endless.net --output x.sol) >out.txt 2>err.txt &
pid=$!
timeout 20 yes | tr -d '\n' >endless.net 2>/dev/null
wait $pid
code=$?
check "[ $code -eq 2 ] && grep -q 'endless.net:1: a line longer than 16777216 bytes' err.txt" "an endless line: exit $code, $(head -c 200 err.txt)"
# A count no file can hold is refused, not allocated.
printf '# fibnet network 1\n# nodes = 999999999999\n0 0 0 0 0\n' >huge.net
expect 2 "huge.net:2: '# nodes = 999999999999': more lines than a file of at most 4294967296 bytes holds" -- "$BIN/fn-solve" --network huge.net --output x.sol

# ---- 8. the smaller items ----
# A grid cell of one run: its SD and CI are undefined, not 0.
printf '# fibnet summary 2\nrun\tG_Pa\tnu_m\tx\nr1\t1\t0\t5\nr2\t1\t0.1\t6\nr3\t1\t0.1\t7\n# end\n' >grid.tsv
expect 0 "" -- "$BIN/fn-stats" --input grid.tsv --output grid.txt --grid G_Pa,nu_m --columns x
check "grep -q $'^1\t0\t1\t5\t-\t-$' grid.txt && grep -q '^# undefined: sd_ and ci95_half_ of this cell: one value has no spread' grid.txt && grep -Eq $'^1\t0.10*1?\t2\t6.5\t' grid.txt" \
  "a cell of one run: $(grep -v '^# [a-z_.]* = ' grid.txt | head -c 400)"
# The paired statistics of 40,000 subjects in two groups: linear, not quadratic (24 s before).
awk 'BEGIN { print "# fibnet summary 2"; print "run\tlabel\tnetwork\tx"; for (i = 0; i < 40000; i++) { printf "a%d\tA\tn%d\t%d\n", i, i, i % 7; printf "b%d\tB\tn%d\t%d\n", i, i, (i * i) % 11 } print "# end" }' >many.tsv
start=$(date +%s%N)
expect 0 "" -- "$BIN/fn-stats" --input many.tsv --output many.txt --test x --columns x
ms=$(( ($(date +%s%N) - start) / 1000000 ))
check "[ $ms -lt 2000 ] && grep -q $'^paired\tx\tA\tB\t' many.txt" "40,000 paired subjects took $ms ms (0.1 s here; 7 s when quadratic)"
# --help and --version that cannot be written: exit 1, as coreutils.
for t in fn-generate fn-prestretch fn-solve fn-summarize fn-stats fn-report; do
  for o in --help --version; do
    "$BIN/$t" $o >/dev/full 2>err.txt; code=$?
    check "[ $code -eq 1 ] && grep -q '^$t: standard output: write error' err.txt" "$t $o >/dev/full: exit $code, $(head -c 100 err.txt)"
  done
done
# A parameter given twice in a config file.
printf 'B = 3.8\nG = 1\nB = 5\n' >twice.cfg
expect 2 "twice.cfg:3: 'B' given twice \(first on line 1\)" -- "$BIN/fn-solve" --network rve.net --output x.sol --config twice.cfg
# A file size limit reached while writing (SIGXFSZ) leaves no temporary.
code=$(bash -c 'ulimit -f 8; "$0" --network loag.net --output xfsz.sol --fibres xfsz.fib --G 110; echo $?' "$BIN/fn-solve" 2>/dev/null)
check "[ $code -gt 128 ] && [ ! -e xfsz.sol ] && [ ! -e xfsz.fib ]" "ulimit -f: exit $code"
no_temporaries xfsz.sol xfsz.fib
# fn-summarize names the field that is missing, and refuses a file given twice.
grep -v '^poisson ' a.sol >nopoisson.sol
expect 2 "nopoisson.sol: no field 'poisson' \(a.sol has it\)" -- "$BIN/fn-summarize" --output x.tsv a.sol nopoisson.sol
ln a.sol hardlink.sol
expect 2 "--inputs: 'a.sol' is the same file as 'a.sol'" -- "$BIN/fn-summarize" --output x.tsv a.sol b.sol a.sol
expect 2 "--inputs: 'hardlink.sol' is the same file as 'a.sol'" -- "$BIN/fn-summarize" --output x.tsv a.sol hardlink.sol
expect 2 "--inputs: './a.sol' is the same file as 'a.sol'" -- "$BIN/fn-summarize" --output x.tsv a.sol ./a.sol
# Negative zero is written 0.
printf '# fibnet summary 2\nrun\tlabel\tnetwork\tx\nr1\tA\tn1\t-0\nr2\tA\tn2\t-0\nr3\tB\tn1\t1\nr4\tB\tn2\t2\n# end\n' >zero.tsv
expect 0 "" -- "$BIN/fn-stats" --input zero.tsv --output zero.txt --test x --columns x
check "grep -q $'^x\tA\t2\t0\t0\t0\t0\t0$' zero.txt" "negative zero: $(grep $'^x\tA' zero.txt)"
[ ! -e x.sol ] && [ ! -e x.tsv ] || fail "a refused run left an output"

echo "hostile: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
