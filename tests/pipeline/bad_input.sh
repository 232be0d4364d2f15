#!/bin/bash
# Bad input to every tool: exit 2, one line on stderr that names the problem (and the file and
# line, for a file), and no output file, not even a temporary one.
# Usage: bad_input.sh BIN_DIR
set -u
BIN=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
fails=0 passes=0

# expect CODE PATTERN OUTPUT -- command...: the exit code, a regex the message must match, the
# output that must not exist.
expect() {
  local code=$1 pattern=$2 out=$3
  shift 4
  "$@" >"$W/stdout" 2>"$W/stderr"
  local got=$? lines
  lines=$(wc -l <"$W/stderr")
  if [ "$got" -ne "$code" ] || [ "$lines" -ne 1 ] || ! grep -Eq -- "$pattern" "$W/stderr" || [ -e "$out" ] ||
     compgen -G "$out.tmp.*" >/dev/null; then
    echo "FAIL: $* -> exit $got (want $code), stderr: $(head -c 300 "$W/stderr")"
    fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
  rm -f "$out"
}

# A small valid pipeline to break.
"$BIN/fn-generate" --seed 1 --density 20 --points "$W/p.pts" --output "$W/raw.net" || exit 1
"$BIN/fn-prestretch" --input "$W/raw.net" --stretch 1.5 --output "$W/rve.net" || exit 1
"$BIN/fn-solve" --network "$W/rve.net" --output "$W/a.sol" || exit 1
"$BIN/fn-summarize" --output "$W/sum.tsv" "$W/a.sol" || exit 1
O="$W/out"

# fn-generate
expect 2 "--density: must be in \(0, 6250000\], got 0" "$O" -- "$BIN/fn-generate" --seed 1 --density 0 --points "$O" --output "$O.net"
expect 2 "--density: must be in \(0, 6250000\], got -3" "$O" -- "$BIN/fn-generate" --seed 1 --density -3 --points "$O" --output "$O.net"
expect 2 "density" "$O" -- "$BIN/fn-generate" --seed 1 --density nan --points "$O" --output "$O.net"
expect 2 "seed" "$O" -- "$BIN/fn-generate" --density 10 --points "$O" --output "$O.net"
# (without --density the value was read missing: "boost::bad_any_cast", exit 1)
expect 2 "the option '--density' is required" "$O" -- "$BIN/fn-generate" --seed 1 --points "$O" --output "$O.net"
expect 2 "unrecognised option|unrecognized option" "$O" -- "$BIN/fn-generate" --seed 1 --density 10 --points "$O" --output "$O.net" --bogus

# fn-prestretch
printf '# fibnet network 1\n# nodes = 2\n0 0 0 0 0\n' >"$W/trunc.net"
expect 2 "trunc.net:3: truncated: node block has 1 of 2 lines" "$O" -- "$BIN/fn-prestretch" --input "$W/trunc.net" --stretch 1.5 --output "$O"
expect 2 "--stretch: must be in \[1, 100\]" "$O" -- "$BIN/fn-prestretch" --input "$W/raw.net" --stretch 0.5 --output "$O"
expect 2 "--stretch: must be in \[1, 100\]" "$O" -- "$BIN/fn-prestretch" --input "$W/raw.net" --stretch -1 --output "$O"
expect 2 "--omega11: must be in \(0, 1\)" "$O" -- "$BIN/fn-prestretch" --input "$W/raw.net" --omega11 1.5 --output "$O"
expect 2 "exactly one of" "$O" -- "$BIN/fn-prestretch" --input "$W/raw.net" --output "$O"
expect 2 "missing.net: cannot open" "$O" -- "$BIN/fn-prestretch" --input "$W/missing.net" --stretch 1.5 --output "$O"
: >"$W/empty.net"
expect 2 "empty.net:0: empty file" "$O" -- "$BIN/fn-prestretch" --input "$W/empty.net" --stretch 1.5 --output "$O"

