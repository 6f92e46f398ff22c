#!/usr/bin/env bash
# The racing simulator checked against real TORCS on the same tracks: each of the
# 7 setup parameters swept over 0, 0.25, …, 1 with the others at 0.5, and RANDOM
# (default 20) uniform setups, one lap each — in TORCS with its robot berniw 4
# (`remps torcs-sweep`) and in the simulator with its reference driver
# (`remps racing-sweep --track torcs:NAME --line LINE --aero AERO`, LINE racing
# by default, or centreline; AERO task by default, or torcs: the task's car with
# TORCS's car2-trb1 aerodynamics; RANGES task by default, or torcs: ω mapped onto
# TORCS's brake repartition and disk ranges) on the same setups. Then
# torcs_reference.py compares them: per parameter the lap-time response on each
# side, the Spearman rank correlation over the random setups, the best setup each
# finds. Completed files are kept.
#   bash deploy/experiments/torcs_reference.sh [OUT_DIR [TRACK...]]
# OUT_DIR defaults to runs/torcs-reference, TRACKs to "forza e-track-1 alpine-2".
# Writes docs/data/torcs/ (the CSVs) and prints the tables of docs/results-racing.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
remps=${REMPS:-build/bin/remps}
out=${1:-runs/torcs-reference}
shift || true
tracks=${*:-forza e-track-1 alpine-2}
random=${RANDOM_SETUPS:-20}
# The simulator's driver tries grip levels this far apart (racing-sweep's 0.1 g
# default moves its laps in steps of a level).
grip_step=${GRIP_STEP:-0.02}
line=${LINE:-racing}
aero=${AERO:-task}
ranges=${RANGES:-task}
# The simulator's files: sim_*.csv for the racing line and the task's car and
# ranges.
sim=sim
[ "$line" = racing ] || sim=${sim}_$line
[ "$aero" = task ] || sim=${sim}_${aero}aero
[ "$ranges" = task ] || sim=${sim}_${ranges}ranges
values=0,0.25,0.5,0.75,1
data=docs/data/torcs
mkdir -p "$data"

for track in $tracks; do
  dir="$out/$track"
  mkdir -p "$dir"
  echo "== $track" >&2
  if [ ! -s "$dir/torcs_sweep.csv" ]; then
    # Exit status 1: some races failed (their rows carry TORCS's error).
    "$remps" torcs-sweep --track "$track" --values "$values" --jobs 2 \
      > "$dir/torcs_sweep.csv.part" || [ $? -eq 1 ]
    mv "$dir/torcs_sweep.csv.part" "$dir/torcs_sweep.csv"
  fi
  if [ ! -s "$dir/torcs_random.csv" ]; then
    "$remps" torcs-sweep --track "$track" --random "$random" --seed 1 --jobs 2 \
      > "$dir/torcs_random.csv.part" || [ $? -eq 1 ]
    mv "$dir/torcs_random.csv.part" "$dir/torcs_random.csv"
  fi
  if [ ! -s "$dir/${sim}_sweep.csv" ]; then
    "$remps" racing-sweep --track "torcs:$track" --values "$values" --line "$line" \
      --aero "$aero" --ranges "$ranges" --grip-step "$grip_step" \
      > "$dir/${sim}_sweep.csv.part"
    mv "$dir/${sim}_sweep.csv.part" "$dir/${sim}_sweep.csv"
  fi
  if [ ! -s "$dir/${sim}_random.csv" ]; then
    # The random setups TORCS raced (columns omega_0..omega_6), one lap each here.
    {
      echo "setup,completed,lap_time_s"
      tail -n +2 "$dir/torcs_random.csv" | cut -d, -f5-11 | nl -v0 -s, -w1 |
        while IFS=, read -r k w0 w1 w2 w3 w4 w5 w6; do
          row=$("$remps" racing-sweep --track "torcs:$track" --parameter 0 \
            --values "$w0" --omega "$w0,$w1,$w2,$w3,$w4,$w5,$w6" \
            --line "$line" --aero "$aero" --ranges "$ranges" \
            --grip-step "$grip_step" | tail -1)
          echo "$k,$(echo "$row" | cut -d, -f4,5)"
          echo "  simulator: setup $k of $random" >&2
        done
    } > "$dir/${sim}_random.csv.part"
    mv "$dir/${sim}_random.csv.part" "$dir/${sim}_random.csv"
  fi
  for f in torcs_sweep torcs_random "${sim}_sweep" "${sim}_random"; do
    cp "$dir/$f.csv" "$data/${track}_$f.csv"
  done
done
/usr/bin/python3 deploy/experiments/torcs_reference.py "$data" --sim="$sim" $tracks
