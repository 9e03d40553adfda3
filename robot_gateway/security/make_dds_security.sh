#!/usr/bin/env bash
# usage: make_dds_security.sh [OUT_DIR] [PREFIX]
# Creates the DDS Security material for a robot's domain in OUT_DIR (default
# build/security): a CA, one identity per participant role, the governance and
# permissions documents signed by the CA, and vpf_secure_profiles.xml with one
# participant profile per role (vpf_secure_<role>), to use with
#   --dds-profiles OUT_DIR/vpf_secure_profiles.xml --dds-profile vpf_secure_<role>
# Roles: gateway (robot PC: publishes observations/results/states, applies actions),
#        trainer (publishes actions and env commands), camera (a capture program or the
#        camera twin: publishes camera frames, reads robot states), monitor (reads everything).
# Governance: unauthenticated participants may not join; every topic is read- and
# write-access controlled; payloads are encrypted (AES-GCM).
set -euo pipefail
OUT=$(realpath -m "${1:-build/security}")
PREFIX=${2:-vpf_secure}   # profile names PREFIX_<role>; another prefix lets two CAs coexist in one process
DAYS=${VPF_SECURITY_DAYS:-3650}
mkdir -p "$OUT"
cd "$OUT"
SUBJ="/C=DE/O=vpf"

if [ ! -f ca_key.pem ]; then
  openssl ecparam -name prime256v1 -genkey -noout -out ca_key.pem
  openssl req -new -x509 -key ca_key.pem -out ca_cert.pem -days "$DAYS" -subj "$SUBJ/CN=vpf DDS CA" 2>/dev/null
fi

for role in gateway trainer camera monitor; do
  [ -f "${role}_cert.pem" ] && continue
  openssl ecparam -name prime256v1 -genkey -noout -out "${role}_key.pem"
  openssl req -new -key "${role}_key.pem" -out "${role}.csr" -subj "$SUBJ/CN=vpf $role" 2>/dev/null
  openssl x509 -req -in "${role}.csr" -CA ca_cert.pem -CAkey ca_key.pem -CAcreateserial \
    -out "${role}_cert.pem" -days "$DAYS" 2>/dev/null
  rm -f "${role}.csr"
done

NOT_BEFORE=$(date -u +%Y-%m-%dT%H:%M:%S)
NOT_AFTER=$(date -u -d "+$DAYS days" +%Y-%m-%dT%H:%M:%S)

cat > governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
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

grant() {  # role, publish topics, subscribe topics
  local role=$1 pubs=$2 subs=$3
  echo "    <grant name=\"vpf_$role\">"
  echo "      <subject_name>CN=vpf $role, O=vpf, C=DE</subject_name>"
  echo "      <validity><not_before>$NOT_BEFORE</not_before><not_after>$NOT_AFTER</not_after></validity>"
  echo "      <allow_rule>"
  echo "        <domains><id_range><min>0</min><max>232</max></id_range></domains>"
  if [ -n "$pubs" ]; then
    echo "        <publish><topics>"; for t in $pubs; do echo "          <topic>$t</topic>"; done; echo "        </topics></publish>"
  fi
  if [ -n "$subs" ]; then
    echo "        <subscribe><topics>"; for t in $subs; do echo "          <topic>$t</topic>"; done; echo "        </topics></subscribe>"
  fi
  echo "      </allow_rule>"
  echo "      <default>DENY</default>"
  echo "    </grant>"
}
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">'
  echo '  <permissions>'
  grant gateway "vpf/observation vpf/path_state vpf/step_result vpf/robot_state vpf/episode vpf/env_info" "vpf/action vpf/env_command vpf/camera_frame"
  grant trainer "vpf/action vpf/env_command vpf/trainer_status" "vpf/observation vpf/observation_batch vpf/path_state vpf/step_result vpf/robot_state vpf/episode vpf/env_info"
  grant camera "vpf/camera_frame" "vpf/robot_state"
  grant monitor "" "vpf/*"
  echo '  </permissions>'
  echo '</dds>'
} > permissions.xml

for doc in governance permissions; do
  openssl smime -sign -in "$doc.xml" -text -out "$doc.smime" -signer ca_cert.pem -inkey ca_key.pem
done

profile() {  # role
  local role=$1
  cat <<XML
    <participant profile_name="${PREFIX}_$role">
      <rtps>
        <name>vpf $role</name>
        <userTransports><transport_id>${PREFIX}_shm</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <propertiesPolicy>
          <properties>
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_ca</name><value>file://$OUT/ca_cert.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name><value>file://$OUT/${role}_cert.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.private_key</name><value>file://$OUT/${role}_key.pem</value></property>
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name><value>file://$OUT/ca_cert.pem</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.governance</name><value>file://$OUT/governance.smime</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions</name><value>file://$OUT/permissions.smime</value></property>
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
XML
}

# Only participants here: every vpf process loads the project's QoS profiles
# (pipeline/profiles/vpf_dds_profiles.xml) first, then this file.
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">'
  echo '  <profiles>'
  echo '    <transport_descriptors><transport_descriptor>'
  echo "      <transport_id>${PREFIX}_shm</transport_id><type>SHM</type>"
  echo '      <segment_size>67108864</segment_size><port_queue_capacity>1024</port_queue_capacity>'
  echo '    </transport_descriptor></transport_descriptors>'
  for role in gateway trainer camera monitor; do profile "$role"; done
  echo '  </profiles>'
  echo '</dds>'
} > vpf_secure_profiles.xml
echo "vpf DDS security material in $OUT (profiles: ${PREFIX}_gateway, ${PREFIX}_trainer, ${PREFIX}_camera, ${PREFIX}_monitor)"
