#include "telenano/net/security.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <vector>

#include <fmt/format.h>

#include "openssl_util.hpp"
#include "telenano/core/error.hpp"

namespace telenano::net {

namespace fs = std::filesystem;

namespace {

bool enclave_name_ok(const std::string& s) {
  return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

void require_file(const fs::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0)
    throw FileError(file.string(), "missing (every enclave file is needed: make the enclave with `telenano keys add`)");
  if (!S_ISREG(st.st_mode)) throw FileError(file.string(), "not a regular file");
  if (::access(file.c_str(), R_OK) != 0) throw FileError(file.string(), "not readable by this user");
}

// The signed content of an S/MIME document, verified against `ca`.
std::string verified_content(const fs::path& file, X509* ca, const fs::path& ca_file) {
  const std::string text = ossl::read_text(file);
  ossl::Bio in = ossl::memory_bio(text);
  BIO* content = nullptr;
  ossl::Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  ossl::Bio content_owner(content);
  if (!p7) throw FormatError(file.string(), "S/MIME", "not an S/MIME signed document: " + ossl::last_error());
  ossl::Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  ossl::Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    throw FormatError(
        file.string(), "S/MIME",
        fmt::format("the signature does not verify against {}: {}", ca_file.string(), ossl::last_error()));
  return ossl::bio_text(out.get());
}

void check_governance(const fs::path& file, X509* ca, const fs::path& ca_file) {
  std::string why;
  if (!xml_well_formed(verified_content(file, ca, ca_file), why))
    throw FormatError(file.string(), "XML", "malformed: " + why);
}

// The permissions document, read once: well-formed, its role and its subject.
PermissionsDocument checked_permissions(const fs::path& file, X509* ca, const fs::path& ca_file) {
  PermissionsDocument d = read_permissions(verified_content(file, ca, ca_file));
  if (!d.well_formed) throw FormatError(file.string(), "XML", "malformed: " + d.why);
  return d;
}

}  // namespace

EnclaveFiles enclave_files(const std::string& dir, const std::string& enclave) {
  fs::path d(dir);
  if (!fs::exists(d / "cert.pem")) {
    if (!enclave_name_ok(enclave))
      throw InvalidParameter("enclave", enclave, "must be 1 to 64 letters, digits, '_' or '-'");
    d = d / "enclaves" / enclave;
  }
  EnclaveFiles f;
  f.dir = d;
  f.identity_ca = d / "identity_ca.cert.pem";
  f.certificate = d / "cert.pem";
  f.private_key = d / "key.pem";
  f.permissions_ca = d / "permissions_ca.cert.pem";
  f.governance = d / "governance.p7s";
  f.permissions = d / "permissions.p7s";
  return f;
}

EnclaveSummary check_enclave(const EnclaveFiles& f) {
  if (!fs::is_directory(f.dir))
    throw FileError(f.dir.string(),
                    "no such enclave (make it with `telenano keys add KEYSTORE --role ... --name ...`)");
  for (const fs::path* p :
       {&f.identity_ca, &f.certificate, &f.private_key, &f.permissions_ca, &f.governance, &f.permissions})
    require_file(*p);
  struct stat st {};
  ::stat(f.private_key.c_str(), &st);
  if ((st.st_mode & 077) != 0)
    throw FileError(f.private_key.string(),
                    fmt::format("mode {:04o}: a private key must be readable by its owner only (chmod 600 it)",
                                st.st_mode & 07777));
  const ossl::Cert id_ca = ossl::load_cert(f.identity_ca);
  const ossl::Cert cert = ossl::load_cert(f.certificate);
  const ossl::Key key = ossl::load_key(f.private_key);
  const ossl::Cert perm_ca = ossl::load_cert(f.permissions_ca);
  if (X509_check_private_key(cert.get(), key.get()) != 1)
    throw FormatError(f.private_key.string(), "private key", "does not belong to " + f.certificate.string());

  EnclaveSummary s;
  s.subject = ossl::subject_of(cert.get());
  s.not_before = ossl::iso_time(X509_get0_notBefore(cert.get()));
  s.not_after = ossl::iso_time(X509_get0_notAfter(cert.get()));
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) < 0)
    throw FileError(f.certificate.string(), "the certificate expired on " + s.not_after + " (renew the enclave)");
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) > 0)
    throw FileError(f.certificate.string(), "the certificate is not valid before " + s.not_before);
  ossl::Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), id_ca.get());
  ossl::StoreCtx ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
  if (X509_verify_cert(ctx.get()) != 1)
    throw FormatError(f.certificate.string(), "X.509",
                      fmt::format("not issued by {}: {}", f.identity_ca.string(),
                                  X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get()))));

  check_governance(f.governance, perm_ca.get(), f.permissions_ca);
  const PermissionsDocument perms = checked_permissions(f.permissions, perm_ca.get(), f.permissions_ca);
  s.role = perms.role;
  if (s.role.empty()) throw FormatError(f.permissions.string(), "permissions", "grants no telenano role");
  if (perms.subject != s.subject)
    throw FormatError(
        f.permissions.string(), "permissions",
        fmt::format("grants \"{}\", not this identity \"{}\" ({})", perms.subject, s.subject, f.certificate.string()));
  return s;
}

fs::path security_plugin_dir() {
  const fs::path dir(TELENANO_DDS_SECURITY_DIR);
  for (const char* lib : {"libdds_security_auth.so", "libdds_security_ac.so", "libdds_security_crypto.so"})
    if (!fs::exists(dir / lib))
      throw Error(fmt::format("DDS Security: Cyclone DDS's plugin {} is missing (package libddsc0debian)",
                              (dir / lib).string()));
  return dir;
}

std::vector<std::pair<std::string, std::string>> security_properties(const EnclaveFiles& f) {
  const fs::path plugins = security_plugin_dir();
  const auto uri = [](const fs::path& p) { return "file:" + fs::absolute(p).lexically_normal().string(); };
  return {
      {"dds.sec.auth.library.path", (plugins / "libdds_security_auth.so").string()},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.auth.identity_ca", uri(f.identity_ca)},
      {"dds.sec.auth.identity_certificate", uri(f.certificate)},
      {"dds.sec.auth.private_key", uri(f.private_key)},
      {"dds.sec.crypto.library.path", (plugins / "libdds_security_crypto.so").string()},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", (plugins / "libdds_security_ac.so").string()},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.access.permissions_ca", uri(f.permissions_ca)},
      {"dds.sec.access.governance", uri(f.governance)},
      {"dds.sec.access.permissions", uri(f.permissions)},
  };
}

}  // namespace telenano::net
