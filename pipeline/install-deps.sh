#!/bin/sh
# Installs what fibnet needs to build, test and draw, where it is missing (Debian 12 packages).
# Run by the Makefile before the first build; does nothing when everything is present.
set -eu
PACKAGES="cmake make ninja-build g++ libeigen3-dev libqhull-dev libboost-dev libboost-program-options-dev \
libgsl-dev libgtest-dev gnuplot-nox libsuitesparse-dev libopenblas0-pthread libhypre-dev nettle-dev git time"
# "install-deps.sh test": also what make test needs beside the tools (VTK's Python reader, which
# reads fn-solve --vtp back: tests/pipeline/vtk.sh; Open MPI's mpirun, which starts a solve on 2
# ranks: tests/pipeline/mpi.sh).
[ "${1:-}" = test ] && PACKAGES="$PACKAGES python3-vtk9 openmpi-bin"
# "install-deps.sh fuzz": also what make fuzz needs (clang and its libFuzzer runtime).
[ "${1:-}" = fuzz ] && PACKAGES="$PACKAGES clang libclang-rt-14-dev"
# "install-deps.sh slurm": also what make test-slurm needs (Slurm 22.05 and munge; installing
# them starts no daemon).
[ "${1:-}" = slurm ] && PACKAGES="$PACKAGES slurmctld slurmd slurm-client munge python3"
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "install-deps: installing:$missing" >&2
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "install-deps: missing packages:$missing (run as root, or install them)" >&2; exit 1; fi
else SUDO=""; fi
# apt_get ARGS...: apt-get, waiting while another package manager holds its lock (apt-get itself
# fails at once, "Could not get lock ..."): up to FIBNET_LOCK_WAIT seconds (default 600), saying
# so once, then failing with the reason.
LOCK_WAIT=${FIBNET_LOCK_WAIT:-600}
err=$(mktemp)
trap 'rm -f "$err"' EXIT
apt_get() {
  waited=0
  while :; do
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get "$@" 2>"$err" && return 0
    grep -Eq 'Could not get lock|Unable to acquire the dpkg frontend lock|Unable to lock directory' "$err" || { cat "$err" >&2; return 1; }
    holder=$(grep -Eo 'held by process [0-9]+( \([^)]*\))?' "$err" | head -n 1)
    if [ "$waited" -ge "$LOCK_WAIT" ]; then
      echo "install-deps: another package manager still holds the package lock after ${LOCK_WAIT} s${holder:+ ($holder)}; run make again when it is done (FIBNET_LOCK_WAIT sets the wait)" >&2
      return 1
    fi
    [ "$waited" -eq 0 ] && echo "install-deps: another package manager holds the package lock${holder:+ ($holder)}; waiting for it, up to ${LOCK_WAIT} s" >&2
    sleep 1
    waited=$((waited + 1))
  done
}
apt_get update -qq
# shellcheck disable=SC2086
apt_get install -y -qq --no-install-recommends $missing >/dev/null
