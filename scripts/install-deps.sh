#!/usr/bin/env bash
# Installs every Debian package gopla needs. Idempotent: packages already present
# are not touched, and `apt-get update` runs only when something is missing.
set -euo pipefail

# Kernel, command line, tests, fuzzing and sanitizer builds.
packages=(
  build-essential cmake pkg-config git
  libyaml-cpp-dev libboost-dev libspdlog-dev libfmt-dev libcli11-dev
  nlohmann-json3-dev libvalijson-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-format clang-tidy libclang-rt-14-dev
  # Geometry layer: scenes and clouds, images, collision, ray casting, meshes,
  # category similarity. libopenmpi-dev: Debian's VTK (pulled in by PCL) needs MPI::MPI_C.
  libpcl-dev libopenmpi-dev libopencv-dev libpng-dev libfcl-dev libembree-dev libassimp-dev
  wordnet-base wordnet-dev
  # Data generation across processes: mpirun -np N gopla datagen (GOPLA_MPI).
  openmpi-bin
  # Placement stages: local pose refinement, nearest-neighbour queries.
  libnlopt-cxx-dev libnanoflann-dev
  # HTTP plugins (LLM translator, open-vocabulary detector) and their loopback test server.
  libcurl4-openssl-dev libcpp-httplib-dev
  # Learned stages (core/nn, the perceiver mapper, the diffusion planner, gopla train):
  # CPU libtorch; libgloo-dev: the headers of its c10d Gloo backend (multi-process
  # training); OpenBLAS behind libblas.so.3 (reference BLAS is ~5x slower).
  libtorch-dev libgloo-dev libopenblas0-pthread
  # The Python package `gopla` (pybind11) and its tests.
  pybind11-dev python3-dev python3-numpy python3-pytest
)

missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
