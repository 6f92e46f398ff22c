#!/usr/bin/env bash
# The Slurm launch on a real cluster: a one-node Slurm cluster of Debian's slurm-wlm
# and munge (deploy/slurm/local_cluster.sh: private to a temporary directory, bound
# to loopback, ports of its own) runs deploy/slurm/remps.sbatch with 3 tasks — the
# learner and configurator on task 0, two actors — secured with DDS Security over
# UDP. The job must complete within a bound and reproduce the in-process run's
# metrics; `remps monitor` must read its run directory. Everything started is
# stopped and removed at the end. Exit 77 (skipped) without root or Slurm.
#
#   deploy/slurm_test.sh BUILD_DIR
set -euo pipefail
build=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "slurm_test: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || { echo "slurm_test: skipped: needs root (slurmd)"; exit 77; }
for tool in sbatch slurmctld slurmd munged; do
  command -v "$tool" > /dev/null ||
    { echo "slurm_test: skipped: $tool is missing (deploy/install_deps.sh installs slurm-wlm and munge)"; exit 77; }
done

work=$(mktemp -d)
cleanup() {
  bash "$here/slurm/local_cluster.sh" stop "$work/cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT
source "$here/test_domain.sh"
reserve_test_domain || fail "no free DDS domain"
# Slurm's ports: below every DDS port (7400 and up), one pair per test domain.
port=$((6900 + 2 * (domain % 200)))
bash "$here/slurm/local_cluster.sh" start "$work/cluster" "$port" > "$work/cluster.log" 2>&1 ||
  { cat "$work/cluster.log" >&2; fail "the Slurm cluster did not start"; }
export SLURM_CONF=$work/cluster/slurm.conf
export PATH=$build/bin:$PATH
# A second start in the same directory is refused and leaves the first running.
if bash "$here/slurm/local_cluster.sh" start "$work/cluster" "$port" > "$work/again.log" 2>&1; then
  fail "a second start in the cluster's directory succeeded"
fi
grep -q "a cluster already runs in" "$work/again.log" || { cat "$work/again.log" >&2; fail "the second start did not say why it was refused"; }
grep -qx idle <<< "$(sinfo -h -o %t)" || fail "the refused second start disturbed the first cluster"

cat > "$work/config.txt" <<'CONFIG'
name: "slurm"
environment { chain {} initial_omega: 0.8 }
policy { chain { initial_theta: 0.2 } }
algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY } }
transitions_per_iteration: 10000
iterations: 4
seed: 4
CONFIG
remps security init "$work/security" --actors 2 > /dev/null
timeout 120 remps run "$work/config.txt" --actors 0 --set iterations=6 --out "$work/reference" \
  > "$work/reference.log" 2>&1 ||
  { cat "$work/reference.log" >&2; fail "the in-process run failed"; }

# Three actors with identities for two: refused up front, naming the missing one.
status=0
timeout 120 sbatch --wait --quiet --ntasks=4 --output="$work/short.out" \
  "$here/slurm/remps.sbatch" "$work/config.txt" "$work/short" --security "$work/security" \
  --domain "$domain" || status=$?
[ "$status" -eq 2 ] || { cat "$work/short.out" >&2; fail "a job short of identities ended with status $status, not 2"; }
grep -q "no identity 'actor-2'" "$work/short.out" || { cat "$work/short.out" >&2; fail "the refusal did not name actor-2"; }
[ ! -e "$work/short/metrics.csv" ] || fail "the refused job started a run"

# A mistyped override: refused before any task, naming the field.
status=0
timeout 120 sbatch --wait --quiet --ntasks=3 --output="$work/typo.out" \
  "$here/slurm/remps.sbatch" "$work/config.txt" "$work/typo" --set iteratons=6 \
  --domain "$domain" || status=$?
[ "$status" -eq 2 ] || { cat "$work/typo.out" >&2; fail "a job with a mistyped --set ended with status $status, not 2"; }
grep -q "did you mean 'iterations'" "$work/typo.out" || { cat "$work/typo.out" >&2; fail "the refusal did not name the field"; }
[ ! -e "$work/typo/metrics.csv" ] || fail "the refused job started a run"

# The documented command, as written (three tasks on this node, no
# --overcommit), with an override; sbatch --wait returns the job's exit
# status; timeout bounds it.
status=0
timeout 240 sbatch --wait --quiet --ntasks=3 --output="$work/job.out" \
  "$here/slurm/remps.sbatch" "$work/config.txt" "$work/run" --security "$work/security" \
  --domain "$domain" --set iterations=6 || status=$?
if [ "$status" -ne 0 ]; then
  cat "$work/job.out" "$work"/run/logs/*.log >&2 || true
  fail "the job failed with status $status"
fi

# metrics.csv without the columns that hold times (*_s), as tests/run_files.h.
untimed() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) keep[i] = ($i !~ /_s/) }
           { line = ""; for (i = 1; i <= NF; ++i) if (keep[i]) line = line $i ","; print line }' "$1"
}
diff <(untimed "$work/reference/metrics.csv") <(untimed "$work/run/metrics.csv") > "$work/diff" ||
  { cat "$work/diff" >&2; fail "the Slurm run's metrics differ from the in-process run's"; }
rows=$(($(wc -l < "$work/run/metrics.csv") - 1))
[ "$rows" -eq 6 ] || fail "the Slurm run wrote $rows iterations, not 6"
for actor in 0 1; do
  grep -q "^5,$actor,1," "$work/run/actors.csv" ||
    { cat "$work/run/actors.csv" >&2; fail "actor $actor delivered nothing in the last iteration"; }
done
grep -q "^peers 127.0.0.1$" "$work/run/bus.txt" || fail "bus.txt names no peers: $(cat "$work/run/bus.txt")"
remps monitor "$work/run" --once > "$work/monitor.out" 2>&1 ||
  { cat "$work/monitor.out" >&2; fail "remps monitor could not read the run directory"; }
grep -q "ended: 6 iterations" "$work/monitor.out" ||
  { cat "$work/monitor.out" >&2; fail "remps monitor shows no finished run"; }
echo "slurm_test: a secured 2-actor run through sbatch reproduced the in-process run"
