#!/usr/bin/env bash
# Security material for secured remps runs (DDS Security 1.1 builtin plugins:
# PKI-DH authentication, Access-Permissions, AES-GCM-GMAC), made with OpenSSL:
#
#   remps-security.sh init DIR --actors N [--protection encrypt|data|sign]
#   remps-security.sh add-actor DIR K
#
# init makes, in DIR (which must not exist or be empty):
#   ca/identity_ca.{key,pem}, ca/permissions_ca.{key,pem}   the two CAs (ECDSA P-256)
#   identity_ca.pem, permissions_ca.pem                     the CAs' certificates
#   governance.p7s                                          the signed governance
#   NAME/key.pem, NAME/cert.pem, NAME/permissions.p7s       per participant: learner,
#                                                           configurator, monitor, actor-0..N-1
# Keys are written with mode 0600 (the CA keys' directory 0700). Only file names are
# printed; nothing secret goes to the terminal. `--protection data` encrypts only
# the payloads, `--protection sign` authenticates messages without encrypting them
# (docs/security.md weighs them).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
days=3650
usage() {
  echo "usage: remps security init DIR --actors N [--protection encrypt|data|sign]" >&2
  echo "       remps security add-actor DIR K" >&2
  exit 2
}
fail() { echo "remps security: $*" >&2; exit 1; }
command -v openssl > /dev/null || fail "openssl is missing (deploy/install_deps.sh installs it)"
umask 077

# Who may publish and subscribe what: least privilege per role (docs/wire_format.md).
publishes() {
  case "$1" in
    learner) echo "remps_parameters remps_configuration_proposals remps_assignments remps_status" ;;
    configurator) echo "remps_configurations remps_status" ;;
    monitor) echo "" ;;
    actor-*) echo "remps_transitions remps_status" ;;
  esac
}
subscribes() {
  case "$1" in
    learner) echo "remps_configurations remps_transitions remps_status" ;;
    configurator) echo "remps_configuration_proposals remps_status" ;;
    monitor) echo "remps_status" ;;
    actor-*) echo "remps_parameters remps_configurations remps_assignments" ;;
  esac
}
topics_xml() {
  local topic
  for topic in $1; do printf '              <topic>%s</topic>\n' "$topic"; done
}

