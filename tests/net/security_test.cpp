#include "telenano/net/security.hpp"

#include <sys/mman.h>
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <thread>

#include <dds/dds.h>
#include <gtest/gtest.h>

#include "net_fixture.hpp"
#include "sanitized.hpp"
#include "security_fixture.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/text_file.hpp"
#include "telenano/net/channels.hpp"
#include "telenano/net/keystore.hpp"
#include "telenano/net/remote_slave.hpp"
#include "telenano/net/watcher.hpp"

namespace telenano::net {
namespace {

namespace fs = std::filesystem;

// The message of what `f` throws ("" when it throws nothing).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A copy of one of the lab's enclaves to spoil.
fs::path copy_enclave(const std::string& enclave, const std::string& as) {
  const fs::path to = test::temp_path(as);
  fs::remove_all(to);
  fs::copy(test::test_keys().lab / "enclaves" / enclave, to, fs::copy_options::recursive);
  return to;
}

std::string sec_read(const fs::path& p) { return read_text_file(p); }

void sec_write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return st.st_mode & 07777;
}

TEST(Security, TheKeystoreHoldsACaAndEnclavesOfEachRoleWithPrivateKeysForTheirOwnerOnly) {
  const test::TestKeys& k = test::test_keys();
  EXPECT_EQ(mode_of(k.lab / "private" / "ca.key.pem"), 0600u);
  EXPECT_EQ(mode_of(k.lab / "private"), 0700u);
  const std::vector<EnclaveInfo> list = list_enclaves(k.lab);
  ASSERT_EQ(list.size(), 4u);  // by name
  EXPECT_EQ(list[0].name, "expired");
  EXPECT_FALSE(list[0].usable);
  EXPECT_NE(list[0].problem.find("expired"), std::string::npos) << list[0].problem;
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_TRUE(list[i].usable) << list[i].name << ": " << list[i].problem;
    EXPECT_EQ(list[i].role, list[i].name);
    EXPECT_EQ(list[i].subject, "CN=" + list[i].name);
    EXPECT_EQ(mode_of(k.lab / "enclaves" / list[i].name / "key.pem"), 0600u);
  }
  // What each role may do, in its signed permissions.
  const std::string watch = sec_read(k.lab / "enclaves" / "watch" / "permissions.xml");
  EXPECT_EQ(watch.find("<publish>"), std::string::npos) << "a watcher publishes nothing";
  EXPECT_NE(watch.find("rt/*/master/*"), std::string::npos);
  const std::string master = sec_read(k.lab / "enclaves" / "master" / "permissions.xml");
  EXPECT_NE(master.find("<publish><topics><topic>rt/*/master/*</topic>"), std::string::npos);
  // A second CA in the same keystore is refused.
  EXPECT_NE(error_of([&] { create_keystore(k.lab); }).find("already has a CA"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_role("admin"); }).find("role"), std::string::npos);
}

