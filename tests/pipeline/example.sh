#!/bin/bash
# The README's worked example (block "example", made by pipeline/example.sh) runs as pasted: its
# "$ " lines, taken from the README as text, run one after another in a clean shell (env -i) from
# a root that has the repository's build/ and data/ and an empty out/, as a user's fresh clone
# after make all has them; what they print is the block's other lines, every number to the last
# digit. A change in any tool's answer or output, or a command that no longer runs as written,
# fails here until make readme.
# Usage: example.sh REPO_ROOT
set -eu
ROOT=$1
cd "$ROOT"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
awk '$0 == "<!-- end example -->" { on = 0 } on { print } $0 == "<!-- begin example -->" { on = 1 }' README.md >"$W/readme.md"
[ -s "$W/readme.md" ] || { echo "FAIL: no block 'example' in README.md"; exit 1; }
mkdir -p "$W/root/out" && ln -s "$ROOT/build" "$W/root/build" && ln -s "$ROOT/data" "$W/root/data"
# The block as a script: each "$ " line echoed as the README shows it, then run as written.
script=
while IFS= read -r line; do
  case "$line" in '$ '*) c=${line#\$ }; script+="printf '%s\\n' $(printf '%q' "$line"); $c"$'\n' ;; esac
done <"$W/readme.md"
[ -n "$script" ] || { echo "FAIL: the README's example has no commands"; exit 1; }
# (the block's commands' exit status is the check's, not the closing fence's)
( echo '```'; (cd "$W/root" && env -i HOME="$W/root" PATH=/usr/bin:/bin bash -e -c "$script") 2>&1; rc=$?; echo '```'; exit $rc ) >"$W/made.md" ||
  { echo "FAIL: the README's example did not run as pasted:"; tail -n 5 "$W/made.md"; exit 1; }
if ! diff "$W/readme.md" "$W/made.md" >"$W/diff.txt"; then
  echo "FAIL: the README's example, run as pasted, prints otherwise (make readme):"; head -n 20 "$W/diff.txt"; exit 1
fi
# doc/tools.md's command for the example's HiAg solution in ParaView, as the document shows it
# (two lines), after the example: its .vtp read back by VTK's own reader has a line per fibre and
# the solution's mean fibre stretch (the unweighted mean over the fibres).
vtp_cmd=$(grep -A1 '^    fn-solve --config data/model.txt --network out/example/s1.net' doc/tools.md | sed 's/^    //; s/\\$//' | tr '\n' ' ')
[ -n "$vtp_cmd" ] || { echo "FAIL: no fn-solve --vtp command for the example in doc/tools.md"; exit 1; }
(cd "$W/root" && env -i HOME="$W/root" PATH="$W/root/build/bin:/usr/bin:/bin" bash -e -c "$vtp_cmd") ||
  { echo "FAIL: doc/tools.md's command did not run: $vtp_cmd"; exit 1; }
want=$(build/bin/fn-report fields "$W/root/out/example/HiAg.sol" --fields fibres,mean_fibre_stretch --output - | tr '\n' ' ')
/usr/bin/python3 - "$W/root/out/example/HiAg.vtp" $want <<'PY' || { echo "FAIL: the example's HiAg .vtp against its solution"; exit 1; }
import sys, vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
d = r.GetOutput(); s = d.GetCellData().GetArray("stretch")
n, mean = int(sys.argv[2]), float(sys.argv[3])
got = sum(s.GetValue(i) for i in range(s.GetNumberOfTuples())) / s.GetNumberOfTuples()
ok = d.GetNumberOfLines() == n and abs(got - mean) <= 1e-12 * mean
print(("" if ok else "FAIL: ") + "example HiAg .vtp: %d lines (solution: %d fibres), mean stretch %.15g (solution: %.15g)" % (d.GetNumberOfLines(), n, got, mean))
sys.exit(0 if ok else 1)
PY
echo "example: the README's worked example, $(grep -c '^\$ ' "$W/readme.md") commands, runs as pasted and prints what it shows, and doc/tools.md's .vtp of its HiAg solution reads back in VTK; 2 passed, 0 failed"
