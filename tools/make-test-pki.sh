#!/bin/sh
# Makes a throw-away DDS-Security PKI for tests and trials into DIR (created if missing):
#   ca.pem / ca.key                 identity and permissions CA (ECDSA P-256, SHA-256)
#   NAME.pem / NAME.key             identities: motiond, operator, monitor
#   governance.xml / .p7s           authentication required, discovery/RTPS/data encrypted,
#                                   read and write access control on every topic
#   permissions_NAME.xml / .p7s     motiond publishes telemetry and replies, reads commands;
#                                   operator reads everything and is the only one that may write
#                                   motiond/command; monitor reads everything, writes nothing
# The .xml documents are signed with `openssl smime` by the CA, as DDS-Security requires.
# Private keys are generated here and never belong in the repository.
# Usage: make-test-pki.sh DIR [DAYS]
set -eu

dir=${1:?usage: make-test-pki.sh DIR [DAYS]}
days=${2:-30}
mkdir -p "$dir"
cd "$dir"
umask 077

subject_base="/C=DE/O=motiond test"

openssl ecparam -name prime256v1 -genkey -noout -out ca.key 2>/dev/null
openssl req -x509 -new -key ca.key -sha256 -days "$days" -subj "$subject_base/CN=motiond test CA" \
  -out ca.pem 2>/dev/null

for name in motiond operator monitor; do
  openssl ecparam -name prime256v1 -genkey -noout -out "$name.key" 2>/dev/null
  openssl req -new -key "$name.key" -sha256 -subj "$subject_base/CN=$name" -out "$name.csr" 2>/dev/null
  openssl x509 -req -in "$name.csr" -CA ca.pem -CAkey ca.key -CAcreateserial -sha256 -days "$days" \
    -out "$name.pem" 2>/dev/null
  rm -f "$name.csr"
done
rm -f ca.srl

domains='<domains><id_range><min>0</min><max>232</max></id_range></domains>'

cat > governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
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
XML

not_before=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

# permissions NAME PUBLISH_TOPICS SUBSCRIBE_TOPICS (space-separated; empty = none)
permissions() {
  name=$1
  subject=$(openssl x509 -in "$name.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
    echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
    echo '  <permissions>'
    echo "    <grant name=\"$name\">"
    echo "      <subject_name>$subject</subject_name>"
    echo "      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>"
    echo '      <allow_rule>'
    echo "        $domains"
    if [ -n "$2" ]; then
      echo '        <publish><topics>'
      for t in $2; do echo "          <topic>$t</topic>"; done
      echo '        </topics></publish>'
    fi
    if [ -n "$3" ]; then
      echo '        <subscribe><topics>'
      for t in $3; do echo "          <topic>$t</topic>"; done
      echo '        </topics></subscribe>'
    fi
    echo '      </allow_rule>'
    echo '      <default>DENY</default>'
    echo '    </grant>'
    echo '  </permissions>'
    echo '</dds>'
  } > "permissions_$name.xml"
}

telemetry="motiond/state motiond/stats motiond/events motiond/reply rt/joint_states"
permissions motiond "$telemetry" "motiond/command"
permissions operator "motiond/command" "$telemetry"
permissions monitor "" "$telemetry"

for doc in governance permissions_motiond permissions_operator permissions_monitor; do
  openssl smime -sign -in "$doc.xml" -text -out "$doc.p7s" -signer ca.pem -inkey ca.key
done
chmod 0644 ./*.pem ./*.xml ./*.p7s
echo "test PKI written to $dir"
