// Command-line options of the networked commands (slave, master, watch,
// bench net): the DDS domain, the topic namespace, the interfaces and peers,
// and the link timeout; and the link statistics as JSON and as a log line.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "telenano/core/error.hpp"
#include "telenano/net/domain.hpp"
#include "telenano/net/link_monitor.hpp"

namespace telenano::app {

struct NetOptions {
  std::uint32_t domain = 0;
  std::string ns = "telenano";
  std::vector<std::string> interfaces;
  std::vector<std::string> peers;
  double link_timeout = 20e-3;
  std::string security;  // --security: a keystore or an enclave ("": no DDS Security)
  std::string enclave;   // --enclave: the keystore's enclave (default: the command's role)
};

// --security and --enclave; `role` names the default enclave (master, slave, watch).
inline void add_security_options(CLI::App& cmd, NetOptions& o, const char* role) {
  cmd.add_option("--security", o.security,
                 "DDS Security: a keystore made by `telenano keys` (or one enclave folder): authenticated, "
                 "access-controlled and encrypted (docs/net.md, \"Security\")");
  o.enclave = role;
  cmd.add_option("--enclave", o.enclave, "The keystore's enclave to use (enclaves/<name>)")->capture_default_str();
}

inline void add_net_options(CLI::App& cmd, NetOptions& o, bool with_link = true) {
  cmd.add_option("--domain", o.domain, "DDS domain id (ROS_DOMAIN_ID), 0 .. 232")->capture_default_str();
  cmd.add_option("--namespace", o.ns, "Topic namespace: rt/<namespace>/slave/state, ...")->capture_default_str();
  cmd.add_option("--interface", o.interfaces,
                 "IPv4 address of a network interface DDS may use (repeatable; default 127.0.0.1 only, "
                 "or CYCLONEDDS_URI when it is set)");
  cmd.add_option("--peer", o.peers, "Address of a peer station for unicast discovery (repeatable; default 127.0.0.1)");
  if (with_link)
    cmd.add_option("--link-timeout", o.link_timeout, "No packet for this long: the link is lost [s]")
        ->capture_default_str();
}

// The networked commands' --json, their network options and their run: the
// end of each one's registration.
template <class Options>
void add_json_net_and_run(CLI::App& cmd, std::shared_ptr<Options> o, void (*run)(const Options&), const char* role) {
  cmd.add_flag("--json", o->json, "Print a JSON summary");
  add_net_options(cmd, o->net);
  add_security_options(cmd, o->net, role);
  cmd.callback([o, run] { run(*o); });
}

// --seconds of a station or a viewer: [0, 86400] s, 0 running until stopped.
inline void check_run_seconds(double seconds) {
  if (!(std::isfinite(seconds) && seconds >= 0.0 && seconds <= 24 * 3600.0))
    throw InvalidParameter("--seconds", seconds, "must be in [0, 86400] s (0: until stopped)");
}

// An interval flag (--log-interval, --interval): >= 0 s, 0 meaning `zero`.
inline void check_interval(const char* flag, double seconds, const char* zero) {
  if (!(std::isfinite(seconds) && seconds >= 0.0))
    throw InvalidParameter(flag, seconds, fmt::format("must be >= 0 s (0: {})", zero));
}

// True once every `interval` seconds of wall time (never for 0), for the
// status lines the commands print while they wait.
class Every {
 public:
  explicit Every(double interval) : interval_(interval), next_(std::chrono::steady_clock::now() + period()) {}
  bool due() {
    if (interval_ <= 0.0 || std::chrono::steady_clock::now() < next_) return false;
    next_ += period();
    return true;
  }

 private:
  std::chrono::steady_clock::duration period() const {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(interval_));
  }
  double interval_;  // [s]
  std::chrono::steady_clock::time_point next_;
};

// Thread priorities under SCHED_FIFO when real-time is asked for: the
// haptic and station loops 80 (runtime::SessionParams), the master's network
// thread 70, DDS's receive and delivery threads 60.
inline constexpr int kNetworkThreadPriority = 70;
inline constexpr int kDdsThreadPriority = 60;

inline net::DomainParams to_domain_params(const NetOptions& o, bool realtime = false) {
  net::DomainParams p;
  p.thread_priority = realtime ? kDdsThreadPriority : 0;
  p.domain_id = o.domain;
  p.ns = o.ns;
  p.interfaces = o.interfaces;
  p.peers = o.peers;
  p.security_dir = o.security;
  p.enclave = o.enclave;
  return p;
}

// The networked commands' first lines on stderr: whether DDS Security is on
// (and as whom), or the warning for a network without it.
inline std::string security_line(const net::Domain& d) {
  if (d.secure())
    return fmt::format(
        "DDS Security on: {} as {} (role {}, valid to {}); participants without an identity and permissions "
        "of this keystore's CA are refused\n",
        d.params().security_dir, d.enclave().subject, d.enclave().role, d.enclave().not_after);
  const std::string w = net::insecure_network_warning(d.params());
  return w.empty() ? std::string() : w + "\n";
}

inline net::LinkParams to_link_params(const NetOptions& o) {
  net::LinkParams l;
  l.timeout = o.link_timeout;
  l.gap = std::min(l.gap, o.link_timeout);
  return l;
}

// {"sent", "received", "lost", "late", "gaps", "link_losses", "reconnects",
//  "closes", "max_gap_s", "up", "rtt_us": {"p50", "p99", "max", "count"},
//  "refused_participants", "refused": {"unauthenticated", "authentication",
//  "permissions", "endpoint"}, "admitted_participants"} (DDS Security: 0 without it).
inline nlohmann::json link_json(const net::LinkSnapshot& s) {
  const net::RefusalCounts& r = s.refusals;
  return {{"sent", s.sent},
          {"received", s.received},
          {"lost", s.lost},
          {"late", s.late},
          {"gaps", s.gaps},
          {"link_losses", s.link_losses},
          {"closes", s.closes},
          {"reconnects", s.reconnects},
          {"peer_sessions", s.peer_sessions},
          {"max_gap_s", s.max_gap},
          {"up", s.up},
          {"rtt_us",
           {{"p50", 1e6 * s.rtt_p50}, {"p99", 1e6 * s.rtt_p99}, {"max", 1e6 * s.rtt_max}, {"count", s.rtt_count}}},
          {"refused_participants", r.participants()},
          {"refused",
           {{"unauthenticated", r.unauthenticated},
            {"authentication", r.authentication},
            {"permissions", r.permissions},
            {"endpoint", r.endpoint}}},
          {"admitted_participants", r.admitted}};
}

// One line for the log: packets, losses, gaps, round trip; the participants
// DDS Security refused, when there were any.
inline std::string link_line(const char* who, const net::LinkSnapshot& s) {
  const net::RefusalCounts& r = s.refusals;
  const std::string refused =
      r.participants() == 0
          ? std::string()
          : fmt::format(
                ", refused participants {} ({} without security, {} failed authentication, {} permissions, "
                "{} endpoints)",
                r.participants(), r.unauthenticated, r.authentication, r.permissions, r.endpoint);
  return fmt::format(
      "{}: link {}, sent {}, received {}, lost {}, late {}, gaps {} (longest {:.1f} ms), "
      "link losses {}, rtt p50 {:.0f} us p99 {:.0f} us max {:.0f} us{}",
      who, s.up ? "up" : "down", s.sent, s.received, s.lost, s.late, s.gaps, 1e3 * s.max_gap, s.link_losses,
      1e6 * s.rtt_p50, 1e6 * s.rtt_p99, 1e6 * s.rtt_max, refused);
}

}  // namespace telenano::app
