#!/usr/bin/env bash
# A distributed remps run on a Slurm allocation: the learner and the configurator
# (and, for an unsecured run, a Fast DDS discovery server) on task 0, one actor on
# every other task, all over the UDP profile. With --security the processes
# authenticate and encrypt (docs/security.md) and find each other by unicast to
# task 0's node (--peers), since Fast DDS 2.9 cannot secure a discovery server.
#
#   sbatch --ntasks=K+1 [--nodes=...] remps.sbatch CONFIG RUN_DIR [--security DIR]
#          [--domain D] [--discovery-port P] [--workers-per-actor W]
#          [--set field.path=value]...
#
# --set overrides a field of CONFIG as `remps run --set` does; the config the
# roles get (RUN_DIR/launch_config.txt) is made and checked by `remps config`
# before any task starts, so a bad config or override fails the job at once.
#
# Each actor task runs W rollout workers (threads; default 1): give a node one task
# with W = its cores (--ntasks-per-node=1) rather than one task per core, since Fast
# DDS scales in participants per node far worse than in threads.
#
# K actors (ids 0..K-1, from the task ranks). RUN_DIR (on a file system every node
# sees) gets what `remps run` leaves: metrics.csv, status.csv, actors.csv, the
# checkpoint, bus.txt (for `remps monitor RUN_DIR`), and one log per task in logs/.
# The domain defaults to one derived from the job id (20 + id mod 200), so that
# jobs sharing nodes do not meet; the run id is slurm-<job id>. The executables are
# found on PATH (the .deb puts them in /usr/bin), their data beside them.
#SBATCH --job-name=remps
#SBATCH --output=remps-%j.out
set -euo pipefail
fail() { echo "remps.sbatch: $*" >&2; exit 2; }

[ $# -ge 2 ] || fail "usage: sbatch --ntasks=K+1 remps.sbatch CONFIG RUN_DIR [--security DIR] [--domain D] [--discovery-port P] [--workers-per-actor W] [--set field.path=value]..."
[ -n "${SLURM_JOB_ID:-}" ] || fail "run me with sbatch (no SLURM_JOB_ID)"
config=$(realpath "$1") run_dir=$(realpath -m "$2")
shift 2
security="" domain=$((20 + SLURM_JOB_ID % 200)) discovery_port=11811 workers=1
overrides=()
while [ $# -gt 0 ]; do
  case "$1" in
    --set) [ $# -ge 2 ] || fail "--set needs field.path=value"; overrides+=(--set "$2"); shift 2 ;;
    --security) [ $# -ge 2 ] || fail "--security needs a directory"; security=$(realpath "$2"); shift 2 ;;
    --domain) [ $# -ge 2 ] || fail "--domain needs a number"; domain=$2; shift 2 ;;
    --discovery-port) [ $# -ge 2 ] || fail "--discovery-port needs a number"; discovery_port=$2; shift 2 ;;
    --workers-per-actor) [ $# -ge 2 ] || fail "--workers-per-actor needs a number"; workers=$2; shift 2 ;;
    *) fail "unknown argument '$1'" ;;
  esac
done
[ -f "$config" ] || fail "config '$config' does not exist"
[[ "$workers" =~ ^[0-9]+$ ]] && [ "$workers" -ge 1 ] && [ "$workers" -le 4096 ] ||
  fail "--workers-per-actor must be in [1, 4096], got '$workers'"
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || fail "--domain must be in [0, 232], got '$domain'"
[ -z "$security" ] || [ -f "$security/identity_ca.pem" ] ||
  fail "'$security' holds no security material (remps security init makes it)"
case "$config$run_dir$security" in *[[:space:]]*) fail "paths with spaces are not supported" ;; esac
actors=$((${SLURM_NTASKS:-1} - 1))
[ "$actors" -ge 1 ] || fail "needs at least 2 tasks (task 0: learner and configurator; one actor per other task), got ${SLURM_NTASKS:-1}"
if [ -n "$security" ]; then
  # Every process's identity up front: an actor without one would fail to join
  # and the learner would wait out its timeout for it.
  for identity in learner configurator $(seq -f 'actor-%g' 0 $((actors - 1))); do
    [ -f "$security/$identity/cert.pem" ] ||
      fail "no identity '$identity' in $security for $actors actors ($([[ $identity == actor-* ]] && echo "remps security add-actor $security ${identity#actor-}" || echo "made by remps security init?"))"
  done
fi
command -v remps-learner > /dev/null || fail "remps-learner is not on PATH (install the .deb, or add the build's bin/ to PATH)"
bin=$(dirname "$(command -v remps-learner)")
[ -x "$bin/remps" ] || fail "no remps beside $bin/remps-learner"
profiles=${REMPS_DATA_DIR:-$bin/../share/remps}/dds/profiles.xml
[ -f "$profiles" ] || fail "no DDS profiles at $profiles"

# Task 0 runs on the allocation's first node; Slurm's address for it is where
# the others reach it.
hosts=$(scontrol show hostnames "$SLURM_JOB_NODELIST")
head=${hosts%%$'\n'*}
address=$(scontrol show node "$head" | sed -n 's/.*NodeAddr=\([^ ]*\).*/\1/p')
[ -n "$address" ] || fail "Slurm knows no address of node $head"
mkdir -p "$run_dir/logs"
[ ! -e "$run_dir/metrics.csv" ] || fail "run directory '$run_dir' already holds a run"
"$bin/remps" config "$config" "${overrides[@]}" --out "$run_dir/launch_config.txt" ||
  fail "the config was refused (above); no task started"
config=$run_dir/launch_config.txt

run_id=slurm-$SLURM_JOB_ID
common="--config $config --run-id $run_id --domain $domain --profiles $profiles --profile remps_udp"
discovery=-
if [ -n "$security" ]; then
  common="$common --security $security --peers $address"
else
  discovery=$address:$discovery_port
  export ROS_DISCOVERY_SERVER=$discovery
fi
# Task 0's part, written out so that it can be read: the
# discovery server (unsecured runs), the configurator and the learner, whose exit
# status is task 0's. The configurator and the actors end on their own once the
# learner reports the run's end; the discovery server does not.
{
  echo "#!/usr/bin/env bash"
  echo "pids=()"
  if [ "$discovery" != "-" ]; then
    echo "fast-discovery-server -i 0 -l $address -p $discovery_port & pids+=(\$!)"
  fi
  echo "$bin/remps-configurator $common --run-dir $run_dir & pids+=(\$!)"
  echo "status=0"
  echo "$bin/remps-learner $common --run-dir $run_dir --min-actors $actors || status=\$?"
  echo "for pid in \"\${pids[@]}\"; do kill \$pid 2> /dev/null; done"
  echo "wait"
  echo "exit \$status"
} > "$run_dir/slurm-head.sh"
cat > "$run_dir/slurm-tasks.conf" <<TASKS
0 bash $run_dir/slurm-head.sh
1-$actors $bin/remps-actor $common --actor-id %o --workers $workers
TASKS
echo "remps.sbatch: run $run_id on domain $domain, $actors actors, head $head ($address)$([ -n "$security" ] && echo ', secured') -> $run_dir"
srun --kill-on-bad-exit=0 --output="$run_dir/logs/task-%t.log" --multi-prog "$run_dir/slurm-tasks.conf"
echo "remps.sbatch: run $run_id finished; remps monitor $run_dir shows it"
