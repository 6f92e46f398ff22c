#!/usr/bin/env bash
# Installs the Debian packages remps needs to build, test and run. Idempotent: packages
# already present are left alone, and `apt-get update` runs only when something is missing.
# Every package and why it is here is listed in docs/dependencies.md.
set -euo pipefail

packages=(
  build-essential cmake pkg-config          # compiler and build system
  default-jre-headless                      # fastddsgen is a Java program
  libfastrtps-dev libfastcdr-dev fastddsgen # DDS transport and its type generator
  libeigen3-dev libnlopt-cxx-dev            # linear algebra, optimisation
  libprotobuf-dev protobuf-compiler         # config, checkpoint and summary schemas
  zlib1g-dev                                # checksums of checkpoints and models
  openssl                                   # remps security: CAs, certificates, signed permissions
  libssl-dev                                # the learner binds actor ids to their certificates
  libspdlog-dev                             # logging
  libcli11-dev                              # command-line parsing
  prometheus-cpp-dev                        # the metrics endpoint (exposition, HTTP)
  prometheus                                # promtool and the server the monitoring test scrapes with
  curl                                      # the monitoring test queries Prometheus's HTTP API
  libfmt-dev                                # formatting (spdlog uses it too)
  libboost-dev                              # ziggurat normal sampler (Boost.Random, header-only)
  pybind11-dev python3-dev python3-numpy    # the Python API and environments written in Python
  python3-venv python3-pip python3-setuptools python3-wheel # pip installs the build's package into a venv
  libgtest-dev libgmock-dev libbenchmark-dev # tests and benchmarks
  gnuplot-nox                               # figures of the results docs
  fastdds-tools                             # fast-discovery-server, for several machines
  iproute2                                  # ip netns: the several-machines test
  qemu-user                                 # the package test runs remps as older CPUs
  bc                                        # arithmetic of deploy/bench/runtime.sh
  slurm-wlm munge                           # the Slurm launch and its test on a one-node cluster
  torcs libtinyxml2-dev                     # real TORCS (about 530 MB with its data) and its XML files
)

missing=()
for p in "${packages[@]}"; do
  if [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != 'install ok installed' ]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install_deps: missing packages: ${missing[*]}" >&2
  echo "install_deps: run this script as root (or install them with sudo apt-get install)" >&2
  exit 1
fi

echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
