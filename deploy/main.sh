#!/usr/bin/env bash
# The README's main job: install what is missing, build (Release), run the demonstration
# of the CMDP library, then a short distributed REMPS run on the chain (learner,
# configurator and two actor processes over DDS shared memory).
# Extra arguments go to `remps demo` (e.g. --transitions 1000000 --seed 7).
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
# Only what the main job runs: the four executables and the Python module (the
# tests and benchmarks are deploy/test.sh's).
cmake --build build -j"$(nproc)" --target remps remps-learner remps-actor \
  remps-configurator remps_python_module
bash deploy/python/register.sh build
build/bin/remps demo "$@"
out="runs/main-$(date +%Y%m%d-%H%M%S)"
exec build/bin/remps run deploy/configs/chain_remps.txt --actors 2 \
  --set iterations=10 --out "$out"
