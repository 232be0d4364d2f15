# What the checks on the repository's own data share (sourced after ROOT=REPO_ROOT): the tools
# (BIN), a scratch folder W removed on exit, and value KEY, a value of data/calibration.txt.
BIN=$ROOT/build/bin
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
value() { "$BIN/fn-report" fields "$ROOT/data/calibration.txt" --fields "$1" --output -; }
