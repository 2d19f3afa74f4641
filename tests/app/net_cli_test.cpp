// `telenano slave`, `telenano master`, `telenano watch` and `telenano bench
// net` through the real executable: two (or more) processes on loopback DDS,
// each test on a domain and namespace of its own.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "samples.hpp"
#include "sanitized.hpp"

namespace {

using telenano::test::CliResult;
using telenano::test::finish_cli;
using telenano::test::run_cli;
using telenano::test::start_cli;
using telenano::test::temp_path;

const char* kSurface = "synthetic:tips,xres=128,yres=128";

// How far short of the station's pull-off a receiver's may fall when it
// missed the states just before it: the scripted retract (30 nm in 2 s)
// loads the 8 N/m lever at 0.12 nN per 1 ms state; 10 nN is 80 states.
constexpr double kMissedStates = 10e-9;  // [N]

// --domain D --namespace N, confined to the loopback whatever CYCLONEDDS_URI says.
std::vector<std::string> net_args(const std::string& name) {
  return {"--domain",    std::to_string(100 + ::getpid() % 120),
          "--namespace", "cli" + std::to_string(::getpid()) + "_" + name,
          "--interface", "127.0.0.1",
          "--peer",      "127.0.0.1"};
}

// Why a networked touch cannot be held to the in-process one's pull-off
// ("" when it can): during the session the station held its stage after a
// link loss and was then driven again, or the master lost the link, or its
// watchdog disengaged. Then the retract was not the scripted one at the
// station (a loaded machine delays the processes by tens of ms), and its
// pull-off lies anywhere short of it. A hold after the session's last
// command (the GUI's master announces its end only once the window closed)
// is no disturbance: no resume follows it.
std::string disturbance(const nlohmann::json& station, const nlohmann::json& master) {
  std::string why;
  const auto note = [&](const char* what, const nlohmann::json& v) {
    if (v.is_number_integer() && v.get<long long>() > 0)
      why += (why.empty() ? "" : ", ") + std::string(what) + " " + std::to_string(v.get<long long>());
  };
  note("station holds resumed after a link loss", station["resumes"]);
  note("master link losses", master["link"]["link_losses"]);
  note("master watchdog timeouts", master["slave_timeouts"]);
  return why;
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The stations run with --no-realtime: a SCHED_FIFO loop whose tick
// outlasts its period (AddressSanitizer on a loaded machine) would starve
// its own DDS threads. What is asserted is what happened, not how promptly.

TEST(NetCli, SlaveAndMasterOnLoopbackGiveThePullOffOfTheInProcessRunWhileAViewerWatches) {
  const auto ref_file = temp_path("ref.tnrec");
  const CliResult ref = run_cli(TELENANO_EXE, {"run", "--surface", kSurface, "--record", ref_file.string(), "--json"});
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  std::filesystem::remove(ref_file);
  const double ref_pull_off = nlohmann::json::parse(ref.out)["max_attractive_N"].get<double>();

  const auto net = net_args("touch");
  auto slave = std::async(std::launch::async, [&] {
    return run_cli(TELENANO_EXE, std::vector<std::string>{"slave", "--no-realtime", "--surface", kSurface, "--seconds",
                                                          "60", "--json", "--log-interval", "0"} +
                                     net);
  });
  auto viewer = std::async(std::launch::async, [&] {
    return run_cli(TELENANO_EXE,
                   std::vector<std::string>{"watch", "--seconds", "9", "--interval", "0", "--json"} + net);
  });
  const auto rec = temp_path("net.tnrec");
  const CliResult m =
      run_cli(TELENANO_EXE, std::vector<std::string>{"master", "--no-realtime", "--device", "scripted", "--record",
                                                     rec.string(), "--json", "--stop-slave"} +
                                net);
  const CliResult s = slave.get();
  const CliResult w = viewer.get();
  std::filesystem::remove(rec);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  ASSERT_EQ(s.exit_code, 0) << s.err;
  ASSERT_EQ(w.exit_code, 0) << w.err;

  const auto mj = nlohmann::json::parse(m.out);
  EXPECT_EQ(mj["ticks"].get<int>(), 4501);
  EXPECT_EQ(mj["samples"].get<int>(), 4501);
  if (telenano::test::kSanitized) GTEST_SKIP() << telenano::test::kSanitizedSkip;
  EXPECT_GT(mj["contact_ticks"].get<int>(), 0);
  // The paper's pull-off, about -80 nN, as `telenano run` gives it in one
  // process: at the station within the noise; at the master and the viewer
  // as far short of it as the states just before the pull-off they did not
  // receive (kMissedStates: 0.12 nN a state on the scripted retract).
  EXPECT_NEAR(ref_pull_off, -80e-9, 12e-9);
  const auto sj = nlohmann::json::parse(s.out);
  const std::string disturbed = disturbance(sj, mj);
  if (disturbed.empty())
    EXPECT_NEAR(mj["max_attractive_N"].get<double>(), ref_pull_off, kMissedStates);
  else
    std::cout << "[   NOTE   ] the pull-off is not held to the in-process run's: " << disturbed << '\n';
  EXPECT_EQ(mj["commands_rejected_by_slave"].get<int>(), 0);
  EXPECT_EQ(mj["slave_fault"], "none");
  for (const char* k : {"p50", "p99", "max"}) EXPECT_TRUE(mj["link"]["rtt_us"][k].is_number()) << k;
  for (const char* k : {"sent", "received", "lost", "late", "gaps", "link_losses", "closes", "reconnects"})
    EXPECT_TRUE(mj["link"][k].is_number_integer()) << k;

  EXPECT_EQ(sj["stopped_by"], "master");
  EXPECT_EQ(sj["commands"]["rejected"].get<int>(), 0);
  // Best-effort keep-last-1 commands: what was not read before the next one
  // came is replaced, so the station accepted some of those the master sent.
  EXPECT_GT(sj["commands"]["accepted"].get<int>(), 0);
  EXPECT_LE(sj["commands"]["accepted"].get<int>(), mj["link"]["sent"].get<int>());
  const double station_pull_off = sj["max_attractive_N"].get<double>();
  if (disturbed.empty())
    EXPECT_NEAR(station_pull_off, ref_pull_off, 3e-9);
  else  // what still holds: it touched, no harder than the contact's own pull-off
    EXPECT_GE(station_pull_off, ref_pull_off - 3e-9);
  EXPECT_LT(sj["max_attractive_N"].get<double>(), 0.0) << "the tip never touched";
  EXPECT_GE(mj["max_attractive_N"].get<double>(), station_pull_off);
  EXPECT_EQ(sj["rate_hz"].get<double>(), 1000.0);
  EXPECT_EQ(sj["substeps"].get<int>(), 100);

  // The viewer saw the touch without writing a thing (no command was
  // rejected above). Its streams are best-effort keep-last-1: a sample still
  // unread when the next arrives is replaced, by design, so how many it kept
  // depends on how late its receive thread ran on the loaded cores.
  const auto wj = nlohmann::json::parse(w.out);
  EXPECT_GT(wj["slave_states"].get<int>(), 0);
  EXPECT_GT(wj["tip_wrenches"].get<int>(), 0);
  EXPECT_GT(wj["master_states"].get<int>(), 0);
  EXPECT_EQ(wj["station"]["surface"], kSurface);
  EXPECT_EQ(wj["master"]["device"], "scripted");
  EXPECT_GE(wj["max_attractive_N"].get<double>(), station_pull_off);
  EXPECT_NEAR(wj["max_attractive_N"].get<double>(), station_pull_off, kMissedStates);
}

TEST(NetCli, BothStationsStopCleanlyOnSigtermAndSigint) {
  const auto net = net_args("signal");
  auto slave = start_cli(TELENANO_EXE, std::vector<std::string>{"slave", "--no-realtime", "--surface", kSurface,
                                                                "--json", "--log-interval", "0.05"} +
                                           net);
  // The virtual device without its GUI holds still: the run lasts until the signal.
  auto master = start_cli(TELENANO_EXE, std::vector<std::string>{"master", "--no-realtime", "--device", "virtual",
                                                                 "--seconds", "60", "--json", "--log-interval", "0"} +
                                            net);
  // Connected (it says so once the station answered), then a moment of the session.
  ASSERT_TRUE(telenano::test::wait_for_stderr(master, "master station on DDS", 60.0)) << master.err_seen;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(master.pid, SIGINT);
  const CliResult m = finish_cli(master);
  // The station turns the silence after the announced end into a release once
  // its link timeout (20 ms) has passed: it is stopped once its log (every
  // 50 ms) says it holds the stage again.
  telenano::test::drain_output(slave);
  EXPECT_TRUE(telenano::test::wait_for_stderr(slave, ", holding\n", 60.0, slave.err_seen.size())) << slave.err_seen;
  ::kill(slave.pid, SIGTERM);
  const CliResult s = finish_cli(slave);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto mj = nlohmann::json::parse(m.out);
  EXPECT_EQ(mj["stopped_by"], "signal");
  EXPECT_GT(mj["ticks"].get<int>(), 0);
  const auto sj = nlohmann::json::parse(s.out);
  EXPECT_EQ(sj["stopped_by"], "signal");
  EXPECT_GT(sj["commands"]["accepted"].get<int>(), 0);
  // The master announced its end: the station counts a release, not a link
  // loss. A loaded machine may stall the master past the link timeout during
  // the session; each such hold ended when its commands came back.
  EXPECT_EQ(sj["releases"].get<int>(), 1);
  EXPECT_EQ(sj["holds"].get<int>(), sj["resumes"].get<int>());
}

TEST(NetCli, TheSlaveReadsAnExperimentConfigAndItsFlagsOverrideIt) {
  const auto cfg = temp_path("station.toml");
  std::ofstream(cfg) << "[loop]\nrate_hz = 2000\nseed = 7\n[surface]\nclearance = 30e-9\n";
  CliResult r = run_cli(TELENANO_EXE, std::vector<std::string>{"slave", "--surface", kSurface, "--config", cfg.string(),
                                                               "--seconds", "0.3", "--json", "--log-interval", "0"} +
                                          net_args("config"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rate_hz"].get<double>(), 2000.0);
  EXPECT_EQ(j["substeps"].get<int>(), 50);  // 10 us substeps at 2 kHz
  EXPECT_EQ(j["stopped_by"], "seconds");
  r = run_cli(TELENANO_EXE, std::vector<std::string>{"slave", "--surface", kSurface, "--config", cfg.string(), "--rate",
                                                     "1000", "--seconds", "0.3", "--json", "--log-interval", "0"} +
                                net_args("config2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["rate_hz"].get<double>(), 1000.0);
  std::ofstream(cfg) << "[loop]\nrate = 2000\n";  // no such key
  r = run_cli(TELENANO_EXE,
              std::vector<std::string>{"slave", "--surface", kSurface, "--config", cfg.string()} + net_args("config3"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(cfg.string()), std::string::npos) << r.err;
  std::filesystem::remove(cfg);
}

TEST(NetCli, BenchNetPrintsTheNamedKeys) {
  const CliResult r =
      run_cli(TELENANO_EXE, std::vector<std::string>{"bench", "net", "--count", "500", "--json"} +
                                std::vector<std::string>{"--domain", std::to_string(100 + ::getpid() % 120),
                                                         "--namespace", "clibench" + std::to_string(::getpid())});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"p50", "p99", "max"}) EXPECT_TRUE(j["rtt_us"][k].is_number()) << k;
  EXPECT_LE(j["rtt_us"]["p50"].get<double>(), j["rtt_us"]["p99"].get<double>());
  EXPECT_TRUE(j["lost"].is_number_integer());
  EXPECT_TRUE(j["rate_hz"].is_number());
  EXPECT_EQ(j["count"].get<int>(), 500);
  EXPECT_EQ(j["sent"].get<int>() + j["superseded"].get<int>(), 500);
  EXPECT_TRUE(j["baseline_bare_echo"]["rtt_us"]["p50"].is_number());
  EXPECT_TRUE(j["station"]["accepted"].is_number_integer());
}

// `telenano master --gui` in a virtual X server (xvfb-run): skipped with the
// reason outside CI when it is missing, failed under CI. Under ASan the
// window's process runs without leak detection (glfwTerminate dlcloses the X
// libraries; see tests/app/gui_cli_test.cpp).
const char* const kXvfbRun = "/usr/bin/xvfb-run";

std::vector<std::string> in_window(const std::vector<std::string>& args) {
  const char* asan = std::getenv("ASAN_OPTIONS");
  std::vector<std::string> all{std::string("ASAN_OPTIONS=") + (asan != nullptr ? asan : "") + ":detect_leaks=0",
                               kXvfbRun,
                               "-a",
                               "-s",
                               "-screen 0 1400x900x24",
                               TELENANO_EXE};
  all.insert(all.end(), args.begin(), args.end());
  return all;
}

#define TELENANO_REQUIRE_XVFB()                                                                              \
  do {                                                                                                       \
    if (!std::filesystem::exists(kXvfbRun)) {                                                                \
      if (telenano::test::running_in_ci()) FAIL() << kXvfbRun << " not found (Debian packages xvfb, xauth)"; \
      GTEST_SKIP() << kXvfbRun << " not found (Debian packages xvfb, xauth)";                                \
    }                                                                                                        \
  } while (false)

// The station of the GUI's tests: the touch surface, 60 s at most, its JSON at the end.
std::future<CliResult> gui_test_slave(const std::vector<std::string>& net) {
  return std::async(std::launch::async, [net] {
    return run_cli(TELENANO_EXE, std::vector<std::string>{"slave", "--no-realtime", "--surface", kSurface, "--seconds",
                                                          "60", "--json", "--log-interval", "0"} +
                                     net);
  });
}

TEST(NetCli, TheMasterInTheGuiShowsTheStationsTouchAndGivesItsPullOff) {
  TELENANO_REQUIRE_XVFB();
  const auto net = net_args("gui");
  auto slave = gui_test_slave(net);
  const auto shot = temp_path("master-gui.png");
  const auto rec = temp_path("master-gui.tnrec");
  const CliResult m = run_cli(
      "/usr/bin/env",
      in_window(std::vector<std::string>{"master", "--no-realtime", "--gui", "--device", "scripted", "--json",
                                         "--stop-slave", "--record", rec.string(), "--screenshot", shot.string()} +
                net));
  std::filesystem::remove(rec);
  const CliResult s = slave.get();
  ASSERT_EQ(m.exit_code, 0) << m.err;
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto mj = nlohmann::json::parse(m.out);
  // The whole scripted touch ran, with the window open, to the paper's pull-off
  // (about -80 nN; the headless run above gives the in-process one within 3 nN).
  EXPECT_EQ(mj["ticks"].get<int>(), 4501);
  EXPECT_EQ(mj["stopped_by"], "end") << "the window closes when the session ends";
  if (telenano::test::kSanitized) GTEST_SKIP() << telenano::test::kSanitizedSkip;
  const auto sj = nlohmann::json::parse(s.out);
  const std::string disturbed = disturbance(sj, mj);
  if (disturbed.empty()) {
    EXPECT_NEAR(mj["max_attractive_N"].get<double>(), -80e-9, 12e-9);
    EXPECT_NEAR(sj["max_attractive_N"].get<double>(), -80e-9, 12e-9);
  } else {
    std::cout << "[   NOTE   ] the pull-off is not held to the paper's: " << disturbed << '\n';
    EXPECT_GE(sj["max_attractive_N"].get<double>(), -80e-9 - 12e-9);
  }
  EXPECT_LT(sj["max_attractive_N"].get<double>(), 0.0) << "the tip never touched";
  EXPECT_GE(mj["max_attractive_N"].get<double>(), sj["max_attractive_N"].get<double>());
  EXPECT_EQ(sj["commands"]["rejected"].get<int>(), 0);
  // The view followed it: frames drawn, and the dents the station reported
  // replayed on the displayed scan (how many frames a loaded machine draws
  // in the 4.5 s is not the test's business).
  EXPECT_GT(mj["gui"]["frames"].get<int>(), 0);
  EXPECT_GT(mj["gui"]["dents_shown"].get<int>(), 0);
  EXPECT_EQ(mj["gui"]["error"], "");
  EXPECT_GT(std::filesystem::file_size(shot), 10000u);
  std::filesystem::remove(shot);
  // With the window open it still logs the link every second (--log-interval 1).
  EXPECT_NE(m.err.find("master: link up"), std::string::npos) << m.err;
}

// `master --gui` with the rescan flags: the GUI polls the master's rescans
// (its thread is the session's control thread) and the station images the
// reference feature every 1.5 s of the master's loop time.
TEST(NetCli, TheMasterInTheGuiRescansTheReferenceOverDds) {
  TELENANO_REQUIRE_XVFB();
  const auto net = net_args("guirescan");
  auto slave = gui_test_slave(net);
  // 16 px at 32 lines/s: half a second a rescan, the window on the 10 um scan's middle.
  const CliResult m =
      run_cli("/usr/bin/env",
              in_window(std::vector<std::string>{"master", "--no-realtime", "--gui", "--device", "virtual", "--seconds",
                                                 "5", "--json", "--stop-slave", "--rescan-every", "1.5", "--rescan-at",
                                                 "5e-6,5e-6", "--rescan-px", "16", "--rescan-line-rate", "32"} +
                        net));
  const CliResult s = slave.get();
  ASSERT_EQ(m.exit_code, 0) << m.err;
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto mj = nlohmann::json::parse(m.out);
  EXPECT_EQ(mj["gui"]["error"], "");
  ASSERT_TRUE(mj["rescans"].is_array()) << m.out;
  ASSERT_GE(mj["rescans"].size(), 1u) << m.out;
  const auto& first = mj["rescans"][0];
  EXPECT_EQ(first["reason"], "reference");
  EXPECT_EQ(first["status"], "done");
  EXPECT_EQ(first["px"][0].get<int>(), 16);
  EXPECT_NEAR(first["window_m"][0].get<double>(), 5e-6 - 150e-9, 1e-12);
  EXPECT_NEAR(first["seconds"].get<double>(), 17.0 / 32.0, 1e-9);
  EXPECT_GT(first["held_s"].get<double>(), 0.0) << "the operator was held for it";
}

TEST(NetCli, AViewSurfaceThatIsNotTheStationsIsRefusedNamingBoth) {
  const auto net = net_args("viewsurface");
  auto slave = start_cli(
      TELENANO_EXE,
      std::vector<std::string>{"slave", "--no-realtime", "--surface", kSurface, "--json", "--log-interval", "0"} + net);
  // Checked before any window opens: no display needed.
  const CliResult m = run_cli(
      TELENANO_EXE,
      std::vector<std::string>{"master", "--no-realtime", "--gui", "--view-surface", "synthetic:tips,xres=64,yres=64"} +
          net);
  ::kill(slave.pid, SIGTERM);
  const CliResult s = finish_cli(slave);
  EXPECT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(m.exit_code, 0);
  EXPECT_NE(m.err.find("synthetic:tips,xres=64,yres=64"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find(kSurface), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("--view-surface"), std::string::npos) << m.err;
}

TEST(NetCli, TheSlaveLoadsObjectsFromItsFlagOrItsConfigAndRefusesBadOnesNamingTheFile) {
  const auto scene = temp_path("station-scene.toml");
  std::ofstream(scene) << "[[sphere]]\nx = 2.0e-6\ny = 2.0e-6\nradius = 25e-9\nmaterial = \"gold\"\n"
                          "[[rod]]\nx0 = 5e-6\ny0 = 5e-6\nx1 = 5.5e-6\ny1 = 5e-6\nradius = 1e-9\nmaterial = \"cnt\"\n";
  const auto cfg = temp_path("station-objects.toml");
  std::ofstream(cfg) << "[surface]\nobjects = \"" << scene.string() << "\"\n";
  for (const auto& how :
       {std::vector<std::string>{"--objects", scene.string()}, std::vector<std::string>{"--config", cfg.string()}}) {
    CliResult r = run_cli(TELENANO_EXE, std::vector<std::string>{"slave", "--no-realtime", "--surface", kSurface,
                                                                 "--seconds", "0.2", "--json", "--log-interval", "0"} +
                                            how + net_args("objects"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out).at("objects").get<int>(), 2) << how[0];
  }
  std::ofstream(scene) << "[[sphere]]\nx = 2.0e-6\ny = 2.0e-6\nradius = 25e-9\nmaterial = \"unobtainium\"\n";
  CliResult r =
      run_cli(TELENANO_EXE, std::vector<std::string>{"slave", "--surface", kSurface, "--objects", scene.string()} +
                                net_args("objects2"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(scene.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("material"), std::string::npos) << r.err;
  std::filesystem::remove(scene);
  std::filesystem::remove(cfg);
}

TEST(NetCli, BadOptionsAreRefusedNamingThem) {
  CliResult r = run_cli(TELENANO_EXE, {"slave"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--surface"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"slave", "--surface", kSurface, "--domain", "300"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("domain_id"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"slave", "--surface", "/nonexistent/scan.gwy"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scan.gwy"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"master", "--link-timeout", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("link_timeout"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"master", "--fade", "0.05"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fade"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"master", "--interface", "eth0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("interface"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"master", "--screenshot", "/tmp/x.png"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--gui"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"master", "--gui", "--view", "4d"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--view"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"watch", "--interval", "-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--interval"), std::string::npos) << r.err;
  // No slave station: the master says where it looked.
  const auto net = net_args("nobody");
  r = run_cli(TELENANO_EXE, std::vector<std::string>{"master", "--connect-timeout", "0.3"} + net);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(net[3]), std::string::npos) << r.err;
}

// Virtual fixtures on the master station: a height hold 10 nm above the
// station's scan keeps the scripted approach (20 nm above, 30 nm down) off
// the surface, so the station feels no contact and no pull-off; the master
// reports the fixture and the ticks it acted. A bad one is refused before
// anything connects, naming it.
TEST(NetCli, TheMastersHeightFixtureKeepsTheStationsTipOffTheSurface) {
  const auto net = net_args("fixture");
  const CliResult bad =
      run_cli(TELENANO_EXE, std::vector<std::string>{"master", "--no-realtime", "--device", "scripted", "--fixture",
                                                     "height=nan", "--connect-timeout", "0.5"} +
                                net);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("height = \"nan\""), std::string::npos) << bad.err;

  auto slave = std::async(std::launch::async, [&] {
    return run_cli(TELENANO_EXE, std::vector<std::string>{"slave", "--no-realtime", "--surface", kSurface, "--seconds",
                                                          "60", "--json", "--log-interval", "0"} +
                                     net);
  });
  const auto rec = temp_path("fixture.tnrec");
  const CliResult m = run_cli(
      TELENANO_EXE, std::vector<std::string>{"master", "--no-realtime", "--device", "scripted", "--fixture",
                                             "height=10e-9", "--record", rec.string(), "--json", "--stop-slave"} +
                        net);
  const CliResult s = slave.get();
  std::filesystem::remove(rec);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto mj = nlohmann::json::parse(m.out);
  ASSERT_EQ(mj["fixtures"]["set"].size(), 1u);
  EXPECT_EQ(mj["fixtures"]["set"][0].get<std::string>().rfind("height=1e-08", 0), 0u) << mj["fixtures"];
  EXPECT_GT(mj["fixtures"]["acting_ticks"]["height"].get<int>(), 0);
  EXPECT_EQ(mj["contact_ticks"].get<int>(), 0);
  // 10 nm above silicon the van der Waals tail pulls a fraction of a nN.
  const auto sj = nlohmann::json::parse(s.out);
  EXPECT_GT(sj["max_attractive_N"].get<double>(), -2e-9);
  EXPECT_EQ(sj["commands"]["rejected"].get<int>(), 0);
}

}  // namespace
