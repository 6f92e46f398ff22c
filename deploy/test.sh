#!/usr/bin/env bash
# The README's test command (and CI's): install what is missing, build everything with
# warnings as errors, run the whole suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install_deps.sh

# Fast DDS stays inside its adapter: cores see only the transport interfaces.
leaks=$(grep -rlE '#include *[<"](fastdds|fastrtps|fastcdr)/' --include='*.h' --include='*.cc' \
  common actor learner configurator deploy 2>/dev/null | grep -v '^common/transport/dds/' || true)
if [ -n "$leaks" ]; then
  echo "Fast DDS headers included outside common/transport/dds: $leaks" >&2
  exit 1
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DREMPS_WERROR=ON
cmake --build build -j"$(nproc)"
cd build
exec ctest --output-on-failure -j"$(nproc)" --timeout 300
