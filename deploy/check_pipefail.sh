#!/usr/bin/env bash
# Fails when a shell script that sets `pipefail` pipes into a reader that may exit
# before its writer has finished: `grep -q`, `grep -m N`, `head`. Such a reader closes
# the pipe at its first match or line, the writer dies of SIGPIPE, and under pipefail the
# whole pipeline fails — sometimes, depending on timing (a `dpkg-deb --info | grep -q`
# failed 3 runs of 5). Read the whole output first instead: `out=$(cmd); grep -q X <<< "$out"`,
# or `sed -n 1p`, which reads to the end.
# Usage: check_pipefail.sh [ROOT] (default: the repository).
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

early_reader='\|[[:space:]]*(grep[[:space:]]+(-[A-Za-z]*[qm]|--quiet|--silent|--max-count)|head\b)'
found=0
while IFS= read -r -d '' script; do
  grep -q 'pipefail' "$script" || continue
  # Comment lines are prose; the checker and its test quote the patterns they look for.
  case "$script" in */check_pipefail.sh | */check_pipefail_test.sh) continue ;; esac
  if hits=$(grep -nE "$early_reader" "$script" | grep -vE '^[0-9]+:[[:space:]]*#'); then
    sed "s|^|$script:|" <<< "$hits" >&2
    found=1
  fi
done < <(find . -path ./build -prune -o -path ./.git -prune -o -type f \
  \( -name '*.sh' -o -name '*.sbatch' -o -name run \) -print0)
if [ "$found" -ne 0 ]; then
  echo "pipes into an early-exiting reader (grep -q, grep -m, head) under pipefail, above:" >&2
  echo "read the whole output first (out=\$(cmd); grep -q X <<< \"\$out\")" >&2
  exit 1
fi
echo "pipefail: no pipe into an early-exiting reader"
