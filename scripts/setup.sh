#!/usr/bin/env bash
# Installs, from Debian packages only, whatever the build, the tests and the figures need and
# the machine lacks. Safe to run again: it installs nothing that is already there.
set -euo pipefail

packages=(
  cmake ninja-build g++ make pkg-config          # build
  binutils                                        # objdump, for bench/instruction_mix.py and prefetch_check.py
  libtomlplusplus-dev libcli11-dev libfmt-dev     # config, command line, formatting
  nlohmann-json3-dev                              # summary.json, claims.json
  libgtest-dev libgmock-dev libbenchmark-dev      # tests and benchmarks
  libomp-dev                                      # OpenMP runtime headers (g++ ships libgomp)
  python3 python3-numpy python3-matplotlib python3-scipy  # figures and report, through /usr/bin/python3
  bc                                              # arithmetic of bench/scaling.sh and bench/lammps_compare.sh
  clang libclang-rt-14-dev                        # the libFuzzer target (fuzz/, make test-sanitize)
  openmpi-bin libopenmpi-dev                      # shearbox sweep over MPI ranks
)
# The benchmarks' own tools, only when asked (make bench sets the first; bench/lammps_compare.sh and
# bench/thread_costs.sh set theirs when run alone and the tool is missing).
[ "${SHEARBOX_WITH_LAMMPS:-0}" = 1 ] && packages+=(lammps)
[ "${SHEARBOX_WITH_PERF:-0}" = 1 ] && packages+=(linux-perf)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: these Debian packages are missing and installing them needs root: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
