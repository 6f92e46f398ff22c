#!/usr/bin/env bash
# The README's test command (and CI's): install what is missing, build everything with
# warnings as errors, run the whole suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install_deps.sh

# Fast DDS stays inside its adapter: cores see only the bus.
bash deploy/check_transport_boundary.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DREMPS_WERROR=ON
cmake --build build -j"$(nproc)"
cd build
exec ctest --output-on-failure -j"$(nproc)" --timeout 300