# identity DIR NAME: a key and a certificate signed by the identity CA, and the
# participant's permissions signed by the permissions CA.
identity() {
  local dir=$1 name=$2 out="$1/$2"
  [ -e "$out" ] && fail "$out exists already"
  mkdir -p "$out"
  openssl ecparam -name prime256v1 -genkey -noout -out "$out/key.pem" 2> /dev/null
  chmod 600 "$out/key.pem"
  openssl req -new -key "$out/key.pem" -subj "/C=ES/O=remps/CN=$name" -out "$out/cert.csr" 2> /dev/null
  openssl x509 -req -in "$out/cert.csr" -CA "$dir/ca/identity_ca.pem" -CAkey "$dir/ca/identity_ca.key" \
    -CAcreateserial -days "$days" -sha256 -out "$out/cert.pem" \
    -extfile <(printf 'basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n') 2> /dev/null
  rm -f "$out/cert.csr"
  chmod 644 "$out/cert.pem"
  local subject publish subscribe
  subject=$(openssl x509 -in "$out/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  publish=$(publishes "$name")
  subscribe=$(subscribes "$name")
  {
    cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <permissions>
    <grant name="$name">
      <subject_name>$subject</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
XML
    if [ -n "$publish" ]; then
      printf '        <publish>\n          <topics>\n'
      topics_xml "$publish"
      printf '          </topics>\n        </publish>\n'
    fi
    if [ -n "$subscribe" ]; then
      printf '        <subscribe>\n          <topics>\n'
      topics_xml "$subscribe"
      printf '          </topics>\n        </subscribe>\n'
    fi
    cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  } > "$out/permissions.xml"
  openssl smime -sign -in "$out/permissions.xml" -text -out "$out/permissions.p7s" \
    -signer "$dir/ca/permissions_ca.pem" -inkey "$dir/ca/permissions_ca.key" 2> /dev/null
  chmod 644 "$out/permissions.xml" "$out/permissions.p7s"
  echo "remps security: $out (certificate, key, permissions)"
}

# ca DIR NAME LABEL: a self-signed CA. digitalSignature as well as keyCertSign: the
# permissions CA signs the governance and permissions documents itself (S/MIME), and
# Fast DDS verifies those signatures for the S/MIME-signing purpose, which refuses a
# signer without it ("unsuitable certificate purpose").
ca() {
  local dir=$1 name=$2 label=$3
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca/$name.key" 2> /dev/null
  chmod 600 "$dir/ca/$name.key"
  openssl req -x509 -new -key "$dir/ca/$name.key" -sha256 -days "$days" \
    -subj "/C=ES/O=remps/CN=remps $label CA" \
    -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,keyCertSign,cRLSign,digitalSignature \
    -out "$dir/ca/$name.pem" 2> /dev/null
  cp "$dir/ca/$name.pem" "$dir/$name.pem"
  chmod 644 "$dir/ca/$name.pem" "$dir/$name.pem"
}

[ $# -ge 2 ] || usage
command=$1 dir=$2
shift 2
case "$command" in
  init)
    actors="" protection=encrypt
    while [ $# -gt 0 ]; do
      case "$1" in
        --actors) [ $# -ge 2 ] || usage; actors=$2; shift 2 ;;
        --protection) [ $# -ge 2 ] || usage; protection=$2; shift 2 ;;
        *) usage ;;
      esac
    done
    [[ "$actors" =~ ^[0-9]+$ ]] && [ "$actors" -le 256 ] ||
      fail "--actors must be a number from 0 to 256, got '$actors'"
    case "$protection" in
      encrypt) kind=ENCRYPT data=ENCRYPT ;;
      # Only the payloads encrypted (and authenticated): the cheapest way to keep
      # the data confidential; submessage headers (sequence numbers, heartbeats)
      # go unauthenticated (docs/security.md).
      data) kind=NONE data=ENCRYPT ;;
      # Signed submessages cover the payload they carry; Fast DDS 2.9 cannot
      # decode a payload protected with SIGN ("Error decoding encoded payload").
      sign) kind=SIGN data=NONE ;;
      *) fail "--protection must be encrypt, data or sign, got '$protection'" ;;
    esac
    if [ -e "$dir" ] && [ -n "$(ls -A "$dir")" ]; then fail "$dir exists and is not empty"; fi
    mkdir -p "$dir/ca"
    chmod 700 "$dir/ca"
    ca "$dir" identity_ca identity
    ca "$dir" permissions_ca permissions
    sed -e "s/@RTPS_PROTECTION@/$kind/" -e "s/@METADATA_PROTECTION@/$kind/" \
      -e "s/@DATA_PROTECTION@/$data/" "$here/governance.xml" \
      > "$dir/governance.xml"
    openssl smime -sign -in "$dir/governance.xml" -text -out "$dir/governance.p7s" \
      -signer "$dir/ca/permissions_ca.pem" -inkey "$dir/ca/permissions_ca.key" 2> /dev/null
    chmod 644 "$dir/governance.xml" "$dir/governance.p7s"
    identity "$dir" learner
    identity "$dir" configurator
    identity "$dir" monitor
    for ((k = 0; k < actors; k++)); do identity "$dir" "actor-$k"; done
    ;;
  add-actor)
    [ $# -eq 1 ] || usage
    [[ "$1" =~ ^[0-9]+$ ]] || fail "the actor id must be a number, got '$1'"
    [ -f "$dir/ca/identity_ca.key" ] && [ -f "$dir/ca/permissions_ca.key" ] ||
      fail "$dir holds no CA keys (made by remps security init)"
    identity "$dir" "actor-$1"
    ;;
  *) usage ;;
esac
