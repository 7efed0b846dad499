#!/usr/bin/env bash
# Installs every dependency from Debian packages (run as root on a fresh
# Debian 12 machine), then configures and builds EDFLOW-VP into ./build.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  chromium
  clang-14
  cmake
  flatbuffers-compiler
  g++
  gcc-arm-none-eabi
  libbenchmark-dev
  libboost-dev
  libcli11-dev
  libclang-rt-14-dev
  libflatbuffers-dev
  libfmt-dev
  libgtest-dev
  libhdf5-dev
  libnewlib-arm-none-eabi
  liblz4-dev
  libopencv-core-dev
  libopencv-imgcodecs-dev
  libopencv-imgproc-dev
  libopencv-videoio-dev
  python3-matplotlib
  libpng-dev
  libssl-dev
  libsystemc-dev
  libtomlplusplus-dev
  libunicorn-dev
  libzstd-dev
  llvm-14
  make
  munge
  nlohmann-json3-dev
  pkg-config
  slurm-wlm
  zlib1g-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: missing packages (${missing[*]}); run as root to install them" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}"
cmake --build build -j"$(nproc)"
