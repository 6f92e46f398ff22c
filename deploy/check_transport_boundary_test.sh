#!/usr/bin/env bash
# check_transport_boundary.sh must pass on a clean tree and fail, naming the
# file, on each kind of leak: a Fast DDS header, a Fast DDS type, a generated
# wire type, an adapter header other than dds_bus.h.
set -euo pipefail
checker="$(cd "$(dirname "$0")" && pwd)/check_transport_boundary.sh"
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root"/{actor,common/transport/dds,configurator,deploy,learner,tests}
echo '#include <fastdds/dds/publisher/DataWriter.hpp>' > "$root/common/transport/dds/ok.cc"
echo '#include "common/transport/dds/dds_bus.h"' > "$root/actor/main.cc"
bash "$checker" "$root" > /dev/null || { echo "FAIL: clean tree refused"; exit 1; }
failed=0
for leak in '#include <fastrtps/types/TypesBase.h>' \
            'eprosima::fastdds::dds::DataWriter* writer;' \
            'wire::TransitionBatch sample;' \
            'using T = TransitionBatchPubSubType;' \
            '#include "common/transport/dds/dds_participant.h"'; do
  echo "$leak" > "$root/learner/leak.cc"
  if out=$(bash "$checker" "$root" 2>&1); then
    echo "FAIL: leak not caught: $leak"; failed=1
  elif ! grep -q 'learner/leak.cc' <<< "$out"; then
    echo "FAIL: leak caught without naming the file: $leak"; failed=1
  fi
done
[ "$failed" -eq 0 ] && echo "every kind of leak caught"
exit "$failed"
