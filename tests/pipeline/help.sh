#!/bin/bash
# The tools' help as a new user reads it: every tool's --help has examples, and they run as
# printed, in the pipeline's order (fn-generate's output is fn-prestretch's input, and so on), in
# a scratch folder with data/ beside it; the usage line names every required option; a near-miss
# option is answered with the option meant; a missing positional input is named as the usage
# line names it, not as Boost's hidden '--inputs'; a label is echoed as given.
# Usage: help.sh REPO_ROOT
set -u
ROOT=$1
BIN=$ROOT/build/bin
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail, expect
check() { if eval "$1"; then pass; else fail "$2"; fi; }
ln -s "$ROOT/data" data
export PATH="$BIN:$PATH"
ran=0
for t in fn-generate fn-prestretch fn-solve fn-summarize fn-stats fn-report; do
  help=$("$t" --help)
  examples=$(awk '/^Examples?:$/ { on = 1; next } on && /^$/ { exit } on { sub(/^  /, ""); print }' <<<"$help")
  check "[ -n \"\$examples\" ]" "$t --help has no example"
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    ran=$((ran + 1))
    read -ra argv <<<"$line"
    if [ "${argv[0]}" = "$t" ] && "${argv[@]}" >ex.out 2>ex.err; then pass; else fail "$t's example '$line' failed: $(head -c 300 ex.err 2>/dev/null)"; fi
  done <<<"$examples"
  # Every option the usage line names is one the tool has.
  usage=$(head -n 1 <<<"$help")
  for o in $(grep -oE -- '--[a-z0-9-]+' <<<"$usage" | sort -u); do
    check "grep -qE -- '^  $o( |\$|,| \\[)|^  -[a-z] \\[ $o \\]' <<<\"\$help\"" "$t: the usage line names $o, which --help does not list"
  done
done
check "[ -s s1-HiAg.sol ] && [ -s s1-NoAg.vtp ] && [ -s stats.txt ] && grep -q '^B *= 5 ' my-model.txt" "the examples' outputs: $(ls)"
check "[ $ran -ge 9 ]" "only $ran examples ran"
# fn-prestretch's usage line names --config (the study's every prestretch reads it).
check "fn-prestretch --help | head -n 1 | grep -q -- '--config'" "fn-prestretch's usage line omits --config"

expect 2 "^fn-generate: usage: unrecognised option '--point'.*\(did you mean --points\?\)|^fn-generate: usage: .*'--point'.*\(did you mean --points\?\)" -- fn-generate --seed 1 --density 120 --point p.pts --output x.net
expect 2 "\(did you mean --network\?\)" -- fn-solve --netwrk s1.net --output x.sol
expect 2 "^fn-solve: usage: unrecognised option '--frobnicate' \(see --help\)$|^fn-solve: usage: [^(]*'--frobnicate'[^(]*\(see --help\)$" -- fn-solve --frobnicate --network s1.net --output x.sol
expect 2 "^fn-summarize: usage: no inputs given: fn-summarize --output TABLE RUN.sol\.\.\." -- fn-summarize --output x.tsv
check "! grep -q -- \"'--inputs'\" err.txt" "fn-summarize still names '--inputs': $(cat err.txt)"
expect 2 "^fn-solve: --label: must be .* got 'Lo Ag'$" -- fn-solve --network s1.net --label "Lo Ag" --output x.sol

echo "help: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
