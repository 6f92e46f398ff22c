#!/usr/bin/env bash
# The installable package works on its own: cpack builds remps_<version>_<arch>.deb
# from BUILD_DIR, the test extracts it into a temporary root (dpkg-deb -x, nothing is
# installed on this machine) and runs `remps demo` and a short distributed `remps run`
# from there, with no source or build tree in reach: every executable must find its
# data relative to where it is installed. The run uses a DDS domain no other test
# holds and shared memory only; everything is removed at the end.
#
#   deploy/package_test.sh BUILD_DIR
set -euo pipefail
build=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "package_test: $*" >&2; exit 1; }

(cd "$build" && cpack -B "$work/pkg" > "$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$work"/pkg/remps_*.deb)
# The whole listing is read before it is matched: `dpkg-deb | grep -q` under pipefail
# fails whenever grep exits at its match before dpkg-deb has written the rest (SIGPIPE).
info=$(dpkg-deb --info "$deb")
grep -q "Depends:.*libfastrtps" <<< "$info" || fail "$deb declares no Fast DDS dependency"
dpkg-deb -x "$deb" "$work/root"
for exe in remps remps-learner remps-actor remps-configurator; do
  [ -x "$work/root/usr/bin/$exe" ] || fail "$exe is not in the package"
done
for data in dds/profiles.xml configs/chain_remps.txt security/remps-security.sh prometheus/alerts.yml; do
  [ -f "$work/root/usr/share/remps/$data" ] || fail "share/remps/$data is not in the package"
done

# Run from a directory of its own, with the source and build trees out of sight.
mkdir "$work/cwd"
cd "$work/cwd"
remps="$work/root/usr/bin/remps"
"$remps" demo --transitions 2000 > demo.log 2>&1 || { cat demo.log >&2; fail "remps demo failed"; }
grep -q "exact J 2.3456" demo.log || { cat demo.log >&2; fail "remps demo printed no chain result"; }

# Older CPUs, emulated by Debian's qemu-user: on each model the package runs, or
# refuses at start naming the extensions the CPU lacks; it never dies of SIGILL.
# Nehalem has no AVX: a package built for x86-64-v3 or later must refuse there.
if command -v qemu-x86_64 > /dev/null; then
  level=$("$remps" --version | sed -n 's/.*(built for \(.*\))$/\1/p')
  for cpu in Nehalem Haswell Skylake-Server; do
    status=0
    qemu-x86_64 -cpu "$cpu" "$remps" demo --transitions 500 > "qemu-$cpu.log" 2>&1 || status=$?
    case $status in
      0) grep -q "exact J" "qemu-$cpu.log" || { cat "qemu-$cpu.log" >&2; fail "under qemu -cpu $cpu the demo printed no result"; } ;;
      2) grep -q "compiled for -march=$level, and this CPU lacks" "qemu-$cpu.log" ||
           { cat "qemu-$cpu.log" >&2; fail "under qemu -cpu $cpu the refusal did not name what is missing"; } ;;
      *) cat "qemu-$cpu.log" >&2; fail "under qemu -cpu $cpu the package exited with status $status" ;;
    esac
    echo "package_test: qemu -cpu $cpu: $([ "$status" -eq 0 ] && echo runs || echo refuses)"
  done
  case $level in
    x86-64-v3 | x86-64-v4)
      grep -q "lacks.*avx2" qemu-Nehalem.log || fail "a package for $level did not refuse Nehalem for its AVX2" ;;
  esac
fi

# A domain no other test holds (tests/test_domain.h's lock files).
source "$(dirname "$0")/test_domain.sh"
reserve_test_domain || fail "no free DDS domain"
timeout 120 "$remps" run "$work/root/usr/share/remps/configs/chain_remps.txt" --actors 1 \
  --set iterations=3 --out run --domain "$domain" > run.log 2>&1 ||
  { cat run.log >&2; fail "remps run from the package failed"; }
rows=$(($(wc -l < run/metrics.csv) - 1))
[ "$rows" -eq 3 ] || fail "the run wrote $rows iterations, not 3"
echo "package_test: $(basename "$deb") runs from an extracted root"
