// Helpers of the net tests: a DDS domain and namespace of this test process
// alone (ctest may run several test processes at once), confined to the
// loopback interface, and a child process for the other station.
//
// A child is forked before this process creates any DDS entity (Cyclone's
// threads would not survive a fork) and leaves with _exit, never returning
// into GoogleTest.
#pragma once

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <algorithm>
#include <filesystem>

#include "telenano/net/domain.hpp"
#include "telenano/net/master_station.hpp"
#include "telenano/net/slave_station.hpp"
#include "telenano/runtime/recorder.hpp"
#include "telenano/runtime/recorder_reader.hpp"
#include "telenano/runtime/teleop_stack.hpp"
#include "temp_path.hpp"

namespace telenano::net::test {

// A domain id and namespace no other test process uses at the same time.
inline net::DomainParams test_domain(const std::string& name) {
  net::DomainParams p;
  p.domain_id = 100 + static_cast<std::uint32_t>(::getpid() % 120);
  p.ns = "test" + std::to_string(::getpid()) + "_" + name;
  p.interfaces = {"127.0.0.1"};  // whatever CYCLONEDDS_URI the environment holds
  p.peers = {"127.0.0.1"};
  return p;
}

// The slave station of the touch tests: the paper's instrument over a small
// Fig. 5 surface, 1 kHz, stopped by the master's request (or after `cap` s).
inline SlaveStationParams touch_station(double cap = 30.0) {
  SlaveStationParams p;
  p.stack.surface = "synthetic:tips,xres=128,yres=128";
  p.stack.session.duration = cap;
  // Fair scheduling: a SCHED_FIFO loop whose tick outlasts its period (an
  // AddressSanitizer build on a loaded machine) would starve the DDS threads
  // of its process and the other tests. What is asserted is what happened,
  // not how promptly.
  p.stack.session.realtime = false;
  return p;
}

inline constexpr const char* kTouchSurface = "synthetic:tips,xres=128,yres=128";

// How far the most attractive force a receiver saw may lie from the one the
// station sensed, when the receiver missed the states just before the
// pull-off (best-effort keep-last-1 streams, late receive threads on a loaded
// machine): the scripted retract (30 nm in 2 s) loads the 8 N/m lever at
// kz v = 0.12 nN per 1 ms state, so 10 nN is some 80 states missed in a row.
inline constexpr double kMissedStatesForce = 10e-9;  // [N]

// The figures of one z touch (approach-retract over the highest apex).
struct Touch {
  double pull_off = 0.0;       // most attractive sensed Fz [N]
  double max_repulsive = 0.0;  // most repulsive sensed Fz [N]
  std::size_t contact_ticks = 0;
  std::size_t ticks = 0;
};

inline Touch touch_of(const runtime::Recording& rec) {
  Touch t;
  for (const auto& s : rec.samples) {
    t.pull_off = std::min(t.pull_off, s.f_T_S[2]);
    t.max_repulsive = std::max(t.max_repulsive, s.f_T_S[2]);
    t.contact_ticks += s.contact;
  }
  t.ticks = rec.samples.size();
  return t;
}

// The same touch in one process (telenano run's pipeline), ticked by hand:
// the simulated time is the real-time loop's, so the figures are its own.
inline Touch in_process_touch() {
  runtime::StackConfig c;
  c.surface = kTouchSurface;
  runtime::TeleopStack stack(c);
  Touch t;
  for (int i = 0; i < 4501; ++i) {
    stack.session().tick();
    const slave::SlaveReading& r = stack.afm().reading();
    t.pull_off = std::min(t.pull_off, r.f_T_S.z());
    t.max_repulsive = std::max(t.max_repulsive, r.f_T_S.z());
    t.contact_ticks += r.in_contact;
    ++t.ticks;
  }
  return t;
}

// The master of the touch tests: the scripted approach-retract of `telenano run`.
inline MasterStationParams touch_master() {
  MasterStationParams p;
  p.stack.device = "scripted";
  p.stack.session.realtime = false;  // as the station's
  p.stack.session.stop_when_device_finishes = true;
  p.stack.session.duration = 20.0;
  p.connect_timeout = 20.0;
  return p;
}

using telenano::test::temp_path;

// Runs a master station to its end with its session recorded; returns the recording.
inline runtime::Recording run_recorded(MasterStation& m, const std::filesystem::path& file) {
  runtime::Recorder rec(file, runtime::RecorderParams{});
  rec.start();
  m.session().attach_recorder(rec);
  m.start();
  m.wait();
  m.session().detach_recorder();
  rec.stop();
  runtime::Recording r = runtime::read_recording(file);
  std::filesystem::remove(file);
  return r;
}

// Runs `body` in a forked child; the destructor kills it if it still runs.
class Child {
 public:
  explicit Child(const std::function<int()>& body) {
    pid_ = ::fork();
    if (pid_ == 0) {
      (void)prctl(PR_SET_PDEATHSIG, SIGKILL);
      int rc = 99;
      try {
        rc = body();
      } catch (...) {
        rc = 98;
      }
      ::_exit(rc);
    }
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  // The child's exit code (-signal when it was killed); waits at most `seconds`.
  int wait(double seconds = 30.0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (std::chrono::steady_clock::now() < until) {
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1000;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

// A station in a child process, on `domain`, until a master asks it to stop.
// Exit code 0 when it stopped on that request. Its statistics at the end go
// to `out` when given (plain data, e.g. in memory shared with the test).
inline int run_station(const DomainParams& domain, const SlaveStationParams& params,
                       SlaveStationStats* out = nullptr) {
  Domain d(domain);
  SlaveStation station(d, params);
  station.start();
  station.wait();
  const SlaveStationStats s = station.stats();
  if (out != nullptr) *out = s;
  // On stderr, for the test log: what the station saw.
  std::fprintf(stderr,
               "station: %llu ticks, %llu missed, commands %llu accepted, %llu malformed, %llu non-finite, "
               "%llu out of range, %llu foreign, %llu stale, %llu rate-limited; holds %llu, resumes %llu, "
               "releases %llu; link lost %llu, losses %llu\n",
               static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.missed),
               static_cast<unsigned long long>(s.commands.accepted), static_cast<unsigned long long>(s.commands.malformed),
               static_cast<unsigned long long>(s.commands.non_finite),
               static_cast<unsigned long long>(s.commands.out_of_range),
               static_cast<unsigned long long>(s.commands.foreign), static_cast<unsigned long long>(s.commands.stale),
               static_cast<unsigned long long>(s.commands.rate_limited), static_cast<unsigned long long>(s.holds),
               static_cast<unsigned long long>(s.resumes), static_cast<unsigned long long>(s.releases),
               static_cast<unsigned long long>(s.link.lost), static_cast<unsigned long long>(s.link.link_losses));
  return s.stop_requested ? 0 : 3;
}

// Polls `done` every millisecond until it holds (true) or `seconds` pass
// (false). The limit only stops a hang, not a loaded machine.
template <class F>
bool eventually(F done, double seconds = 60.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// The longest run of ticks [first, last] of a recording where the controller
// found the slave stale past its timeout; {0, 0} and false when there is none.
inline bool longest_timeout_run(const std::vector<runtime::LoopSample>& s, std::size_t& first, std::size_t& last) {
  bool found = false;
  first = last = 0;
  for (std::size_t i = 0; i < s.size();) {
    if ((s[i].flags & control::flags::kSlaveTimeout) == 0) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < s.size() && (s[j + 1].flags & control::flags::kSlaveTimeout) != 0) ++j;
    if (!found || j - i > last - first) {
      first = i;
      last = j;
      found = true;
    }
    i = j + 1;
  }
  return found;
}

// The last fresh sample at or before `k`: every fresh reading differs (noise), a stale one repeats.
inline std::size_t last_fresh(const std::vector<runtime::LoopSample>& s, std::size_t k) {
  while (k > 0 && s[k].f_T_S == s[k - 1].f_T_S) --k;
  return k;
}

}  // namespace telenano::net::test
