# Helpers of the bench scripts that measure runs (scale.sh, hosts.sh); sourced.

# Lines of a file, 0 while it does not exist.
rows() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }

# KiB of a /proc/PID/status field, and the CPU ticks (user + system) of PID:
# numbers always, for a process that may have just exited.
kib() {
  local v
  v=$(awk -v key="$2:" '$1 == key { print $2 }' "/proc/$1/status" 2> /dev/null || true)
  echo "${v:-0}"
}
cpu_ticks() {
  local v
  v=$(awk '{ print $14 + $15 }' "/proc/$1/stat" 2> /dev/null || true)
  echo "${v:-0}"
}

# A metrics.csv without its timing columns (names ending in "_s"), which differ
# between runs that compute the same thing.
untimed() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = ($i !~ /_s$/) }
           { line = ""; for (i = 1; i <= NF; i++) if (keep[i]) line = line $i ","; print line }' "$1"
}

# Removes the Fast DDS and remps files in /dev/shm newer than MARKER that no process
# maps: what a participant stopped by SIGKILL leaves behind.
remove_orphans() {
  local mapped
  mapped=$(cat /proc/[0-9]*/maps 2> /dev/null | grep -o '/dev/shm/[^ ]*' | sort -u || true)
  find /dev/shm -maxdepth 1 -newer "$1" \( -name 'fastrtps_*' -o -name 'sem.fastrtps_*' \
    -o -name 'fast_datasharing_*' -o -name 'remps_participant_*' \) |
    while read -r f; do grep -qxF "$f" <<< "$mapped" || rm -f "$f"; done
}
