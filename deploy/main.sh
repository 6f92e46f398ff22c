#!/usr/bin/env bash
# The README's main job: install what is missing, build (Release), run the demonstration.
# Extra arguments go to `remps demo` (e.g. --transitions 1000000 --seed 7).
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
exec build/bin/remps demo "$@"
