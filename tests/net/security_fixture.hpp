// The keys of the security tests, made once per test process (EC P-256
// keys take milliseconds): the lab's keystore with a master, a slave, a
// watcher and a master whose certificate expired yesterday, and a foreign
// keystore (another CA) with a master of its own.
#pragma once

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>

#include "net_fixture.hpp"
#include "telenano/net/domain.hpp"
#include "telenano/net/keystore.hpp"

namespace telenano::net::test {

struct TestKeys {
  std::filesystem::path lab;
  std::filesystem::path foreign;
};

inline const TestKeys& test_keys() {
  static const TestKeys keys = [] {
    TestKeys k{temp_path("lab_keys"), temp_path("foreign_keys")};
    // Removed when the test process ends (its forked children leave with _exit).
    std::atexit([] {
      std::filesystem::remove_all(temp_path("lab_keys"));
      std::filesystem::remove_all(temp_path("foreign_keys"));
    });
    for (const auto& dir : {k.lab, k.foreign}) {
      std::filesystem::remove_all(dir);
      create_keystore(dir);
    }
    for (const Role r : {Role::kMaster, Role::kSlave, Role::kWatch})
      add_enclave(k.lab, {r, to_string(r), valid_for_days(1.0), valid_for_days(1.0)});
    add_enclave(k.foreign, {Role::kMaster, "master", valid_for_days(1.0), valid_for_days(1.0)});
    // Expired yesterday; its permissions still valid, so the certificate is what is refused.
    const auto now = static_cast<std::int64_t>(std::time(nullptr));
    add_enclave(k.lab, {Role::kMaster, "expired", {now - 10 * 86400, now - 86400}, valid_for_days(1.0)});
    return k;
  }();
  return keys;
}

// test_domain(name) with DDS Security from `keystore`'s enclave `enclave`.
inline DomainParams secure_domain(const std::string& name, const std::filesystem::path& keystore,
                                  const std::string& enclave) {
  DomainParams p = test_domain(name);
  p.security_dir = keystore.string();
  p.enclave = enclave;
  return p;
}

}  // namespace telenano::net::test
