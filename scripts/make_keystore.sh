#!/usr/bin/env bash
# Makes an SROS2 keystore with openssl, laid out as `ros2 security create_keystore` and
# `create_enclave` lay it out, so that our nodes and Jazzy nodes read it alike:
#   KEYSTORE/public/ca.cert.pem        (identity_ca.cert.pem, permissions_ca.cert.pem: symlinks)
#   KEYSTORE/private/ca.key.pem        (identity_ca.key.pem, permissions_ca.key.pem: symlinks)
#   KEYSTORE/enclaves/governance.xml + governance.p7s
#   KEYSTORE/enclaves/<enclave>/cert.pem key.pem permissions.xml permissions.p7s, and symlinks to
#     the two CA certificates and governance.p7s
# One enclave per <enclave path=...> of the policy (SROS2's policy format; default
# params/security/policy.xml), its permissions generated from the profiles' topics and services
# with their wire names (rt/ topics, rq/…Request and rr/…Reply service topics).
#
#   scripts/make_keystore.sh KEYSTORE [--policy FILE] [--domain ID] [--days N]
#                            [--not-before YYYYMMDDHHMMSSZ --not-after YYYYMMDDHHMMSSZ]
#
# --domain: the domain the governance and permissions cover (default $ROS_DOMAIN_ID, else 0, as
# SROS2). --days: validity of the enclave certificates and permissions (default 3650).
# --not-before/--not-after: explicit certificate validity (tests make expired certificates).
# An existing CA is kept (enclaves can be added later); an enclave's key and certificate are
# kept if present, its permissions are always regenerated and re-signed.
set -euo pipefail

usage() {
  sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

[ $# -ge 1 ] || usage
keystore=$1
shift
here=$(cd "$(dirname "$0")" && pwd)
policy="$here/../params/security/policy.xml"
domain=${ROS_DOMAIN_ID:-0}
days=3650
not_before=""
not_after=""
while [ $# -gt 0 ]; do
  case "$1" in
    --policy) policy=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --days) days=$2; shift 2 ;;
    --not-before) not_before=$2; shift 2 ;;
    --not-after) not_after=$2; shift 2 ;;
    *) usage ;;
  esac
done
if ! [[ "$domain" =~ ^[0-9]+$ ]] || [ "$domain" -gt 232 ]; then
  echo "make_keystore.sh: domain '$domain' is not an integer in [0, 232]" >&2
  exit 2
fi
[ -f "$policy" ] || { echo "make_keystore.sh: no policy file $policy" >&2; exit 2; }
xmllint --noout "$policy"
command -v openssl > /dev/null || { echo "make_keystore.sh: openssl is needed" >&2; exit 2; }

# Validity as OpenSSL's `ca` wants it (UTC, YYYYMMDDHHMMSSZ); a day back, as SROS2 does, so that
# a peer whose clock is a little behind does not see a certificate from the future.
if [ -z "$not_before" ]; then not_before=$(date -u -d '1 day ago' +%Y%m%d%H%M%SZ); fi
if [ -z "$not_after" ]; then not_after=$(date -u -d "$days days" +%Y%m%d%H%M%SZ); fi
# The permissions' <validity> in XML dateTime form.
xml_time() { echo "${1:0:4}-${1:4:2}-${1:6:2}T${1:8:2}:${1:10:2}:${1:12:2}"; }

mkdir -p "$keystore/public" "$keystore/private" "$keystore/enclaves"
chmod 700 "$keystore/private"
ca_cert="$keystore/public/ca.cert.pem"
ca_key="$keystore/private/ca.key.pem"

# The CA (DDS-Security 9.3.1: prime256v1, SHA-256), once.
if [ ! -f "$ca_cert" ] || [ ! -f "$ca_key" ]; then
  (umask 077 && openssl ecparam -name prime256v1 -genkey -noout -out "$ca_key")
  openssl req -new -x509 -sha256 -key "$ca_key" -subj "/CN=sros2CA" -days "$days" \
    -addext "basicConstraints=critical,CA:TRUE,pathlen:1" -out "$ca_cert"
fi
for role in identity_ca permissions_ca; do
  ln -sfn ca.cert.pem "$keystore/public/$role.cert.pem"
  ln -sfn ca.key.pem "$keystore/private/$role.key.pem"
done

sign() { # sign FILE.xml FILE.p7s: S/MIME clear-signed text, as SROS2 signs
  openssl smime -sign -text -md sha256 -in "$1" -out "$2" -signer "$ca_cert" -inkey "$ca_key"
}

# Governance: SROS2's default (everything protected, payloads and discovery encrypted, every
# message signed, unauthenticated participants refused), for this domain.
governance="$keystore/enclaves/governance.xml"
cat > "$governance" << EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id>$domain</id>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign "$governance" "$keystore/enclaves/governance.p7s"

xpath() { xmllint --xpath "$1" "$policy" 2> /dev/null || true; }

