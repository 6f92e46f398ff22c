#!/usr/bin/env bash
# Fails when Fast DDS leaks out of its adapter: a Fast DDS or Fast CDR header, a
# Fast DDS type (eprosima::), a generated wire type (wire::, *PubSubType) or a
# generated topic header, or an adapter header other than dds_bus.h, named
# in C++ outside common/transport/dds. Cores and
# commands see only the bus (common/transport/bus.h); mains build theirs with
# common/transport/dds/dds_bus.h, which names no Fast DDS type.
# Usage: check_transport_boundary.sh [ROOT] (default: the repository).
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

pattern='#include *[<"](fastdds|fastrtps|fastcdr)/|\beprosima::|\bwire::|PubSubTypes?\b|#include *"remps_topics(PubSubTypes)?\.h"|#include *"common/transport/dds/(dds_participant|conversions|remps_bus)\.h"'
leaks=$(grep -rnE "$pattern" --include='*.h' --include='*.cc' \
  actor common configurator deploy learner tests 2>/dev/null |
  grep -v '^common/transport/dds/' || true)
if [ -n "$leaks" ]; then
  echo "Fast DDS or generated wire types used outside common/transport/dds:" >&2
  echo "$leaks" >&2
  exit 1
fi
echo "transport boundary: no Fast DDS outside common/transport/dds"
