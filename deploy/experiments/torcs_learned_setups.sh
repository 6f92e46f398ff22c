#!/usr/bin/env bash
# The setups a racing experiment ended with (SETUPS, default
# docs/data/racing/lap_times.csv of `racing.sh ... report`: the start, which
# REPS keeps, and each REMPS seed's final ω), raced in real TORCS by berniw 4 on
# TORCS road tracks, one lap each (`remps torcs-sweep`). The runs on the
# simulator's own `technical` track learned on a track TORCS does not have, so
# this asks whether their setups carry over to TORCS's tracks.
#   bash deploy/experiments/torcs_learned_setups.sh [TRACK...]
# TRACKs default to "forza e-track-1 alpine-2". Prints a Markdown table and writes
# OUT (default: torcs_learned_setups.csv beside SETUPS).
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=${REMPS:-build/bin/remps}
tracks=${*:-forza e-track-1 alpine-2}
setups=${SETUPS:-docs/data/racing/lap_times.csv}
out=${OUT:-$(dirname "$setups")/torcs_learned_setups.csv}
mkdir -p "$(dirname "$out")"
echo "run,track,completed,time_s,error" > "$out.part"
tail -n +2 "$setups" | while IFS=, read -r run omega _; do
  w=$(echo "$omega" | tr ' ' ',')
  w0=${w%%,*}
  for track in $tracks; do
    row=$("$remps" torcs-sweep --track "$track" --parameter 0 --values "$w0" \
      --omega "$w" --jobs 1 2>/dev/null | tail -1) || true
    completed=$(echo "$row" | cut -d, -f12)
    time=$(echo "$row" | cut -d, -f13)
    error=$(echo "$row" | cut -d, -f18-)
    echo "$run,$track,$completed,$time,$error" >> "$out.part"
  done
done
mv "$out.part" "$out"
/usr/bin/python3 - "$out" $tracks <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
tracks = sys.argv[2:]
runs = list(dict.fromkeys(r["run"] for r in rows))
cell = {(r["run"], r["track"]): r for r in rows}
print("| setup | " + " | ".join(tracks) + " |")
print("|---|" + "---|" * len(tracks))
for run in runs:
    shown = []
    for t in tracks:
        r = cell[(run, t)]
        shown.append(f"{float(r['time_s']):.2f} s" if r["completed"] == "1"
                     else ("crash" if r["error"] else "not completed"))
    print(f"| {run} | " + " | ".join(shown) + " |")
PY
