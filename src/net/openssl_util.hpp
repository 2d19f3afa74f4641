// OpenSSL (libcrypto) handles owned by unique_ptr, and the few reads and
// writes the keystore and its check share. Setup code only.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

namespace telenano::net::ossl {

struct BioFree {
  void operator()(BIO* b) const { BIO_free_all(b); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct CertFree {
  void operator()(X509* c) const { X509_free(c); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
struct StoreCtxFree {
  void operator()(X509_STORE_CTX* s) const { X509_STORE_CTX_free(s); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Cert = std::unique_ptr<X509, CertFree>;
using Store = std::unique_ptr<X509_STORE, StoreFree>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, StoreCtxFree>;
using Pkcs7 = std::unique_ptr<PKCS7, Pkcs7Free>;

// OpenSSL's reason for the last failure (and clears its error queue).
std::string last_error();

// A memory BIO over `text` (which must outlive it).
Bio memory_bio(const std::string& text);
// Everything written into a memory BIO.
std::string bio_text(BIO* b);

// The whole of a file; FileError naming it when it cannot be read.
std::string read_text(const std::filesystem::path& file);
// Writes `text` to `file` created with `mode` (0600 for private keys: the
// file never exists with wider permissions); FileError naming it.
void write_text(const std::filesystem::path& file, const std::string& text, unsigned mode);

// A PEM certificate or private key; FormatError naming the file.
Cert load_cert(const std::filesystem::path& file);
Key load_key(const std::filesystem::path& file);

// A certificate's subject as "CN=name,O=org" and a time as
// "YYYY-MM-DDThh:mm:ssZ" (UTC).
std::string subject_of(const X509* cert);
std::string iso_time(const ASN1_TIME* t);

}  // namespace telenano::net::ossl