# The fully qualified ROS name of a policy name, as rcl resolves it: absolute as is, `~` is
# the node's namespace and name, anything else is relative to the namespace.
resolve() { # resolve NAME NS NODE
  local name=$1 ns=$2 node=$3
  ns=${ns%/}
  case "$name" in
    /*) echo "$name" ;;
    "~") echo "$ns/$node" ;;
    \~/*) echo "$ns/$node/${name#\~/}" ;;
    *) echo "$ns/$name" ;;
  esac
}

# The <topic> elements of one access kind (publish or subscribe) for one profile.
# Topics: rt<name>. A service server (reply) publishes rr<name>Reply and subscribes
# rq<name>Request; a client (request) the other way round.
wire_topics() { # wire_topics PROFILE_XPATH publish|subscribe NS NODE
  local p=$1 kind=$2 ns=$3 node=$4 name
  local server_pub="rr%sReply" server_sub="rq%sRequest"
  while IFS= read -r name; do
    [ -n "$name" ] && printf '            <topic>rt%s</topic>\n' "$(resolve "$name" "$ns" "$node")"
  done <<< "$(xpath "$p/topics[@$kind='ALLOW']/topic/text()")"
  for role in reply request; do
    local fmt
    if [ "$role" = reply ] && [ "$kind" = publish ]; then fmt=$server_pub; fi
    if [ "$role" = reply ] && [ "$kind" = subscribe ]; then fmt=$server_sub; fi
    if [ "$role" = request ] && [ "$kind" = publish ]; then fmt=$server_sub; fi
    if [ "$role" = request ] && [ "$kind" = subscribe ]; then fmt=$server_pub; fi
    while IFS= read -r name; do
      # shellcheck disable=SC2059 # the format is one of the two above
      [ -n "$name" ] && printf "            <topic>$fmt</topic>\n" "$(resolve "$name" "$ns" "$node")"
    done <<< "$(xpath "$p/services[@$role='ALLOW']/service/text()")"
  done
  return 0
}

# A certificate for CN=<enclave>, signed by the CA with `openssl ca` (explicit dates).
make_identity() { # make_identity ENCLAVE DIR
  local enclave=$1 dir=$2 work
  work=$(mktemp -d)
  touch "$work/index.txt"
  openssl rand -hex 16 > "$work/serial"
  cat > "$work/ca.cnf" << EOF
[ca]
default_ca = sros2
[sros2]
database = $work/index.txt
serial = $work/serial
new_certs_dir = $work
certificate = $ca_cert
private_key = $ca_key
default_md = sha256
policy = any
unique_subject = no
copy_extensions = none
x509_extensions = enclave
[any]
commonName = supplied
[enclave]
basicConstraints = critical,CA:FALSE
EOF
  (umask 077 && openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem")
  # `\/` keeps the slashes of the enclave name inside the common name.
  openssl req -new -sha256 -key "$dir/key.pem" -subj "/CN=${enclave//\//\\/}" -out "$work/csr.pem"
  openssl ca -batch -notext -config "$work/ca.cnf" -in "$work/csr.pem" \
    -startdate "$not_before" -enddate "$not_after" -out "$dir/cert.pem" 2> "$work/log" || {
    cat "$work/log" >&2
    rm -rf "$work"
    return 1
  }
  rm -rf "$work"
}

count=$(xpath "count(/policy/enclaves/enclave)")
[ "${count:-0}" -gt 0 ] || { echo "make_keystore.sh: no enclave in $policy" >&2; exit 2; }
for ((i = 1; i <= count; i++)); do
  e="/policy/enclaves/enclave[$i]"
  enclave=$(xpath "string($e/@path)")
  [[ "$enclave" =~ ^(/[A-Za-z_][A-Za-z0-9_]*)+$ ]] || {
    echo "make_keystore.sh: enclave '$enclave' is not a valid ROS namespace" >&2
    exit 2
  }
  dir="$keystore/enclaves/${enclave#/}"
  mkdir -p "$dir"
  rel=$(realpath --relative-to="$dir" "$keystore")
  ln -sfn "$rel/public/identity_ca.cert.pem" "$dir/identity_ca.cert.pem"
  ln -sfn "$rel/public/permissions_ca.cert.pem" "$dir/permissions_ca.cert.pem"
  ln -sfn "$rel/enclaves/governance.p7s" "$dir/governance.p7s"
  if [ ! -f "$dir/cert.pem" ] || [ ! -f "$dir/key.pem" ]; then make_identity "$enclave" "$dir"; fi

  publish="" subscribe=""
  profiles=$(xpath "count($e/profiles/profile)")
  for ((j = 1; j <= profiles; j++)); do
    p="$e/profiles/profile[$j]"
    ns=$(xpath "string($p/@ns)")
    node=$(xpath "string($p/@node)")
    publish+=$(wire_topics "$p" publish "${ns:-/}" "$node")$'\n'
    subscribe+=$(wire_topics "$p" subscribe "${ns:-/}" "$node")$'\n'
  done
  publish+="            <topic>ros_discovery_info</topic>"
  subscribe+="            <topic>ros_discovery_info</topic>"
  {
    cat << EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$enclave">
      <subject_name>CN=$enclave</subject_name>
      <validity>
        <not_before>$(xml_time "$not_before")</not_before>
        <not_after>$(xml_time "$not_after")</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id>$domain</id>
        </domains>
        <publish>
          <topics>
EOF
    grep -v '^$' <<< "$publish"
    cat << EOF
          </topics>
        </publish>
        <subscribe>
          <topics>
EOF
    grep -v '^$' <<< "$subscribe"
    cat << EOF
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } > "$dir/permissions.xml"
  xmllint --noout "$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  echo "make_keystore.sh: enclave $enclave in $dir"
done
