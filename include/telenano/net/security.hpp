// DDS Security for a station's participant: authentication (PKI-DH, X.509
// identities from the lab's CA), access control (governance and
// permissions documents signed by that CA) and encryption (AES-GCM), by
// Cyclone DDS's three built-in plugins (libdds_security_auth, _ac, _crypto).
//
// An enclave is the key material of one participant, after ROS 2's SROS2
// keystore: <keystore>/enclaves/<name>/{identity_ca.cert.pem, cert.pem,
// key.pem, permissions_ca.cert.pem, governance.p7s, permissions.p7s}
// (telenano/net/keystore.hpp makes them; docs/net.md, "Security").
//
// Setup only: reads files and may throw; nothing here is real-time.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace telenano::net {

struct EnclaveFiles {
  std::filesystem::path dir;
  std::filesystem::path identity_ca;     // identity_ca.cert.pem: the CA identities are checked against
  std::filesystem::path certificate;     // cert.pem: this participant's identity
  std::filesystem::path private_key;     // key.pem: its key (mode 0600)
  std::filesystem::path permissions_ca;  // permissions_ca.cert.pem: the CA that signs the documents
  std::filesystem::path governance;      // governance.p7s: the domain's rules (S/MIME, signed)
  std::filesystem::path permissions;     // permissions.p7s: what this participant may publish and read
};

// The files of an enclave: `dir` is the enclave itself when it holds
// cert.pem, else a keystore whose enclaves/<enclave> is taken. Throws
// InvalidParameter for an enclave name other than letters, digits, '_', '-'.
EnclaveFiles enclave_files(const std::string& dir, const std::string& enclave);

// What the check found in an enclave.
struct EnclaveSummary {
  std::string subject;     // the identity's subject ("CN=master")
  std::string role;        // the permissions' role (master, slave or watch)
  std::string not_before;  // the identity's validity, UTC (YYYY-MM-DDThh:mm:ssZ)
  std::string not_after;
};

// Checks an enclave before a participant is made from it, so that a bad
// one fails with a message naming its file rather than a refusal by DDS:
// every file present and readable; the private key readable by its owner
// only (no group or other bits) and matching the certificate; the
// certificate valid now and issued by the identity CA; both documents
// S/MIME signed by the permissions CA, and well-formed XML. Throws
// FileError or FormatError naming the file and the reason.
EnclaveSummary check_enclave(const EnclaveFiles& files);

// The participant QoS properties (dds.sec.auth.*, dds.sec.access.*,
// dds.sec.crypto.*) that run the participant with the enclave: Cyclone's
// three plugins by their full paths, the files as file: URIs.
std::vector<std::pair<std::string, std::string>> security_properties(const EnclaveFiles& files);

// The directory of Cyclone DDS's security plugins (found at build time);
// Error when a plugin is not there.
std::filesystem::path security_plugin_dir();

// Whether `text` is well-formed XML (libxml2, without network, DTDs or
// entity substitution); else false with libxml2's line and reason in `why`.
bool xml_well_formed(const std::string& text, std::string& why);

// What one read of a permissions document found (libxml2, as xml_well_formed).
struct PermissionsDocument {
  bool well_formed = false;  // else libxml2's line and reason in `why`, role and subject ""
  std::string why;
  std::string role;     // its first grant named "telenano_<role>": "master", "slave", "watch"; "" for none
  std::string subject;  // the first subject_name ("" when absent)
};
PermissionsDocument read_permissions(const std::string& xml);

// The role alone ("" for none or for a document that is not XML).
inline std::string permissions_role(const std::string& xml) { return read_permissions(xml).role; }
// The subject alone ("" when absent or not XML).
inline std::string permissions_subject(const std::string& xml) { return read_permissions(xml).subject; }

}  // namespace telenano::net
