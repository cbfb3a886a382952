#!/usr/bin/env bash
# Installs the Debian 12 packages dhsim builds against, when they are missing. Idempotent; run as
# root (or with sudo available) on a fresh machine. --sanitizers adds clang and its sanitizer and
# libFuzzer runtime (scripts/test-sanitized.sh, scripts/fuzz.sh).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libsimbody-dev coinor-libipopt-dev libeigen3-dev libsundials-dev libassimp-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libplplot-dev plplot-driver-cairo
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev
  # Open MPI: `mpirun dhsim sweep` across ranks and machines.
  libopenmpi-dev openmpi-bin
  # Serial OpenBLAS replaces the reference BLAS under MUMPS: measured on a 30-DOF, 101-point
  # collocation KKT, Ipopt's linear algebra took 2.2x less time (0.42 -> 0.19 s per iteration).
  libopenblas0-serial
)
if [ "${1:-}" = "--sanitizers" ]; then
  packages+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "dhsim: all build dependencies are installed"
  exit 0
fi

echo "dhsim: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
