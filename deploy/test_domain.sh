# Sourced by the shell tests: reserve_test_domain sets `domain` to a DDS domain no
# other test process holds, the way tests/test_domain.h does (one lock file per
# domain, held through file descriptor `domain_lock` until the shell exits, when the
# kernel releases it).
reserve_test_domain() {
  local locks="${TMPDIR:-/tmp}/remps-test-domains" d
  mkdir -p "$locks"
  domain=""
  for d in $(seq 10 232); do
    exec {domain_lock}> "$locks/$d.lock"
    if flock -n "$domain_lock"; then domain=$d; return 0; fi
    exec {domain_lock}>&-
  done
  echo "no free DDS domain in $locks" >&2
  return 1
}
