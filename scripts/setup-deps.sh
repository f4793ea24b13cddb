#!/usr/bin/env bash
# Installs the Debian packages rodflow needs, and only those that are missing.
# Idempotent and silent when everything is present. Needs root (or sudo) only when installing.
set -euo pipefail
packages=(g++ cmake make pkg-config zlib1g-dev libdeflate-dev libssl-dev libhdf5-dev libeigen3-dev libgsl-dev libceres-dev
          libgtest-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev gnuplot-nox
          liggghts openmpi-bin python3-numpy help2man man-db
          python3-gsd paraview python3-paraview xvfb python3-mdanalysis  # the export readers' tests (docs/export.md)
          python3-h5py  # the H5MD layout and MDAnalysis H5MD tests (docs/trajectory-schema.md)
          slurm-wlm munge  # the private Slurm of tests/campaign/test_slurm_executor.cpp
          libpmix-dev)  # srun --mpi=pmix: Slurm's mpi/pmix plugin loads libpmix.so, which only the -dev package ships
# --fuzz: also clang and its libFuzzer, for the fuzz build (tests/fuzz/README.md).
[ "${1:-}" = "--fuzz" ] && packages+=(clang-14 libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "rodflow: installing missing Debian packages: ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >&2
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
