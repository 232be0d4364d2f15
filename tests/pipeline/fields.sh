#!/bin/bash
# fn-report fields, what the scripts read from the project's files through the files' own readers
# (no script knows a format): a solution's fields and a configuration file's values one a line, as
# the file writes them; a table's columns by name, a row a line, every block's rows, and a data
# table's (data/groups.txt) by its header's names; fn-report
# collapse from the runs' own files (solutions, and the outcomes of refused solves); fn-report
# tabulate, a script's plain rows as a table; fn-report
# diff-fields, two files' fields within a tolerance (what the checks compare). Refused with
# one line and exit 2: a field that is not there, an empty name, no --fields, a file that is none
# of these.
# Usage: fields.sh BIN
set -u
BIN=$1
source "$(dirname "$0")/checks.sh"  # a scratch folder W, entered; pass, fail, expect
check() { if eval "$1"; then pass; else fail "$2"; fi; }
fields() { "$BIN/fn-report" fields "$1" --fields "$2" --output -; }

"$BIN/fn-generate" --seed 1 --density 20 --points p.pts --output raw.net && "$BIN/fn-prestretch" --input raw.net --stretch 1.5 --output rve.net || exit 1
"$BIN/fn-solve" --network rve.net --G 110 --label LoAg --output a_G110.sol --outcome a_G110.out && "$BIN/fn-solve" --network rve.net --G 720 --output a_G720.sol || exit 1
# A solution's fields, in the order asked, each as the file has it (a label as given).
got=$(fields a_G110.sol J,status,label | tr '\n' ' ')
want="$(grep '^J ' a_G110.sol | cut -d' ' -f2) converged $(grep '^label ' a_G110.sol | cut -d' ' -f2) "
check "[ \"$got\" = \"$want\" ]" "the solution's J,status,label: '$got', the file's '$want'"
check "[ \"\$(fields a_G110.out status)\" = converged ]" "an outcome's status: $(fields a_G110.out status 2>&1)"
# A configuration file's values, as written (0.1, not 0.10000000000000001).
printf '# a study\nB = 5   # nonlinearity\nnu_m = 0.1\nwords = a b\n' >my.cfg
check "[ \"\$(fields my.cfg nu_m,B,words | tr '\n' ' ')\" = '0.1 5 a b ' ]" "a config's values: $(fields my.cfg nu_m,B,words 2>&1 | tr '\n' ' ')"
# A table's columns by name, a row a line, tab-separated; every block's rows.
"$BIN/fn-summarize" --output runs.tsv a_G110.sol a_G720.sol || exit 1
check "[ \"\$(fields runs.tsv G_Pa,run | tr '\t\n' ': ')\" = '110:a_G110 720:a_G720 ' ]" "a summary's G_Pa,run: $(fields runs.tsv G_Pa,run 2>&1 | tr '\t\n' ': ')"
# A data table's columns by the names of its "# columns =" line (data/groups.txt's kind), a row a
# line; a row of another length, or a column it has not, refused.
printf '# fibnet data: groups\n# columns = label G_Pa nu_m\nNoAg 0 0.1\nHiAg 720 0.1\n' >groups.txt
check "[ \"\$(fields groups.txt G_Pa,label | tr '\t\n' ': ')\" = '0:NoAg 720:HiAg ' ]" "a data table's G_Pa,label: $(fields groups.txt G_Pa,label 2>&1 | tr '\t\n' ': ')"
printf '# fibnet data: groups\n# columns = label G_Pa nu_m\nNoAg 0 0.1\nHiAg 720\n' >short.txt
expect 2 "^fn-report: short.txt:4: 2 columns, the header names 3 \(label G_Pa nu_m\)$" -- "$BIN/fn-report" fields short.txt --fields label --output -
expect 2 "^fn-report: groups.txt: no column 'G' \(its columns: label G_Pa nu_m\)$" -- "$BIN/fn-report" fields groups.txt --fields G --output -
# One block of a table (--block NAME): its rows alone; a block it has not refused.
printf '# fibnet stats 2\n\n# block describe: d\ngroup\tmean\nA\t1\n\n\n# block anova: a\ntest\tp\nF\t0.5\n# end\n' >blocks.txt
check "[ \"\$(fields blocks.txt group,mean 2>/dev/null | tr '\t\n' ': ')\" = '' ] && [ \"\$($BIN/fn-report fields blocks.txt --block describe --fields group,mean --output - | tr '\t\n' ': ')\" = 'A:1 ' ]" \
  "--block describe: $($BIN/fn-report fields blocks.txt --block describe --fields group,mean --output - 2>&1 | tr '\t\n' ': ')"
