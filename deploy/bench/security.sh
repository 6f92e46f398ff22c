#!/usr/bin/env bash
# What DDS Security costs (docs/performance.md), on this machine with the cart-pole
# workload (deploy/configs/cartpole_remps.txt, 100 000 transitions per iteration, 2
# actors, shared memory): the learner's collection time and ingest rate per iteration,
# and the wall time per iteration, unsecured, secured with encryption and secured with
# signing only, in alternating rounds. Two more show where the time of encryption
# goes: only the payloads encrypted (`--protection data`), and only the RTPS messages
# (message-only, a governance made here); the default encrypts all three layers. A secured run that fails to
# start (the handshake limitation of docs/security.md) is reported and left out.
#
#   deploy/bench/security.sh [OUT_DIR [ROUNDS [ITERATIONS]]]   (about 4 minutes)
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=build/bin/remps
out=${1:-runs/bench-security}
rounds=${2:-3}
iterations=${3:-20}
config=deploy/configs/cartpole_remps.txt
[ -x "$remps" ] || { echo "build first: $remps is missing" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"
"$remps" security init "$out/encrypt" --actors 2 > /dev/null
"$remps" security init "$out/sign" --actors 2 --protection sign > /dev/null
"$remps" security init "$out/data" --actors 2 --protection data > /dev/null
# variant NAME RTPS METADATA DATA: the encrypt material with another governance,
# signed again by its permissions CA.
variant() {
  cp -r "$out/encrypt" "$out/$1"
  sed -i -e "s|<rtps_protection_kind>[A-Z]*<|<rtps_protection_kind>$2<|" \
    -e "s|<metadata_protection_kind>[A-Z]*<|<metadata_protection_kind>$3<|" \
    -e "s|<data_protection_kind>[A-Z]*<|<data_protection_kind>$4<|" "$out/$1/governance.xml"
  openssl smime -sign -in "$out/$1/governance.xml" -text -out "$out/$1/governance.p7s" \
    -signer "$out/$1/ca/permissions_ca.pem" -inkey "$out/$1/ca/permissions_ca.key"
}
variant message-only ENCRYPT NONE NONE
# mean of a status.csv column over the iterations after the first (start-up).
mean() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
                        NR > 2 { s += $c; n++ } END { printf "%.6f", s / n }' "$1/status.csv"
}
domain=$((120 + $$ % 60))
for round in $(seq 1 "$rounds"); do
  for mode in plain encrypt data sign message-only; do
    run="$out/$mode-$round"
    flags=()
    [ "$mode" != plain ] && flags=(--security "$out/$mode")
    if "$remps" run "$config" --actors 2 --set iterations="$iterations" --out "$run" \
         --domain "$domain" "${flags[@]}" > "$run.log" 2>&1; then
      echo "$mode $round $(mean "$run" wall_s) $(mean "$run" collection_s) $(mean "$run" ingest_per_second)" |
        tee -a "$out/rows.txt"
    else
      echo "$mode $round failed to start (see $run.log)" | tee -a "$out/failures.txt"
    fi
  done
done
awk '{ w[$1] += $3; c[$1] += $4; r[$1] += $5; n[$1]++ } END {
       for (m in n) printf "%-8s wall %.1f ms  collection %.1f ms  ingest %.2f M/s  (%d runs)\n",
                           m, 1e3 * w[m] / n[m], 1e3 * c[m] / n[m], r[m] / n[m] / 1e6, n[m] }' \
  "$out/rows.txt" | sort | tee "$out/summary.txt"
