#!/usr/bin/env bash
# Installs the Debian 12 packages kitewake needs to build, test and run.
# Idempotent and non-interactive: packages already present are skipped, and
# nothing is downloaded when everything is installed.
set -euo pipefail

packages=(
  # toolchain
  g++ make cmake pkg-config git ca-certificates
  # numerics and solvers
  libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev libsuitesparse-dev
  # an optimized BLAS for MUMPS (Ipopt's linear solver): it takes over
  # libblas.so.3 through Debian's alternatives; the wake-aware OCP's KKT
  # systems are nearly dense and factorize several times faster with it
  libopenblas0-pthread
  # LAPACK and MUMPS' headers for the KKT benchmark (dense and banded
  # factorizations of the matrix MUMPS factorizes)
  liblapack-dev libmumps-seq-dev
  # the fuzz targets (tests/fuzz): clang with libFuzzer and the sanitizers
  clang libclang-rt-14-dev
  # Boost headers: Boost.DLL (plugins) and Boost.Math (elliptic integrals)
  libboost-dev
  # config, CLI, formatting, JSON
  libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # mpirun for sweeps across ranks (`mpirun -np N kitewake sweep ...`)
  openmpi-bin libopenmpi-dev
  # plots (PNG figures)
  python3 python3-matplotlib python3-numpy
  # the Python module (import kitewake) and its tests
  pybind11-dev python3-dev python3-pytest python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
