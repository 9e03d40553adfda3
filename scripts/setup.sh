#!/usr/bin/env bash
# Installs every Debian package vpf needs to build and test (`bench`: also the benchmarks' baselines).
# Does nothing when they are all present. Safe to run repeatedly.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools   # DDS + IDL code generator
  libeigen3-dev libopencv-dev libbullet-dev liburdfdom-dev  # maths, images, physics, URDF
  libsuitesparse-dev                                        # CHOLMOD path smoothing
  libtorch-dev libopenblas0-openmp                          # networks; OpenBLAS, not reference BLAS
  libzstd-dev liblz4-dev zlib1g-dev                         # MCAP chunk compression; CRC-32 (zlib)
  libgtest-dev libgmock-dev                                 # tests
  libbenchmark-dev                                          # micro-benchmarks (bench/micro_benchmarks.cc)
  nodejs npm                                                # @mcap/core reader in tests
  openssl iproute2 nftables                                 # DDS Security CA; emulated hosts, packet loss
  libyaml-cpp-dev                                           # gateway.yaml
  nlohmann-json3-dev                                        # every JSON file and --json output
  libcli11-dev                                              # command lines (pipeline/cli_args.h)
  libboost-dev                                              # Boost.Beast: the Foxglove WebSocket server (vpf bridge)
  help2man man-db                                           # man pages from --help, and man to check them
  clang-format                                              # scripts/format.sh, and the test that the tree is formatted
)
# `scripts/setup.sh bench`: also what the benchmarks compare against (not needed to build).
if [ "${1:-}" = bench ]; then
  PACKAGES+=(python3-torch)                                 # PyTorch baseline of the SL benchmark
fi
# `scripts/setup.sh load`: what scripts/test_under_load.sh keeps the cores busy with.
if [ "${1:-}" = load ]; then
  PACKAGES+=(stress-ng)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  # nodejs may come from another origin (nodesource) and provide npm itself.
  if [ "$p" = npm ] && command -v npm >/dev/null 2>&1; then continue; fi
  if [ "$p" = nodejs ] && command -v node >/dev/null 2>&1; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "vpf setup: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "vpf setup: done" >&2
