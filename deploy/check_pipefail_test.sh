#!/usr/bin/env bash
# check_pipefail.sh passes a clean tree and fails, naming the file and line, on each
# early-exiting reader under pipefail; the same pipes without pipefail are not its concern.
set -euo pipefail
checker="$(cd "$(dirname "$0")" && pwd)/check_pipefail.sh"
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/deploy"
printf 'set -o pipefail\nout=$(ls)\ngrep -q x <<< "$out"\nls | sed -n 1p\n' > "$root/deploy/ok.sh"
# The pipe is spelt through a variable, so that this file holds no such pipe itself.
bar='|'
printf 'ls %s grep -q x\n' "$bar" > "$root/deploy/no_pipefail.sh"
bash "$checker" "$root" > /dev/null 2>&1 || { echo "FAIL: clean tree refused"; exit 1; }
failed=0
for leak in "ls $bar grep -q x" "ls ${bar}grep -qx idle" "ls $bar grep --quiet x" \
            "ls $bar grep -m 1 x" "x=\$(ls $bar head -n 1)"; do
  printf 'set -euo pipefail\n%s\n' "$leak" > "$root/deploy/leak.sh"
  if out=$(bash "$checker" "$root" 2>&1); then
    echo "FAIL: not caught: $leak"; failed=1
  elif ! grep -q 'deploy/leak.sh:2:' <<< "$out"; then
    echo "FAIL: caught without naming file and line: $leak"; failed=1
  fi
done
[ "$failed" -eq 0 ] && echo "every early-exiting reader caught"
exit "$failed"
