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
  # report.html: Node.js builds its viewer (npm fetches three.js and esbuild at the versions
  # studies/report/report_viewer/package-lock.json pins); the tests open the pages in headless Chromium.
  nodejs chromium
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

# npm comes with Node.js from some sources (NodeSource's nodejs) and as Debian's own package
# otherwise; Debian's npm conflicts with the former.
install_npm=0
if ! command -v npm >/dev/null 2>&1; then install_npm=1; fi

if [ ${#missing[@]} -eq 0 ] && [ $install_npm -eq 0 ]; then
  echo "dhsim: all build dependencies are installed"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  echo "dhsim: installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if ! command -v npm >/dev/null 2>&1; then
  echo "dhsim: installing npm"
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends npm
fi
