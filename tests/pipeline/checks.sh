# What guards.sh and hostile.sh share (sourced): a scratch folder W, removed on exit, as the
# working directory; the counts; and expect CODE PATTERN -- command...: the exit code, a regex
# the one-line message must match (an empty PATTERN: nothing on stderr).
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W" || exit 1
fails=0 passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
expect() {
  local code=$1 pattern=$2
  shift 3
  "$@" >out.txt 2>err.txt
  local got=$? ok=1
  if [ -z "$pattern" ]; then [ -s err.txt ] && ok=0; else grep -Eq -- "$pattern" err.txt || ok=0; fi
  if [ "$got" -ne "$code" ] || [ "$(wc -l <err.txt)" -gt 1 ] || [ $ok -eq 0 ]; then
    fail "$* -> exit $got (want $code), stderr: $(head -c 300 err.txt)"
  else
    pass
  fi
}