expect 2 "^fn-report: blocks.txt: no block 'posthoc'$" -- "$BIN/fn-report" fields blocks.txt --block posthoc --fields test --output -
expect 2 "^fn-report: a_G110.sol: --block names a table's block; this is a solution file$" -- "$BIN/fn-report" fields a_G110.sol --block describe --fields J --output -
# fn-report tabulate: a script's plain rows as a table of its --kind, the tool's header and
# columns, read back by name; a row of another length refused with its line, as is a kind that is
# not a word.
printf '100 0.25 9 NoAg\n\n# a comment\n1000 2.5 12 HiAg\n' >rows.txt
expect 0 "" -- "$BIN/fn-report" tabulate rows.txt --kind scaling --fields fibres,time_s,peak_MiB,group --output scaling.txt
check "[[ \"\$(head -n 2 scaling.txt | tr '\n' ' ')\" == '# fibnet scaling 2 # tool = fn-report '* ]] && [ \"\$(fields scaling.txt group,fibres | tr '\t\n' ': ')\" = 'NoAg:100 HiAg:1000 ' ]" \
  "tabulate: $(head -n 2 scaling.txt | tr '\n' ' '); $(fields scaling.txt group,fibres 2>&1 | tr '\t\n' ': ')"
printf '100 0.25 9 NoAg\n1000 2.5 12\n' >short-rows.txt
expect 2 "^fn-report: short-rows.txt:2: 3 values, expected 4 \(--fields fibres,time_s,peak_MiB,group\)$" -- "$BIN/fn-report" tabulate short-rows.txt --kind scaling --fields fibres,time_s,peak_MiB,group --output t.txt
expect 2 "^fn-report: --kind 'Scaling 2': a lower-case word" -- "$BIN/fn-report" tabulate rows.txt --kind 'Scaling 2' --fields fibres,time_s,peak_MiB,group --output t.txt
check "[ ! -e t.txt ]" "a refused tabulate left t.txt"
# Refusals: one line, exit 2, naming the file or the option.
expect 2 "^fn-report: a_G110.sol: no field 'nope'$" -- "$BIN/fn-report" fields a_G110.sol --fields J,nope --output -
expect 2 "^fn-report: my.cfg: no value 'nope'$" -- "$BIN/fn-report" fields my.cfg --fields nope --output -
expect 2 "runs.tsv.*nope" -- "$BIN/fn-report" fields runs.tsv --fields nope --output -
expect 2 "an empty name" -- "$BIN/fn-report" fields a_G110.sol --fields J,,status --output -
expect 2 "--fields NAME,... is required" -- "$BIN/fn-report" fields a_G110.sol --output -
expect 2 "^fn-report: p.pts: " -- "$BIN/fn-report" fields p.pts --fields x --output -

# fn-report collapse from the runs' files: a solved run's smaller lateral stretch at its G, a
# refused one's status (made-up: fn-solve's files with the status, or the stretches / 100 at G / 100:
# lambda_lat ~ G^1), none: no rows.
cp a_G110.sol s1_B30_G100.sol
l2=$(fields a_G110.sol lambda2) l3=$(fields a_G110.sol lambda3)
sed "s/^lambda2 .*/lambda2 $(awk -v a="$l2" 'BEGIN { printf "%.17g", a / 100 }')/; s/^lambda3 .*/lambda3 $(awk -v a="$l3" 'BEGIN { printf "%.17g", a / 100 }')/" a_G110.sol >s1_B30_G1.sol
sed 's/^status converged$/status unresolved/' a_G110.out >s1_B30_G10.out
expect 0 "" -- "$BIN/fn-report" collapse s1_B30_G100.sol s1_B30_G10.out s1_B30_G1.sol --output collapse.tsv
lat=$(awk -v a="$l2" -v b="$l3" 'BEGIN { printf "%.4g", a < b ? a : b }')
check "[ \"\$(fields collapse.tsv case,lat_G100,lat_G10,exponent,refused | tr '\t' ' ')\" = 's1_B30 $lat - 1.000 G10:unresolved' ]" \
  "the collapse row: $(fields collapse.tsv case,lat_G100,lat_G10,exponent,refused 2>&1 | tr '\t' ' ') (lateral $lat)"
