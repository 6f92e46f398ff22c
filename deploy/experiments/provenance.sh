# shellcheck shell=bash
# record_provenance NAME DATA_DIR RUNS_DIR: writes DATA_DIR/provenance-NAME.txt, which
# says what made the data an experiment script wrote there: every distinct build among
# the provenance.txt of the run directories under RUNS_DIR (commit and whether tracked
# files had changed, compiler, build type, -march level, host CPU), with how many runs
# each made. Sourced by the experiment scripts, called at their end.
record_provenance() {
  local name=$1 data=$2 runs=$3 out
  out="$data/provenance-$name.txt"
  mkdir -p "$data"
  {
    echo "# made by deploy/experiments/$name.sh, $(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo "# runs under $runs, counted by the build that started them:"
    find "$runs" -name provenance.txt -print0 | sort -z |
      xargs -0 -r awk 'FNR == 2 || FNR == 3 || FNR == 4 { line = line (FNR > 2 ? " | " : "") $0 }
                       FNR == 4 { print line; line = "" }' |
      sort | uniq -c | sed 's/^ *\([0-9]*\) /\1 runs: /'
  } > "$out"
  echo "provenance: $out"
}
