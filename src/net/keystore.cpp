#include "telenano/net/keystore.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <ctime>

#include <fmt/format.h>
#include <openssl/bn.h>
#include <openssl/rand.h>

#include "openssl_util.hpp"
#include "telenano/core/error.hpp"

namespace telenano::net {

namespace fs = std::filesystem;

namespace {

constexpr unsigned kPublicMode = 0644;
constexpr unsigned kPrivateMode = 0600;

struct Paths {
  fs::path ca_cert, ca_key, governance_xml, governance_p7s, enclaves;
};
Paths paths_of(const fs::path& keystore) {
  return {keystore / "public" / "ca.cert.pem", keystore / "private" / "ca.key.pem",
          keystore / "enclaves" / "governance.xml", keystore / "enclaves" / "governance.p7s", keystore / "enclaves"};
}

void check_days(double days) {
  if (!(std::isfinite(days) && days > 0.0 && days <= 36500.0))
    throw InvalidParameter("days", days, "must be in (0, 36500]");
}

// A new EC P-256 key.
ossl::Key new_key() {
  ossl::Key k(EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256"));
  if (!k) throw Error("keys: EC P-256 key generation failed: " + ossl::last_error());
  return k;
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (ext == nullptr || X509_add_ext(cert, ext, -1) != 1) {
    X509_EXTENSION_free(ext);
    throw Error("keys: certificate extension " + std::string(value) + ": " + ossl::last_error());
  }
  X509_EXTENSION_free(ext);
}

// A certificate for `key` named CN=`cn`, issued by `issuer` (self-signed
// when null) with `issuer_key`; a CA when `ca`.
ossl::Cert new_cert(const std::string& cn, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key, const Validity& v,
                    bool ca) {
  if (v.not_after <= v.not_before) throw InvalidParameter("validity", "not_after", "must be after not_before");
  ossl::Cert c(X509_new());
  X509_set_version(c.get(), 2);  // X.509 v3
  unsigned char serial[16];
  if (RAND_bytes(serial, sizeof serial) != 1) throw Error("keys: no random serial: " + ossl::last_error());
  serial[0] &= 0x7f;  // positive
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(c.get()));
  BN_free(bn);
  ASN1_TIME_set(X509_getm_notBefore(c.get()), static_cast<time_t>(v.not_before));
  ASN1_TIME_set(X509_getm_notAfter(c.get()), static_cast<time_t>(v.not_after));
  X509_set_pubkey(c.get(), key);
  X509_NAME* name = X509_get_subject_name(c.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  X509_set_issuer_name(c.get(), issuer != nullptr ? X509_get_subject_name(issuer) : name);
  X509* const by = issuer != nullptr ? issuer : c.get();
  add_extension(c.get(), by, NID_subject_key_identifier, "hash");
  if (ca) {
    add_extension(c.get(), by, NID_basic_constraints, "critical,CA:TRUE");
    // digitalSignature too: the CA signs the governance and permissions (S/MIME).
    add_extension(c.get(), by, NID_key_usage, "critical,digitalSignature,keyCertSign,cRLSign");
  } else {
    add_extension(c.get(), by, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(c.get(), by, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  if (X509_sign(c.get(), issuer_key, EVP_sha256()) <= 0) throw Error("keys: signing failed: " + ossl::last_error());
  return c;
}

std::string cert_pem(X509* c) {
  ossl::Bio b(BIO_new(BIO_s_mem()));
  PEM_write_bio_X509(b.get(), c);
  return ossl::bio_text(b.get());
}

std::string key_pem(EVP_PKEY* k) {
  ossl::Bio b(BIO_new(BIO_s_mem()));
  PEM_write_bio_PrivateKey(b.get(), k, nullptr, nullptr, 0, nullptr, nullptr);
  return ossl::bio_text(b.get());
}

std::string smime_sign(X509* ca, EVP_PKEY* key, const std::string& text) {
  // Detached and text/plain, as `openssl smime -sign -text` (and SROS2) sign.
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  ossl::Bio in = ossl::memory_bio(text);
  ossl::Pkcs7 p7(PKCS7_sign(ca, key, nullptr, in.get(), flags));
  if (!p7) throw Error("keys: S/MIME signing failed: " + ossl::last_error());
  ossl::Bio out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1)
    throw Error("keys: S/MIME writing failed: " + ossl::last_error());
  return ossl::bio_text(out.get());
}

std::string xml_time(std::int64_t t) {
  const time_t tt = static_cast<time_t>(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour,
                     tm.tm_min, tm.tm_sec);
}

void make_dir(const fs::path& dir, unsigned mode) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw FileError(dir.string(), ec.message());
  if (::chmod(dir.c_str(), static_cast<mode_t>(mode)) != 0) throw FileError(dir.string(), "chmod failed");
}

bool valid_name(const std::string& s) {
  return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

}  // namespace

const char* to_string(Role role) noexcept {
  switch (role) {
    case Role::kMaster: return "master";
    case Role::kSlave: return "slave";
    case Role::kWatch: return "watch";
  }
  return "?";
}

Role parse_role(const std::string& name) {
  for (const Role r : {Role::kMaster, Role::kSlave, Role::kWatch})
    if (name == to_string(r)) return r;
  throw InvalidParameter("role", name, "must be master, slave or watch");
}

Validity valid_for_days(double days) {
  check_days(days);
  const auto now = static_cast<std::int64_t>(std::time(nullptr));
  return {now - 3600, now + static_cast<std::int64_t>(std::llround(days * 86400.0))};
}

std::string governance_xml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>230</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(Role role, const std::string& subject, const Validity& window) {
  const char* master = "<topic>rt/*/master/*</topic>";
  const char* slave = "<topic>rt/*/slave/*</topic>";
  std::string rules;
  switch (role) {
    case Role::kMaster:
      rules = fmt::format("<publish><topics>{}</topics></publish>\n        <subscribe><topics>{}</topics></subscribe>",
                          master, slave);
      break;
    case Role::kSlave:
      rules = fmt::format("<publish><topics>{}</topics></publish>\n        <subscribe><topics>{}</topics></subscribe>",
                          slave, master);
      break;
    case Role::kWatch: rules = fmt::format("<subscribe><topics>{}{}</topics></subscribe>", master, slave); break;
  }
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="telenano_{}">
      <subject_name>{}</subject_name>
      <validity>
        <not_before>{}</not_before>
        <not_after>{}</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>230</max></id_range>
        </domains>
        {}
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)",
                     to_string(role), subject, xml_time(window.not_before), xml_time(window.not_after), rules);
}

void create_keystore(const fs::path& dir, double ca_days) {
  check_days(ca_days);
  const Paths p = paths_of(dir);
  if (fs::exists(p.ca_key) || fs::exists(p.ca_cert))
    throw FileError(p.ca_cert.string(), "the keystore already has a CA (remove it to start over)");
  make_dir(dir / "public", 0755);
  make_dir(dir / "private", 0700);
  make_dir(p.enclaves, 0755);
  ossl::Key key = new_key();
  ossl::Cert ca = new_cert("telenano lab CA", key.get(), nullptr, key.get(), valid_for_days(ca_days), true);
  ossl::write_text(p.ca_key, key_pem(key.get()), kPrivateMode);
  ossl::write_text(p.ca_cert, cert_pem(ca.get()), kPublicMode);
  // SROS2 names the two roles of the one CA apart.
  ossl::write_text(dir / "public" / "identity_ca.cert.pem", cert_pem(ca.get()), kPublicMode);
  ossl::write_text(dir / "public" / "permissions_ca.cert.pem", cert_pem(ca.get()), kPublicMode);
  const std::string gov = governance_xml();
  ossl::write_text(p.governance_xml, gov, kPublicMode);
  ossl::write_text(p.governance_p7s, smime_sign(ca.get(), key.get(), gov), kPublicMode);
}

std::string sign_document(const fs::path& keystore, const std::string& text) {
  const Paths p = paths_of(keystore);
  ossl::Cert ca = ossl::load_cert(p.ca_cert);
  ossl::Key key = ossl::load_key(p.ca_key);
  return smime_sign(ca.get(), key.get(), text);
}

EnclaveFiles add_enclave(const fs::path& keystore, const EnclaveSpec& spec) {
  if (!valid_name(spec.name)) throw InvalidParameter("name", spec.name, "must be 1 to 64 letters, digits, '_' or '-'");
  const Paths p = paths_of(keystore);
  if (!fs::exists(p.ca_cert)) throw FileError(p.ca_cert.string(), "no CA here: run `telenano keys create-ca` first");
  ossl::Cert ca = ossl::load_cert(p.ca_cert);
  ossl::Key ca_key = ossl::load_key(p.ca_key);
  const std::string gov = ossl::read_text(p.governance_p7s);

  const EnclaveFiles f = enclave_files(keystore.string(), spec.name);
  make_dir(f.dir, 0755);
  ossl::Key key = new_key();
  ossl::Cert cert = new_cert(spec.name, key.get(), ca.get(), ca_key.get(), spec.identity, false);
  ossl::write_text(f.private_key, key_pem(key.get()), kPrivateMode);
  ossl::write_text(f.certificate, cert_pem(cert.get()), kPublicMode);
  ossl::write_text(f.identity_ca, cert_pem(ca.get()), kPublicMode);
  ossl::write_text(f.permissions_ca, cert_pem(ca.get()), kPublicMode);
  ossl::write_text(f.governance, gov, kPublicMode);
  const std::string perms = permissions_xml(spec.role, ossl::subject_of(cert.get()), spec.permissions);
  ossl::write_text(f.dir / "permissions.xml", perms, kPublicMode);
  ossl::write_text(f.permissions, smime_sign(ca.get(), ca_key.get(), perms), kPublicMode);
  return f;
}

std::vector<EnclaveInfo> list_enclaves(const fs::path& keystore) {
  const Paths p = paths_of(keystore);
  if (!fs::is_directory(p.enclaves)) throw FileError(p.enclaves.string(), "not a keystore (no enclaves folder)");
  std::vector<EnclaveInfo> out;
  for (const auto& entry : fs::directory_iterator(p.enclaves)) {
    if (!entry.is_directory()) continue;
    EnclaveInfo info;
    info.name = entry.path().filename().string();
    try {
      // (a folder without cert.pem is named as the keystore's enclave, so its problem names that file)
      const EnclaveFiles f = enclave_files(keystore.string(), info.name);
      const ossl::Cert c = ossl::load_cert(f.certificate);
      info.subject = ossl::subject_of(c.get());
      info.not_before = ossl::iso_time(X509_get0_notBefore(c.get()));
      info.not_after = ossl::iso_time(X509_get0_notAfter(c.get()));
      info.role = permissions_role(ossl::read_text(f.dir / "permissions.xml"));
      const EnclaveSummary s = check_enclave(f);
      info.role = s.role;
      info.usable = true;
    } catch (const Error& e) {
      info.problem = e.what();
    }
    out.push_back(info);
  }
  std::sort(out.begin(), out.end(), [](const EnclaveInfo& a, const EnclaveInfo& b) { return a.name < b.name; });
  return out;
}

}  // namespace telenano::net
