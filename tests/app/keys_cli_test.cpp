// `telenano keys` through the real executable, and the stations' --security
// and [security] dir: the keystore made in three commands, each enclave
// listed as usable, and a bad keystore refused naming its file before the
// station joins anything.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

using telenano::test::CliResult;
using telenano::test::run_cli;
using telenano::test::temp_path;

std::vector<std::string> keys_net(const std::string& name) {
  return {"--domain",    std::to_string(100 + ::getpid() % 120),
          "--namespace", "keys" + std::to_string(::getpid()) + "_" + name,
          "--interface", "127.0.0.1",
          "--peer",      "127.0.0.1"};
}

std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(KeysCli, ThreeCommandsMakeAKeystoreWhoseEnclavesAreListedUsableAndABadOneIsRefusedNamingItsFile) {
  const auto dir = temp_path("cli_keys");
  std::filesystem::remove_all(dir);
  CliResult r = run_cli(TELENANO_EXE, {"keys", "create-ca", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli(TELENANO_EXE, {"keys", "add", dir.string(), "--role", "slave", "--name", "slave"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli(TELENANO_EXE, {"keys", "add", dir.string(), "--role", "master", "--name", "master"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("CN=master"), std::string::npos) << r.out;
  r = run_cli(TELENANO_EXE, {"keys", "create-ca", dir.string()});
  EXPECT_EQ(r.exit_code, 2) << "a second CA over the first";

  r = run_cli(TELENANO_EXE, {"keys", "list", dir.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["name"], "master");
  EXPECT_EQ(j[0]["role"], "master");
  EXPECT_EQ(j[1]["role"], "slave");
  for (const auto& e : j) EXPECT_TRUE(e["usable"].get<bool>()) << e.dump();
  struct stat st {};
  ASSERT_EQ(::stat((dir / "enclaves" / "master" / "key.pem").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);

  // A station says it is secure, and as whom.
  r = run_cli(TELENANO_EXE, cat({"slave", "--surface", "synthetic:tips,xres=64,yres=64", "--no-realtime", "--seconds",
                                 "0.2", "--log-interval", "0", "--security", dir.string()},
                                keys_net("secure")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("DDS Security on"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("CN=slave"), std::string::npos) << r.err;

  // A readable key: refused, naming it, before the station is made.
  const auto key = dir / "enclaves" / "slave" / "key.pem";
  ::chmod(key.c_str(), 0644);
  r = run_cli(TELENANO_EXE, cat({"slave", "--surface", "synthetic:tips,xres=64,yres=64", "--no-realtime", "--seconds",
                                 "0.2", "--security", dir.string()},
                                keys_net("badkey")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(key.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mode 0644"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("slave station on DDS"), std::string::npos) << "the station started: " << r.err;
  r = run_cli(TELENANO_EXE, {"keys", "list", dir.string()});
  EXPECT_NE(r.out.find("NOT USABLE"), std::string::npos) << r.out;

  // [security] dir of the station's configuration, a missing enclave named.
  const auto cfg = temp_path("secure_station.toml");
  std::ofstream(cfg) << "[security]\ndir = \"" << dir.string() << "\"\nenclave = \"nobody\"\n";
  r = run_cli(TELENANO_EXE, cat({"slave", "--surface", "synthetic:tips,xres=64,yres=64", "--no-realtime", "--seconds",
                                 "0.2", "--config", cfg.string()},
                                keys_net("config")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "enclaves" / "nobody").string()), std::string::npos) << r.err;
  std::filesystem::remove(cfg);
  std::filesystem::remove_all(dir);
}

TEST(KeysCli, AStationOnTheLoopbackWithoutSecurityIsNotWarnedAndABadRoleIsRefused) {
  // The warning is for interfaces off the loopback (net::insecure_network_warning,
  // tested in the net suite): a station here must not cry wolf.
  CliResult r = run_cli(TELENANO_EXE, cat({"slave", "--surface", "synthetic:tips,xres=64,yres=64", "--no-realtime",
                                           "--seconds", "0.2", "--log-interval", "0"},
                                          keys_net("nowarn")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("without --security"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"keys", "add", temp_path("no_keystore").string(), "--role", "admin"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("role"), std::string::npos) << r.err;
}

// The station's own account of the masters it refuses: one line each on its
// stderr, and the counts by reason in its --json link statistics.
TEST(KeysCli, ASecureStationLogsTheMastersItRefusesAndCountsThemInItsLinkStatistics) {
  const auto lab = temp_path("cli_lab_keys");
  const auto foreign = temp_path("cli_foreign_keys");
  for (const auto& dir : {lab, foreign}) {
    std::filesystem::remove_all(dir);
    ASSERT_EQ(run_cli(TELENANO_EXE, {"keys", "create-ca", dir.string()}).exit_code, 0);
  }
  ASSERT_EQ(run_cli(TELENANO_EXE, {"keys", "add", lab.string(), "--role", "slave", "--name", "slave"}).exit_code, 0);
  ASSERT_EQ(run_cli(TELENANO_EXE, {"keys", "add", foreign.string(), "--role", "master", "--name", "master"}).exit_code,
            0);
  const auto net = keys_net("refusals");
  telenano::test::CliProcess slave = telenano::test::start_cli(
      TELENANO_EXE, cat({"slave", "--surface", "synthetic:tips,xres=64,yres=64", "--no-realtime", "--seconds", "120",
                         "--json", "--log-interval", "0", "--security", lab.string()},
                        net));
  ASSERT_TRUE(telenano::test::wait_for_stderr(slave, "slave station on DDS domain", 60.0)) << slave.err_seen;
  const std::vector<std::string> master = {"master", "--no-realtime", "--device", "scripted", "--connect-timeout", "6"};
  auto keyless = std::async(std::launch::async, [&] { return run_cli(TELENANO_EXE, cat(master, net)); });
  const CliResult f = run_cli(TELENANO_EXE, cat(cat(master, {"--security", foreign.string()}), net));
  const CliResult k = keyless.get();
  // The foreign master's handshake never completed: refused once it left (or 3 s on).
  EXPECT_TRUE(telenano::test::wait_for_stderr(slave, "authentication failed", 60.0)) << slave.err_seen;
  ::kill(slave.pid, SIGTERM);
  const CliResult s = telenano::test::finish_cli(slave);
  std::filesystem::remove_all(lab);
  std::filesystem::remove_all(foreign);
  EXPECT_NE(k.exit_code, 0) << "a master without keys found the station";
  EXPECT_NE(f.exit_code, 0) << "another CA's master found the station";
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.err.find("refused participant"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("no DDS Security identity"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("authentication failed"), std::string::npos) << s.err;
  const auto j = nlohmann::json::parse(s.out);
  // At least: another test process may share the domain id (not the namespace).
  EXPECT_GE(j["link"]["refused_participants"].get<int>(), 2) << j["link"].dump();
  EXPECT_GE(j["link"]["refused"]["unauthenticated"].get<int>(), 1);
  EXPECT_GE(j["link"]["refused"]["authentication"].get<int>(), 1);
  EXPECT_TRUE(j["link"]["admitted_participants"].is_number_integer());
  // And the stage stayed held: nothing of theirs reached the station's validator.
  EXPECT_EQ(j["commands"]["accepted"].get<int>(), 0);
  EXPECT_EQ(j["commands"]["rejected"].get<int>(), 0);
  EXPECT_EQ(j["link"]["received"].get<int>(), 0);
  EXPECT_TRUE(j["holding"].get<bool>());
}

}  // namespace
