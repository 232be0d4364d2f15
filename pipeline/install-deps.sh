#!/bin/sh
# Installs what fibnet needs to build, test and draw, where it is missing (Debian 12 packages).
# Run by the Makefile before the first build; does nothing when everything is present.
set -eu
PACKAGES="cmake make ninja-build g++ libeigen3-dev libqhull-dev libboost-dev libboost-program-options-dev \
libgsl-dev libgtest-dev gnuplot-nox libsuitesparse-dev libopenblas0-pthread nettle-dev git time"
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
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
# shellcheck disable=SC2086
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
