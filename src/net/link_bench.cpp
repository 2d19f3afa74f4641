#include "telenano/net/link_bench.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <type_traits>

#include "telenano/core/error.hpp"
#include "telenano/core/realtime.hpp"
#include "telenano/net/channels.hpp"
#include "telenano/net/master_station.hpp"
#include "telenano/net/slave_station.hpp"

namespace telenano::net {

namespace {

// What the child writes to the pipe once its station stopped: plain bytes
// (the child is a fork of this very program, so the layout is the same).
struct ChildReport {
  bool ok = false;
  LinkBenchStation station;
  char error[512] = {};
};
static_assert(std::is_trivially_copyable_v<ChildReport>);

bool wait_matched(const std::function<bool()>& matched, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (matched()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// The station's side: its own enclave of the same keystore.
DomainParams station_domain(const LinkBenchParams& p) {
  DomainParams sp = p.domain;
  if (!sp.security_dir.empty()) sp.enclave = p.station_enclave;
  return sp;
}

DomainParams baseline_domain(DomainParams bp) {
  bp.ns += "_baseline";
  return bp;
}

// --- the child: a bare echo, then the slave station --------------------------

void child_echo(const DomainParams& dp) {
  Domain domain(dp);
  Writer<StateMessage> out(domain);
  Reader<RequestMessage> stop(domain);
  std::atomic<Reader<CommandMessage>*> listening{nullptr};
  std::uint64_t seq = 0;
  auto in = std::make_unique<Reader<CommandMessage>>(domain, [&] {
    Reader<CommandMessage>* const r = listening.load(std::memory_order_acquire);
    CommandMessage c;
    while (r != nullptr && r->take(c)) {
      const std::int64_t received = monotonic_ns();
      StateMessage s;
      s.link.session = 1;
      s.link.seq = ++seq;
      s.link.echo_seq = c.link.seq;
      s.link.echo_sent_ns = c.link.sent_ns;
      s.link.sent_ns = monotonic_ns();
      s.link.echo_dwell_ns = s.link.sent_ns - received;
      (void)out.write(s);
    }
  });
  listening.store(in.get(), std::memory_order_release);
  RequestMessage r;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!stop.take(r) && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  listening.store(nullptr, std::memory_order_release);
  in.reset();
}

[[noreturn]] void run_child(const LinkBenchParams& p, int report_fd) {
  (void)prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the bench
  ChildReport report;
  try {
    if (p.baseline) child_echo(baseline_domain(station_domain(p)));
    SlaveStationParams sp;
    sp.stack.surface = "synthetic:tips,xres=128,yres=128";
    sp.stack.session.rate_hz = p.rate_hz;
    sp.stack.session.realtime = p.realtime;
    sp.stack.session.duration = static_cast<double>(p.count) / p.rate_hz + 60.0;  // a cap: the master stops it
    sp.link = p.link;
    Domain domain(station_domain(p));
    SlaveStation station(domain, sp);
    station.start();
    station.wait();
    const SlaveStationStats s = station.stats();
    LinkBenchStation& r = report.station;
    r.rtt_p50 = s.link.rtt_p50;
    r.rtt_p99 = s.link.rtt_p99;
    r.rtt_max = s.link.rtt_max;
    r.received = s.link.received;
    r.lost = s.link.lost;
    r.accepted = s.commands.accepted;
    r.rejected = s.commands.rejected();
    r.realtime = station.realtime_granted();
    r.missed = s.missed;
    r.tick = station.loop_stats()[runtime::LoopComponent::kTick].summary();
    report.ok = true;
  } catch (const std::exception& e) {
    std::strncpy(report.error, e.what(), sizeof(report.error) - 1);
  }
  const int rc = write(report_fd, &report, sizeof(report)) == static_cast<ssize_t>(sizeof(report)) ? 0 : 3;
  close(report_fd);
  _exit(report.ok ? rc : 2);
}

// --- the parent --------------------------------------------------------------

void run_baseline(const LinkBenchParams& p, LinkBenchResult& result) {
  Domain domain(baseline_domain(p.domain));
  Writer<CommandMessage> out(domain);
  Writer<RequestMessage> stop(domain);
  runtime::DurationHistogram rtt;
  std::atomic<std::uint64_t> echoed{0};
  std::atomic<Reader<StateMessage>*> listening{nullptr};
  auto in = std::make_unique<Reader<StateMessage>>(domain, [&] {
    Reader<StateMessage>* const r = listening.load(std::memory_order_acquire);
    StateMessage s;
    while (r != nullptr && r->take(s)) {
      rtt.record(monotonic_ns() - s.link.echo_sent_ns - s.link.echo_dwell_ns);
      echoed.fetch_add(1, std::memory_order_relaxed);
    }
  });
  listening.store(in.get(), std::memory_order_release);
  if (!wait_matched([&] { return out.matched() > 0 && in->matched() > 0 && stop.matched() > 0; }, 20.0))
    throw Error("bench net: the baseline echo process did not appear on DDS within 20 s");
  const auto period = std::chrono::nanoseconds(std::llround(1e9 / p.rate_hz));
  auto deadline = Clock::now() + period;
  CommandMessage c;
  c.header = make_header(kSampleFrame);
  c.link.session = 1;
  for (std::uint64_t i = 1; i <= p.count; ++i) {
    sleep_until_then_spin(deadline, std::chrono::microseconds(50));
    deadline += period;
    c.link.seq = i;
    c.link.sent_ns = monotonic_ns();
    (void)out.write(c);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last echoes
  const std::uint64_t got = echoed.load();
  RequestMessage r;
  r.code = RequestCode::kStop;
  (void)stop.write(r);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  listening.store(nullptr, std::memory_order_release);
  in.reset();
  result.baseline_rtt = rtt.summary();
  result.baseline_lost = p.count - std::min(p.count, got);
}

// Kills and reaps the child, and closes the pipe, however the bench ends.
struct Child {
  pid_t pid;
  int fd;
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
    close(fd);
  }
};

// The child's report, waited for up to 10 s once its station was asked to stop.
bool read_report(int fd, ChildReport& report) {
  std::size_t got = 0;
  auto* bytes = reinterpret_cast<unsigned char*>(&report);
  for (int waited = 0; waited < 10000 && got < sizeof(report); waited += 50) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) > 0) {
      const ssize_t n = read(fd, bytes + got, sizeof(report) - got);
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
  }
  return got == sizeof(report);
}

}  // namespace

void validate(const LinkBenchParams& p) {
  if (p.count < 100 || p.count > 10000000)
    throw InvalidParameter("count", static_cast<double>(p.count), "must be in [100, 1e7]");
  if (!(std::isfinite(p.rate_hz) && p.rate_hz >= 100.0 && p.rate_hz <= 20000.0))
    throw InvalidParameter("rate_hz", p.rate_hz, "must be in [100, 20000] Hz");
  validate(p.domain);
}

LinkBenchResult run_link_bench(const LinkBenchParams& p) {
  validate(p);
  int fds[2];
  if (pipe(fds) != 0) throw Error("bench net: pipe failed");
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw Error("bench net: fork failed");
  if (pid == 0) {
    close(fds[0]);
    run_child(p, fds[1]);
  }
  close(fds[1]);
  Child child{pid, fds[0]};

  LinkBenchResult result;
  if (p.baseline) run_baseline(p, result);

  MasterStationParams mp;
  const double seconds = static_cast<double>(p.count) / p.rate_hz;
  mp.stack.device = "scripted";
  runtime::approach_retract_for(mp.stack, seconds);
  mp.stack.session.rate_hz = p.rate_hz;
  mp.stack.session.realtime = p.realtime;
  mp.remote.link = p.link;
  mp.remote.priority = p.network_priority;
  mp.connect_timeout = 30.0;
  mp.publish_state = false;
  Domain domain(p.domain);
  MasterStation station(domain, mp);
  station.start();
  station.wait();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last echoes
  RemoteSlave& remote = station.remote();
  remote.request_stop();

  // The station's own figures, once it stopped.
  ChildReport report;
  result.have_station = read_report(child.fd, report);
  waitpid(child.pid, nullptr, 0);
  child.pid = 0;
  if (result.have_station && !report.ok)
    throw Error(std::string("bench net: the slave station failed: ") + report.error);
  result.station = report.station;

  result.link = remote.link().snapshot();
  const runtime::Session& s = station.session();
  const double loop_seconds = static_cast<double>(s.ticks()) * s.period();
  result.rtt = remote.link().rtt().summary();
  result.send_delay = remote.send_delay().summary();
  result.echoed = remote.echoed();
  result.superseded = remote.superseded();
  result.lost = result.link.sent > result.echoed ? result.link.sent - result.echoed : 0;
  result.rate_hz = loop_seconds > 0.0 ? static_cast<double>(result.echoed) / loop_seconds : 0.0;
  result.realtime = s.realtime_granted();
  result.missed = s.stats().missed.load();
  return result;
}

}  // namespace telenano::net