TEST(Security, AWellFormedDocumentPassesTheXmlCheckAndAMalformedOneIsNamedByLine) {
  std::string why;
  EXPECT_TRUE(xml_well_formed(governance_xml(), why)) << why;
  EXPECT_TRUE(xml_well_formed(permissions_xml(Role::kWatch, "CN=w", valid_for_days(1.0)), why)) << why;
  EXPECT_FALSE(xml_well_formed("<dds>\n<a>\n</b></dds>", why));
  EXPECT_EQ(why.rfind("line 3: ", 0), 0u) << why;
  EXPECT_NE(why.find("mismatch"), std::string::npos) << why;
  EXPECT_FALSE(xml_well_formed("<dds><a x=1/></dds>", why));
  EXPECT_NE(why.find("AttValue"), std::string::npos) << why;  // libxml2: "AttValue: \" or ' expected"
  EXPECT_FALSE(xml_well_formed("<dds>&nbsp;</dds>", why));
  EXPECT_NE(why.find("nbsp"), std::string::npos) << why;
  EXPECT_FALSE(xml_well_formed("<dds><permissions>", why));
  EXPECT_NE(why.find("end"), std::string::npos) << why;
  EXPECT_FALSE(xml_well_formed("", why));
  // An external entity is neither fetched nor substituted.
  const std::string xxe =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE d [<!ENTITY e SYSTEM \"file:///etc/passwd\">]>\n"
      "<dds><permissions><grant name=\"telenano_master\"><subject_name>&e;</subject_name>"
      "</grant></permissions></dds>";
  EXPECT_EQ(permissions_role(xxe), "master");
  EXPECT_EQ(permissions_subject(xxe).find("root"), std::string::npos);
  EXPECT_EQ(permissions_subject(permissions_xml(Role::kWatch, "CN=w", valid_for_days(1.0))), "CN=w");
  EXPECT_EQ(permissions_role("<dds"), "");
  // One read gives the verdict, the role and the subject together.
  const PermissionsDocument d = read_permissions(permissions_xml(Role::kSlave, "CN=s", valid_for_days(1.0)));
  EXPECT_TRUE(d.well_formed) << d.why;
  EXPECT_EQ(d.role, "slave");
  EXPECT_EQ(d.subject, "CN=s");
  const PermissionsDocument bad = read_permissions("<dds>\n<grant name=\"telenano_master\">\n</b></dds>");
  EXPECT_FALSE(bad.well_formed);
  EXPECT_EQ(bad.why.rfind("line 3: ", 0), 0u) << bad.why;
  EXPECT_EQ(bad.role, "");
  EXPECT_EQ(bad.subject, "");
}

TEST(Security, ABadEnclaveIsRefusedNamingItsFileBeforeAnyParticipantExists) {
  const DomainParams base = test::test_domain("badkeys");
  const auto refused = [&](const fs::path& enclave) {
    DomainParams p = base;
    p.security_dir = enclave.string();
    const std::string e = error_of([&] { Domain d(p); });
    // Nothing was made, so nothing was sent.
    EXPECT_EQ(dds_lookup_participant(p.domain_id, nullptr, 0), 0) << e;
    return e;
  };
  const auto expect_has = [](const std::string& e, const std::string& file, const char* reason) {
    EXPECT_NE(e.find(file), std::string::npos) << e;
    EXPECT_NE(e.find(reason), std::string::npos) << e;
  };

  fs::path d = copy_enclave("master", "missing");
  fs::remove(d / "key.pem");
  expect_has(refused(d), (d / "key.pem").string(), "missing");

  d = copy_enclave("master", "mode");
  fs::permissions(d / "key.pem", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  expect_has(refused(d), (d / "key.pem").string(), "mode 0444");

  d = copy_enclave("master", "malformed");
  sec_write(d / "permissions.p7s", sign_document(test::test_keys().lab, "<dds>\n<permissions>\n</dds>\n"));
  expect_has(refused(d), (d / "permissions.p7s").string(), "malformed: line 3: Opening and ending tag mismatch");

  d = copy_enclave("master", "tampered");
  std::string text = sec_read(d / "permissions.p7s");
  const std::size_t at = text.find("rt/*/master/*");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "rt/*/*/******");  // a master granting itself everything
  sec_write(d / "permissions.p7s", text);
  expect_has(refused(d), (d / "permissions.p7s").string(), "does not verify");

  d = copy_enclave("master", "garbled");
  sec_write(d / "governance.p7s", "<dds></dds>\n");
  expect_has(refused(d), (d / "governance.p7s").string(), "not an S/MIME signed document");

  // Another CA's identity beside this CA: not issued by it.
  d = copy_enclave("master", "foreignid");
  fs::copy_file(test::test_keys().foreign / "enclaves" / "master" / "cert.pem", d / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(test::test_keys().foreign / "enclaves" / "master" / "key.pem", d / "key.pem",
                fs::copy_options::overwrite_existing);
  expect_has(refused(d), (d / "cert.pem").string(), "not issued by");

  // Another enclave's permissions: they grant someone else.
  d = copy_enclave("master", "otherperms");
  fs::copy_file(test::test_keys().lab / "enclaves" / "watch" / "permissions.p7s", d / "permissions.p7s",
                fs::copy_options::overwrite_existing);
  expect_has(refused(d), (d / "permissions.p7s").string(), "not this identity");

  expect_has(refused(test::test_keys().lab / "enclaves" / "expired"),
             (test::test_keys().lab / "enclaves" / "expired" / "cert.pem").string(), "expired on");
  DomainParams p = base;
  p.security_dir = test::test_keys().lab.string();
  p.enclave = "nobody";
  EXPECT_NE(error_of([&] { Domain dd(p); }).find("no such enclave"), std::string::npos);
  p.enclave = "../master";
  EXPECT_NE(error_of([&] { Domain dd(p); }).find("enclave"), std::string::npos);
  for (const char* c : {"missing", "mode", "malformed", "tampered", "garbled", "foreignid", "otherperms"})
    fs::remove_all(test::temp_path(c));
}

TEST(Security, AStationOnANetworkWithoutSecurityIsWarnedAbout) {
  DomainParams p = test::test_domain("warn");
  EXPECT_EQ(insecure_network_warning(p), "");
  p.interfaces = {"192.0.2.7"};
  EXPECT_NE(insecure_network_warning(p).find("without --security"), std::string::npos);
  p.security_dir = test::test_keys().lab.string();
  EXPECT_EQ(insecure_network_warning(p), "");
}

TEST(Security, ASecureMasterAndStationCompleteTheTouchWithTheInProcessPullOff) {
  const test::TestKeys& k = test::test_keys();
  const DomainParams sp = test::secure_domain("securetouch", k.lab, "slave");
  test::Child station([&] { return test::run_station(sp, test::touch_station()); });
  const test::Touch reference = test::in_process_touch();

  Domain domain(test::secure_domain("securetouch", k.lab, "master"));
  ASSERT_TRUE(domain.secure());
  EXPECT_EQ(domain.enclave().subject, "CN=master");
  MasterStation master(domain, test::touch_master());
  const runtime::Recording rec = test::run_recorded(master, test::temp_path("securetouch.tnrec"));
  master.remote().request_stop();
  EXPECT_EQ(station.wait(), 0) << "the station ends on the master's request";

  const test::Touch net = test::touch_of(rec);
  EXPECT_EQ(net.ticks, 4501u);
  EXPECT_GT(master.remote().link().snapshot().received, 0u) << "states came back";
  if (telenano::test::kSanitized) GTEST_SKIP() << telenano::test::kSanitizedSkip;
  EXPECT_GT(net.contact_ticks, 0u) << "the tip touched";
  EXPECT_EQ(rec.samples.back().contact, 0u) << "and came off again";
  EXPECT_NEAR(net.pull_off, reference.pull_off, test::kMissedStatesForce);
  EXPECT_NEAR(net.max_repulsive, reference.max_repulsive, 0.1 * reference.max_repulsive);
  EXPECT_EQ(master.remote().last_state().commands_rejected, 0u);
}

}  // namespace
}  // namespace telenano::net
