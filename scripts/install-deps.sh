#!/usr/bin/env bash
# Install every Debian package slopelab builds, tests and plots with (the
# list below says what each one is for). Idempotent: when everything is present it
# returns in well under a second without touching apt. Non-interactive; run
# as root (or with sudo available).
# Usage: scripts/install-deps.sh [--sanitizers]
#   --sanitizers  also the tools of scripts/sanitize.sh and scripts/fuzz.sh
set -euo pipefail

packages=(
  # toolchain: a bare Debian 12 has no compiler
  build-essential cmake pkg-config ccache python3 git
  # finite elements (seepage, SRM, footing); brings OpenMPI, p4est, PETSc, Trilinos
  libdeal.ii-dev
  # dense / small linear algebra (SPH tensors, LEM systems)
  libeigen3-dev
  # the normal distribution's CDF and inverse for probabilistic analyses (Boost.Math) and the
  # CRC-32 that guards checkpoints against damage (Boost.CRC); both header-only
  libboost-dev
  # sparse direct solvers (UMFPACK / CHOLMOD)
  libsuitesparse-dev
  # an optimised BLAS/LAPACK behind the Debian alternatives: UMFPACK's LU
  # spends most of its time in dgemm, and the reference BLAS that
  # libblas3 provides made half of the FE strength-reduction time
  # (docs/performance.md). Serial build: the ranks and OpenMP threads are
  # ours to place, and a threaded BLAS inside them would oversubscribe.
  libopenblas0-serial
  # section polygons, validation, constrained Delaunay meshing
  libcgal-dev
  # SPH snapshots and checkpoints: the OpenMPI HDF5 that deal.II links
  libhdf5-openmpi-dev
  # case files, command line, JSON summaries
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  # tests and micro-benchmarks
  libgtest-dev libbenchmark-dev
  # figures and reports (used through /usr/bin/python3)
  python3-matplotlib python3-h5py python3-numpy
  # the performance page writes size variants of committed case files (scripts/performance_page.py)
  python3-toml
  # the study report's test opens the page in headless Chromium (every figure must load)
  chromium
)
if [[ "${1:-}" == "--sanitizers" ]]; then
  packages+=(
    # libFuzzer and ThreadSanitizer come with clang; llvm brings llvm-symbolizer
    # (readable sanitizer stacks) and llvm-profdata / llvm-cov (fuzzing coverage)
    clang llvm
    # LLVM's OpenMP runtime and its Archer tool, which tells ThreadSanitizer
    # about OpenMP's barriers and locks (GCC's libgomp is not instrumented)
    libomp-dev
  )
fi

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
