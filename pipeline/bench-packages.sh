#!/bin/bash
# make bench-packages: how long the packages of a first make all take to install, on a scratch
# Debian 12 (bookworm) root made by debootstrap (minbase) from this machine's own apt sources:
#  1. the base set that a machine of this project's kind already has (g++, cmake, make, git,
#     GoogleTest; .library's machine notes), installed first and timed apart;
#  2. then pipeline/install-deps.sh, which make all runs before its first build: the packages
#     themselves (apt-get update, download and install), the line that the README's run time adds
#     to the tools' build and the study (doc/performance.md, section 2).
# As root, with debootstrap (installed if missing) and access to the Debian mirror. Prints the
# table and writes OUT/bench/packages.txt.
# Usage: bench-packages.sh OUT
set -eu
OUT=$1
[ "$(id -u)" -eq 0 ] || { echo "bench-packages: needs root (debootstrap, chroot)" >&2; exit 2; }
command -v debootstrap >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap >/dev/null
mirror=$(awk '/^URIs:/ { print $2; exit }' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
R=$(mktemp -d /tmp/fibnet-packages.XXXXXX)
trap 'umount "$R/proc" 2>/dev/null || true; rm -rf "$R" "$R.log"' EXIT
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
t=$(now)
debootstrap --variant=minbase bookworm "$R" "${mirror:-http://deb.debian.org/debian}" >"$R.log" 2>&1 || { tail -n 5 "$R.log"; exit 1; }
t_root=$(since "$t")
# (this machine's sources: the same suites, updates and security, as the machine itself)
[ -f /etc/apt/sources.list.d/debian.sources ] && cp /etc/apt/sources.list.d/debian.sources "$R/etc/apt/sources.list.d/" && rm -f "$R/etc/apt/sources.list"
mount -t proc proc "$R/proc"
in_root() { chroot "$R" /usr/bin/env DEBIAN_FRONTEND=noninteractive /bin/sh -c "$1" >>"$R.log" 2>&1 || { tail -n 5 "$R.log"; exit 1; }; }
t=$(now)
in_root "apt-get update -qq && apt-get install -y -qq --no-install-recommends g++ cmake make git libgtest-dev ca-certificates >/dev/null && apt-get clean"
t_base=$(since "$t")
cp pipeline/install-deps.sh "$R/root/"
t=$(now)
in_root "sh /root/install-deps.sh"
t_deps=$(since "$t")
n=$(chroot "$R" dpkg-query -W -f='${Status}\n' | grep -c "install ok installed")
rm -f "$R.log"
mkdir -p "$OUT/bench"
{
  echo "# machine = $(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo); mirror ${mirror:-http://deb.debian.org/debian}"
  echo "# date = $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo
  echo "## packages: a scratch Debian 12 root (debootstrap --variant=minbase bookworm), wall seconds"
  echo "the root itself (debootstrap)                                  $t_root"
  echo "the machine's base set (g++ cmake make git libgtest-dev)       $t_base"
  echo "pipeline/install-deps.sh (what make all installs first)         $t_deps"
  echo "packages installed in the end                                  $n"
} >"$OUT/bench/packages.txt.tmp"
mv "$OUT/bench/packages.txt.tmp" "$OUT/bench/packages.txt"
cat "$OUT/bench/packages.txt"
