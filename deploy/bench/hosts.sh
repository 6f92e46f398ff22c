#!/usr/bin/env bash
# Many hosts on one machine: HOSTS network namespaces (default 32), each with one actor
# process of WORKERS rollout workers (default 8), and a head namespace with the learner,
# the configurator and (unsecured) a Fast DDS discovery server, joined by veth pairs to
# a bridge in a switch namespace that carries no multicast. Every address is in a
# private subnet that exists only inside these namespaces; everything is removed at the
# end. The latency environment (steps of STEP_MS, default 1 ms) over the UDP profile.
#
#   deploy/bench/hosts.sh [OUT_DIR [MODE...]]     MODE: unsecured, secured (default both)
#
# Prints, per mode: the join time, the collection rate against the ideal, the learner's
# CPU per iteration, the packets an actor host receives per iteration (its eth0, the
# mean over the hosts), each actor's resident memory and open files, and whether the run's
# metrics equal the in-process run's. Secured: every process authenticates (its own
# certificate) and finds the head by unicast (--peers), since Fast DDS 2.9 cannot
# secure a discovery server. Needs root, ip (iproute2) and fast-discovery-server.
set -euo pipefail
cd "$(dirname "$0")/../.."
source deploy/bench/lib.sh
bin=$(realpath "${BIN:-build/bin}")  # BIN: another build's binaries
profiles=$(realpath deploy/dds/profiles.xml)
out=$(realpath -m "${1:-runs/bench-hosts}")
modes=("${@:2}")
[ ${#modes[@]} -gt 0 ] || modes=(unsecured secured)
hosts=${HOSTS:-32} workers=${WORKERS:-8} step_ms=${STEP_MS:-1}
per_worker=${PER_WORKER:-1000}
[ "$(id -u)" -eq 0 ] || { echo "network namespaces need root" >&2; exit 2; }
command -v fast-discovery-server > /dev/null || { echo "needs fast-discovery-server (fastdds-tools)" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"
touch "$out/.start"

prefix="rh$(($$ % 10000))"
subnet="10.214.$(($$ % 250))"
namespaces=()
pids=()
# SIGTERM to every process started, 10 s each to exit, then SIGKILL.
stop_processes() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 100); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  pids=()
}
cleanup() {
  stop_processes
  for ns in "${namespaces[@]}"; do ip netns del "$ns" 2> /dev/null || true; done
  # What a process stopped by SIGKILL (or the discovery server's own shared-memory
  # transport) left in /dev/shm since the start.
  remove_orphans "$out/.start"
}
trap cleanup EXIT
trap 'exit 130' INT TERM  # through the EXIT trap
add_ns() { ip netns add "$1" && namespaces+=("$1") && ip -n "$1" link set lo up; }

# The switch, then the head (host 0) and the actor hosts, one veth each.
add_ns "$prefix-sw"
ip -n "$prefix-sw" link add br0 type bridge mcast_snooping 0
ip -n "$prefix-sw" link set br0 up
for h in $(seq 0 "$hosts"); do
  ns="$prefix-h$h"
  add_ns "$ns"
  ip -n "$ns" link add eth0 type veth peer name "p$h" netns "$prefix-sw"
  ip -n "$ns" addr add "$subnet.$((h + 1))/24" dev eth0
  ip -n "$ns" link set eth0 up
  ip -n "$prefix-sw" link set "p$h" master br0
  ip -n "$prefix-sw" link set "p$h" up
  ip -n "$prefix-sw" link set "p$h" type bridge_slave mcast_flood off
done
head_address="$subnet.1"

transitions=$((hosts * workers * per_worker))
cat > "$out/config.txt" <<CONFIG
name: "hosts"
environment { registered { name: "latency" params { key: "step_wait_ms" value: $step_ms } } }
policy { linear_softmax {} }
algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATE_KERNEL } }
transitions_per_iteration: $transitions
iterations: 3
seed: 1
CONFIG
sed "s/value: $step_ms }/value: 0 }/" "$out/config.txt" > "$out/reference.txt"
"$bin/remps" run "$out/reference.txt" --actors 0 --out "$out/reference" > "$out/reference.log" 2>&1
# One worker's rate at this step: the ideal is hosts × workers of it.
"$bin/remps" run "$out/config.txt" --actors 0 --out "$out/single" --set iterations=1 \
  --set transitions_per_iteration=2000 > "$out/single.log" 2>&1
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "collection_s") c = i; if ($i == "samples") n = i } next }
         { printf "%.3f", $n / $c }' "$out/single/metrics.csv" > "$out/single.rate"

# The packets the actor hosts received so far, all together (what the learner
# sends them: parameters, assignments, acknowledgements, heartbeats).
actor_hosts_rx_packets() {
  local h total=0
  for h in $(seq 1 "$hosts"); do
    total=$((total + $(ip netns exec "$prefix-h$h" cat /sys/class/net/eth0/statistics/rx_packets)))
  done
  echo "$total"
}