# fn-solve: malformed, truncated, non-finite and empty networks; out-of-range parameters
# first_node FILE VALUE: set the x of the first node line to VALUE
first_node() { awk -v v="$2" '/^# columns = id x y z face/ { n = 1; print; next } n == 1 && !/^#/ { $2 = v; n = 2 } { print }' "$1"; }
line=$(grep -n '^# columns = id x y z face' "$W/rve.net" | cut -d: -f1); line=$((line + 1))
first_node "$W/rve.net" nan >"$W/nan.net"
expect 2 "nan.net:$line: x is not finite" "$O" -- "$BIN/fn-solve" --network "$W/nan.net" --output "$O"
first_node "$W/rve.net" 1.0.0 >"$W/garbage.net"
expect 2 "garbage.net:$line: x is not a number" "$O" -- "$BIN/fn-solve" --network "$W/garbage.net" --output "$O"
head -n 40 "$W/rve.net" >"$W/cut.net"
expect 2 "cut.net:[0-9]+: truncated" "$O" -- "$BIN/fn-solve" --network "$W/cut.net" --output "$O"
printf '# fibnet network 1\n# nodes = 0\n# fibres = 0\n# end\n' >"$W/none.net"
expect 2 "none.net: empty network: no fibres" "$O" -- "$BIN/fn-solve" --network "$W/none.net" --output "$O"
awk '/^# nodes/ {n=1} n && !/^#/ && NF==5 && $5 != 0 && !done { $(2 + int(($5 - 1) / 2)) = 0.25; done=1 } { print }' "$W/rve.net" >"$W/offface.net"
expect 2 "offface.net:[0-9]+: boundary node [0-9]+ is not on its face" "$O" -- "$BIN/fn-solve" --network "$W/offface.net" --output "$O"
printf '# fibnet network 1\n# nodes = 4\n0 -0.5 0 0 1\n1 0.5 0 0 2\n2 0 0.1 0 0\n3 0 0.2 0 0\n# fibres = 2\n0 0 1\n1 2 3\n# end\n' >"$W/island.net"
expect 2 "island.net:5: node 2 is not connected to the boundary" "$O" -- "$BIN/fn-solve" --network "$W/island.net" --output "$O"
printf '# fibnet network 1\n# nodes = 3\n0 -0.5 0 0 1\n1 0 0 0 0\n2 0.5 0 0 2\n# fibres = 3\n0 0 1\n1 1 2\n2 2 1\n# end\n' >"$W/dup.net"
expect 2 "dup.net:9: duplicate fibre" "$O" -- "$BIN/fn-solve" --network "$W/dup.net" --output "$O"
printf '# fibnet network 1\n# nodes = 3\n0 -0.5 0 0 1\n1 -0.5 0 0 0\n2 0.5 0 0 2\n# fibres = 2\n0 0 1\n1 1 2\n# end\n' >"$W/zero.net"
expect 2 "zero.net:7: zero-length fibre" "$O" -- "$BIN/fn-solve" --network "$W/zero.net" --output "$O"
expect 2 "--nu-m: must be in \(-1, 0.4999\], got 0.5" "$O" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$O" --nu-m 0.5
expect 2 "--nu-m: must be in \(-1, 0.4999\], got 0.7" "$O" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$O" --nu-m 0.7
expect 2 "--G: must be in \[0, 1e\+10\], got -1" "$O" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$O" --G -1
expect 2 "--lambda1: must be in \[0.1, 10\]" "$O" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$O" --lambda1 0
expect 2 "--lambda1: must be in \[0.1, 10\]" "$O" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$O" --lambda1 -1.1
expect 2 "--fibre-radius: must be in \(0, 10000\], got -35" "$O" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$O" --fibre-radius -35
expect 2 "--fibre-modulus: must be in \(0, 1e\+15\], got 0" "$O" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$O" --fibre-modulus 0
expect 2 "--B: must be in \[0, 200\]" "$O" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$O" --B -1
expect 2 "not a fibnet network file" "$O" -- "$BIN/fn-solve" --network "$W/p.pts" --output "$O"
expect 2 "--output: .*directory .*nodir. does not exist" "$W/nodir/x.sol" -- "$BIN/fn-solve" --network "$W/rve.net" --output "$W/nodir/x.sol"

# fn-summarize
head -n 20 "$W/a.sol" >"$W/cut.sol"
expect 2 "cut.sol:20: truncated: missing '# end'" "$O" -- "$BIN/fn-summarize" --output "$O" "$W/a.sol" "$W/cut.sol"
expect 2 "inputs" "$O" -- "$BIN/fn-summarize" --output "$O"
expect 2 "not a fibnet solution file" "$O" -- "$BIN/fn-summarize" --output "$O" "$W/rve.net"

# fn-stats
expect 2 "sum.tsv: no column 'bogus'" "$O" -- "$BIN/fn-stats" --input "$W/sum.tsv" --output "$O" --test bogus
sed '$d' "$W/sum.tsv" >"$W/cut.tsv"
expect 2 "cut.tsv:[0-9]+: truncated" "$O" -- "$BIN/fn-stats" --input "$W/cut.tsv" --output "$O"
awk -F'\t' -v OFS='\t' '!/^#/ && h++ { $3 = "x" } { print }' "$W/sum.tsv" >"$W/word.tsv"
expect 2 "word.tsv:[0-9]+: column 'network' is not a number|is not a number" "$O" -- "$BIN/fn-stats" --input "$W/word.tsv" --output "$O" --test network

# every tool: --help and --version exit 0
for t in fn-generate fn-prestretch fn-solve fn-summarize fn-stats; do
  if "$BIN/$t" --help >/dev/null && "$BIN/$t" --version | grep -q "^$t [0-9]"; then passes=$((passes + 1)); else
    echo "FAIL: $t --help/--version"; fails=$((fails + 1)); fi
done

echo "bad_input: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
