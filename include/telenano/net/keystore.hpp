// The lab's keys for DDS Security, after ROS 2's SROS2 keystore:
//
//   <keystore>/public/ca.cert.pem          the lab's CA (identities and documents)
//   <keystore>/private/ca.key.pem          its key (mode 0600, folder 0700)
//   <keystore>/enclaves/governance.xml|.p7s  the domain's rules, signed
//   <keystore>/enclaves/<name>/            one participant's enclave (security.hpp)
//
// Keys are EC P-256 (prime256v1, as SROS2), certificates and S/MIME
// signatures SHA-256, made with OpenSSL's libcrypto in this process: private
// keys are created with mode 0600 and never exist with wider permissions.
//
// Setup only: throws Error, FileError or InvalidParameter naming the file or
// the parameter.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "telenano/net/security.hpp"

namespace telenano::net {

// What a participant may do: a master writes rt/*/master/* and reads
// rt/*/slave/*; a slave the other way round; a watcher only reads both.
enum class Role { kMaster, kSlave, kWatch };
const char* to_string(Role role) noexcept;
// "master", "slave" or "watch"; InvalidParameter("role", ...) otherwise.
Role parse_role(const std::string& name);

// A validity window, Unix time [s].
struct Validity {
  std::int64_t not_before = 0;
  std::int64_t not_after = 0;
};
// From an hour ago (clocks of lab machines differ) for `days` days.
Validity valid_for_days(double days);

// Makes a keystore at `dir` (created; refused when it already holds a CA):
// the CA, valid for `ca_days`, and the signed governance. Throws
// InvalidParameter("days", ...) outside (0, 36500].
void create_keystore(const std::filesystem::path& dir, double ca_days = 3650.0);

struct EnclaveSpec {
  Role role = Role::kMaster;
  std::string name;      // letters, digits, '_', '-'; the identity's CN
  Validity identity;     // the certificate's window
  Validity permissions;  // the permissions document's window
};
// Adds (or renews) the enclave <keystore>/enclaves/<name>: a new key and
// certificate from the keystore's CA, the permissions of the role signed by
// it, the CA and the governance copied in (an enclave folder can be copied
// to the station's machine on its own). Returns its files.
EnclaveFiles add_enclave(const std::filesystem::path& keystore, const EnclaveSpec& spec);

struct EnclaveInfo {
  std::string name;
  std::string role;
  std::string subject;
  std::string not_before, not_after;  // UTC
  bool usable = false;                // check_enclave passed
  std::string problem;                // why not
};
// The keystore's enclaves, by name.
std::vector<EnclaveInfo> list_enclaves(const std::filesystem::path& keystore);

// `text` as S/MIME signed by the keystore's CA (detached, text/plain: what
// Cyclone's access control verifies).
std::string sign_document(const std::filesystem::path& keystore, const std::string& text);

// The governance telenano uses on every domain Cyclone's security takes
// (0 .. 230): only authenticated participants with permissions join;
// discovery and liveliness encrypted; every topic's data encrypted and
// authenticated (AES-GCM) and its submessages (data, heartbeats,
// acknowledgements) signed (AES-GMAC: the payload is not encrypted twice),
// read and write access controlled. Whole RTPS
// messages are not protected on top (Cyclone 0.10 does not parse
// rtps_protection_kind SIGN; docs/net.md, "Security").
std::string governance_xml();
// The permissions of `role` for the identity `subject`, valid over `window`.
std::string permissions_xml(Role role, const std::string& subject, const Validity& window);

}  // namespace telenano::net