# start NS LOG ENV... -- ARGV...: a process inside a namespace, in the background.
start() {
  local ns=$1 log=$2
  shift 2
  local env=()
  while [ "$1" != "--" ]; do env+=("$1"); shift; done
  shift
  ip netns exec "$ns" env "${env[@]}" "$@" > "$log" 2>&1 &
  pids+=($!)
}

one_mode() {
  local mode=$1 dir="$out/$1" domain=$((30 + $$ % 150))
  mkdir -p "$dir/logs"
  local common=(--config "$out/config.txt" --run-id "hosts-$mode" --domain "$domain"
    --profiles "$profiles" --profile remps_udp)
  local env=(REMPS_BENCH=1)
  pids=()
  if [ "$mode" = secured ]; then
    "$bin/remps" security init "$dir/sec" --actors "$hosts" > /dev/null
    common+=(--security "$dir/sec" --peers "$head_address")
  else
    start "$prefix-h0" "$dir/logs/discovery.log" X=1 -- \
      fast-discovery-server -i 0 -l "$head_address" -p 11811
    env=(ROS_DISCOVERY_SERVER="$head_address:11811")
  fi
  start "$prefix-h0" "$dir/logs/configurator.log" "${env[@]}" -- \
    "$bin/remps-configurator" "${common[@]}" --run-dir "$dir/run"
  local actor_pids=()
  for h in $(seq 1 "$hosts"); do
    start "$prefix-h$h" "$dir/logs/actor-$h.log" "${env[@]}" -- \
      "$bin/remps-actor" "${common[@]}" --actor-id $((h - 1)) --workers "$workers"
    actor_pids+=("${pids[-1]}")
  done
  start "$prefix-h0" "$dir/logs/learner.log" "${env[@]}" -- \
    "$bin/remps-learner" "${common[@]}" --run-dir "$dir/run" --min-actors "$hosts"
  # ip netns exec and env exec what they run: these pids are the roles' own.
  local learner=${pids[-1]} learner_pid=${pids[-1]}
  local rss=0 fds=0 n=0 cpu0=0 cpu1=0 rx0=0 rx1=0
  for _ in $(seq 3000); do  # bounded: 300 s
    kill -0 "$learner" 2> /dev/null || break
    if [ $n -eq 0 ] && [ "$(rows "$dir/run/metrics.csv")" -ge 2 ]; then
      for pid in "${actor_pids[@]}"; do
        rss=$((rss + $(kib "$pid" VmRSS)))
        fds=$((fds + $(ls "/proc/$pid/fd" 2> /dev/null | wc -l)))
        n=$((n + 1))
      done
      cpu0=$(cpu_ticks "$learner_pid")
      rx0=$(actor_hosts_rx_packets)
    fi
    if [ "$(rows "$dir/run/metrics.csv")" -ge 4 ]; then
      cpu1=$(cpu_ticks "$learner_pid")
      [ "$rx1" -gt 0 ] || rx1=$(actor_hosts_rx_packets)
    fi
    sleep 0.1
  done
  local status=0
  wait "$learner" || status=$?
  stop_processes
  local join same=no
  join=$(grep -o 'joined in [0-9.]* s' "$dir/logs/learner.log" || echo "no join line")
  [ -f "$dir/run/metrics.csv" ] &&
    [ "$(untimed "$dir/run/metrics.csv")" = "$(untimed "$out/reference/metrics.csv")" ] && same=yes
  if [ $status -ne 0 ] || [ "$(rows "$dir/run/metrics.csv")" -lt 4 ]; then
    echo "$mode: failed (learner exit $status): $(tail -n 2 "$dir/logs/learner.log")"
    return 0
  fi
  local collection rate single
  collection=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "collection_s") c = i; next }
                        NR > 2 { s += $c; k++ } END { printf "%.6f", s / k }' "$dir/run/metrics.csv")
  rate=$(echo "$transitions / $collection" | bc -l)
  single=$(cat "$out/single.rate")
  printf '%s: %d hosts x %d workers: %s, rate %.0f/s (%.1f%% of %d x %.0f/s), learner CPU %.2f s per iteration, packets into an actor host %d per iteration, actor %d KiB resident, %d open files, same metrics as in-process: %s\n' \
    "$mode" "$hosts" "$workers" "$join" "$rate" \
    "$(echo "100 * $rate / ($hosts * $workers * $single)" | bc -l)" $((hosts * workers)) "$single" \
    "$(echo "($cpu1 - $cpu0) / $(getconf CLK_TCK) / 2" | bc -l)" \
    $(((rx1 - rx0) / hosts / 2)) \
    $((n > 0 ? rss / n : 0)) $((n > 0 ? fds / n : 0)) "$same"
}

for mode in "${modes[@]}"; do one_mode "$mode"; done