expect 0 "" -- "$BIN/fn-report" collapse --output none.tsv
check "out=\$(fields none.tsv case) && [ -z \"\$out\" ]" "no runs: rows $(fields none.tsv case 2>&1)"

# A network's node and fibre columns, a row a line, as the file has them; names of both kinds, or
# the id alone, refused.
printf '# fibnet network 1\n# tool = test\n\n# nodes = 3\n# columns = id x y z face\n0 -0.5 0 0 1\n1 0.5 0 0 2\n2 0.1 0.2 -0.25 0\n\n\n# fibres = 2\n# columns = id a b\n0 0 2\n1 2 1\n# end\n' >n.net
check "[ \"\$(fields n.net id,face | tr '\t\n' ' ;')\" = '0 1;1 2;2 0;' ]" "the nodes' faces: $(fields n.net id,face 2>&1 | tr '\t\n' ' ;')"
check "[ \"\$(fields n.net a,b | tr '\t\n' ' ;')\" = '0 2;2 1;' ]" "the fibres' ends: $(fields n.net a,b 2>&1 | tr '\t\n' ' ;')"
check "[ \"\$(fields n.net z)\" = \"\$(printf '0\n0\n-0.25')\" ]" "the nodes' z: $(fields n.net z 2>&1 | tr '\n' ' ')"
expect 2 "of one kind" -- "$BIN/fn-report" fields n.net --fields face,a --output -
expect 2 "of one kind" -- "$BIN/fn-report" fields n.net --fields id --output -
expect 2 "of one kind" -- "$BIN/fn-report" fields n.net --fields s1 --output -

# fn-report diff-fields: each number within rtol |A| + atol, a field in one file only a difference.
expect 0 "" -- "$BIN/fn-report" diff-fields a_G110.sol a_G110.sol --rtol 0 --output -
J=$(fields a_G110.sol J)
sed "s/^J .*/J $(awk -v J="$J" 'BEGIN { printf "%.17g", J * (1 + 1e-7) }')/" a_G110.sol >near.sol
expect 0 "" -- "$BIN/fn-report" diff-fields a_G110.sol near.sol --rtol 1e-6 --output -
"$BIN/fn-report" diff-fields a_G110.sol near.sol --rtol 1e-8 --output - 2>err.txt; code=$?
check "[ $code -eq 1 ] && grep -q '^J: $J in a_G110.sol, ' err.txt && [ \"\$(grep -c ': ' err.txt)\" -eq 2 ]" "J x (1 + 1e-7) at rtol 1e-8: exit $code, $(head -c 300 err.txt)"
expect 0 "" -- "$BIN/fn-report" diff-fields a_G110.sol near.sol --fields poisson,status --rtol 0 --output -
# --skip: the fields named, and with a final '*' every field they begin, left out.
expect 0 "" -- "$BIN/fn-report" diff-fields a_G110.sol near.sol --skip poisson,J --rtol 0 --output -
expect 0 "" -- "$BIN/fn-report" diff-fields a_G110.sol near.sol --skip 'J*' --rtol 0 --output -
"$BIN/fn-report" diff-fields a_G110.sol near.sol --skip 'Jx*,poisson' --rtol 1e-8 --output - 2>err.txt; code=$?
check "[ $code -eq 1 ] && grep -q '^J: ' err.txt" "--skip 'Jx*' left J out: exit $code, $(head -c 300 err.txt)"
printf 'a 1\nb 2\n' >k1.txt && printf 'a 1.0000001\nc 2\n' >k2.txt
"$BIN/fn-report" diff-fields k1.txt k2.txt --rtol 1e-6 --output - 2>err.txt; code=$?
check "[ $code -eq 1 ] && grep -q '^b: only in k1.txt' err.txt && grep -q '^c: only in k2.txt' err.txt && ! grep -q '^a:' err.txt" "key files: exit $code, $(head -c 300 err.txt)"

echo "fields: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
