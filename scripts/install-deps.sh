#!/usr/bin/env bash
# Installs every Debian 12 package Rummage needs, from a minimal Debian 12, as root.
# Idempotent: packages already present are left alone; safe to run before every build.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache git pkg-config ca-certificates
  # inference core
  libeigen3-dev libceres-dev libgoogle-glog-dev libgflags-dev liboctomap-dev
  # command line, JSON, logging
  libcli11-dev nlohmann-json3-dev libfmt-dev
  # tests and micro-benchmarks
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  # sanitizers and fuzzing (the asan preset: clang-16 with ASan, UBSan and libFuzzer)
  clang-16 libfuzzer-16-dev libclang-rt-16-dev
  # MuJoCo world, headless EGL rendering (Mesa llvmpipe on CPU-only machines), robot models, planning
  libmujoco-dev libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libglx-mesa0 liburdfdom-dev libconsole-bridge-dev libompl-dev
  # the real single-node Slurm test of sharded suites (tests/benchmark/slurm_cluster_test.sh)
  slurm-wlm munge
  # videos
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  # plots
  python3 python3-matplotlib python3-numpy
  # the Python module (pybind11) and its pytest suites
  python3-dev pybind11-dev python3-pybind11 python3-pytest
  # throughput tracked against baselines (scripts/bench-track.sh): Google Benchmark's compare.py and its U test
  libbenchmark-tools python3-scipy
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present" >&2
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if ! command -v sudo >/dev/null 2>&1; then
    echo "install-deps: missing packages (${missing[*]}); run as root to install them" >&2
    exit 1
  fi
  SUDO="sudo"
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
