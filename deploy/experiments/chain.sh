#!/usr/bin/env bash
# Reproduces docs/results-chain.md: runs every chain experiment in-process, aggregates
# over seeds and draws the figures. Takes about 30 s on two cores (27 s measured).
#   bash deploy/experiments/chain.sh [RUNS_DIR]   (default runs/chain-experiments)
# Writes docs/data/chain/*.csv and docs/figures/chain_*.png.
set -euo pipefail
# shellcheck source=deploy/experiments/provenance.sh
source "$(dirname "$0")/provenance.sh"
cd "$(dirname "$0")/../.."
remps=build/bin/remps
runs=${1:-runs/chain-experiments}
data=docs/data/chain
figures=docs/figures
[ -x "$remps" ] || { echo "build first: bash deploy/main.sh" >&2; exit 1; }
rm -rf "$runs"
mkdir -p "$runs/logs" "$data" "$figures"
# Only what this script writes is replaced (random_starts.txt is appended to);
# data other scripts made stay (adaptive_epsilon.sh's adaptive_epsilon.csv).
rm -f "$data/random_starts.txt"
seeds=$(seq 1 10)

run() {  # run NAME CONFIG [--set ...]
  local name=$1 config=$2
  shift 2
  "$remps" run "$config" --actors 0 --out "$runs/$name" "$@" > "$runs/logs/$name.log"
}

aggregate() {  # aggregate OUT COLUMN DIRS...
  local out=$1 column=$2
  shift 2
  "$remps" aggregate --column "$column" "$@" > "$out"
}

echo "chain: reward surface"
"$remps" chain-surface --grid 41 > "$data/surface.csv"

echo "chain: REMPS (consistent and published models) and G(PO)MDP from (0.2, 0.8), 10 seeds"
for s in $seeds; do
  run "remps-s$s" deploy/configs/chain_remps.txt --set seed=$s --set iterations=100
  run "published-s$s" deploy/configs/chain_remps_published.txt --set seed=$s --set iterations=100
  run "gpomdp-s$s" deploy/configs/chain_gpomdp.txt --set seed=$s --set iterations=100
done
for method in remps published gpomdp; do
  for column in j_exact theta_0 omega_0; do
    aggregate "$data/${method}_${column}.csv" "$column" "$runs"/$method-s*
  done
done

echo "chain: random initial points, 10 seeds"
for s in $seeds; do
  start=$(awk -v s="$s" 'BEGIN { srand(1000 + s); printf "%.4f %.4f", rand(), rand() }')
  theta0=${start% *}
  omega0=${start#* }
  echo "$s $theta0 $omega0" >> "$data/random_starts.txt"
  for method in remps published gpomdp; do
    case $method in
      remps) config=deploy/configs/chain_remps.txt ;;
      published) config=deploy/configs/chain_remps_published.txt ;;
      gpomdp) config=deploy/configs/chain_gpomdp.txt ;;
    esac
    run "random-$method-s$s" "$config" --set seed=$s --set iterations=100 \
      --set policy.chain.initial_theta="$theta0" --set environment.initial_omega="$omega0"
  done
done
for method in remps published gpomdp; do
  for s in $seeds; do
    tail -n 1 "$runs/random-$method-s$s/metrics.csv" | awk -F, -v m=$method -v s=$s \
      '{ print m "," s "," $7 "," $12 "," $13 }'
  done
done > "$data/random_final.csv"

echo "chain: exact REMPS epsilon sweep"
echo "epsilon,first_primal,first_projected_j,final_j,best_j" > "$data/epsilon_exact.csv"
for eps in 0.0001 0.001 0.01 0.05 0.1 0.5 1 2 5; do
  run "exact-eps$eps" deploy/configs/chain_exact_remps.txt \
    --set algorithm.remps.epsilon=$eps --set iterations=100
  awk -F, -v e=$eps 'NR == 2 { primal = $8 } NR == 3 { first = $7 } NR > 1 { last = $7; if ($7 > best) best = $7 }
    END { print e "," primal "," first "," last "," best }' "$runs/exact-eps$eps/metrics.csv" \
    >> "$data/epsilon_exact.csv"
done

echo "chain: SPMI variants"
for variant in spmi spmi_alt spmi_sup spi_smi smi_spi; do
  run "$variant" "deploy/configs/chain_$variant.txt"
  # Every iteration up to 100, then every 10th: the curves are smooth.
  awk -F, 'NR == 1 { print "iteration,j_exact,theta,omega" }
    NR > 1 && ($1 < 100 || $1 % 10 == 0) { print $1 "," $7 "," $12 "," $13 }' \
    "$runs/$variant/metrics.csv" > "$data/$variant.csv"
done

echo "chain: figures"
gnuplot -e "data='$data'; figures='$figures'" deploy/experiments/chain.gp
"$remps" plot --out "$figures/chain" --columns j_exact,theta_0,omega_0 \
  --title "chain from (0.2, 0.8), 10 seeds" \
  --group "REMPS, consistent model" "$runs"/remps-s* \
  --group "REMPS, published combination" "$runs"/published-s* \
  --group "G(PO)MDP" "$runs"/gpomdp-s*
spmi_groups=()
for variant in spmi spmi_alt spmi_sup spi_smi smi_spi; do
  spmi_groups+=(--group "$variant" "$runs/$variant")
done
"$remps" plot --out "$figures/chain_spmi" --columns j_exact \
  --title "SPMI variants on the chain from (0.2, 0.8)" "${spmi_groups[@]}"
record_provenance chain "$data" "$runs"
echo "done: $data, $figures"
