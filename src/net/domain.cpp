#include "telenano/net/domain.hpp"

#include <arpa/inet.h>

#include <cctype>
#include <cstdlib>
#include <map>
#include <mutex>
#include <thread>

#include <dds/dds.h>
#include <fmt/format.h>

#include "dds_check.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/realtime.hpp"
#include "telenano/net/refusals.hpp"

namespace telenano::net {

namespace {

bool is_ipv4(const std::string& s) {
  in_addr a{};
  return inet_pton(AF_INET, s.c_str(), &a) == 1;
}

// A DNS name or an address: letters, digits, '.', '-'; nothing that could
// break out of the XML attribute it is written into.
bool is_host(const std::string& s) {
  if (s.empty() || s.size() > 253) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-')) return false;
  return true;
}

bool environment_config_set() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  return uri != nullptr && uri[0] != '\0';
}

// Domains this process created with its own configuration, shared by every
// Domain object of the same id (Cyclone keeps one configuration per domain).
struct Registry {
  std::mutex mutex;
  struct Entry {
    dds_entity_t domain = 0;  // 0: created implicitly from the environment
    int users = 0;
  };
  std::map<std::uint32_t, Entry> domains;
};
Registry& registry() {
  static Registry r;
  return r;
}

// Whether a thread of this process may take SCHED_FIFO at `priority`
// (asked on a short-lived thread, so the caller's scheduling is untouched).
bool realtime_permitted(int priority) {
  bool ok = false;
  std::thread([&] { ok = try_make_realtime(priority); }).join();
  return ok;
}

}  // namespace

void validate(const DomainParams& p) {
  // Cyclone maps domain d to UDP ports 7400 + 250 d + ..., which must stay below 65536.
  if (p.domain_id > 232) throw InvalidParameter("domain_id", static_cast<double>(p.domain_id), "must be in [0, 232]");
  if (p.ns.empty() || p.ns.size() > 64) throw InvalidParameter("namespace", p.ns, "must be 1 to 64 characters");
  for (const char c : p.ns)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/'))
      throw InvalidParameter("namespace", p.ns, "may hold only letters, digits, '_' and '/' (a ROS 2 name)");
  if (p.ns.front() == '/' || p.ns.back() == '/' || p.ns.find("//") != std::string::npos)
    throw InvalidParameter("namespace", p.ns, "must not start or end with '/' or hold '//'");
  for (const auto& a : p.interfaces)
    if (!is_ipv4(a)) throw InvalidParameter("interface", a, "must be the IPv4 address of a local interface");
  for (const auto& a : p.peers)
    if (!is_host(a)) throw InvalidParameter("peer", a, "must be an IPv4 address or a host name");
  if (!p.security_dir.empty() && p.domain_id > 230)
    throw InvalidParameter("domain_id", static_cast<double>(p.domain_id), "must be in [0, 230] with DDS Security");
  if (p.thread_priority < 0 || p.thread_priority > 99)
    throw InvalidParameter("thread_priority", static_cast<double>(p.thread_priority), "must be in [0, 99]");
}

std::string cyclone_config(const DomainParams& p) {
  validate(p);
  std::string interfaces;
  for (const auto& a : p.interfaces.empty() ? std::vector<std::string>{"127.0.0.1"} : p.interfaces)
    interfaces += fmt::format("<NetworkInterface address=\"{}\"/>", a);
  std::string peers;
  for (const auto& a : p.peers.empty() ? std::vector<std::string>{"127.0.0.1"} : p.peers)
    peers += fmt::format("<Peer address=\"{}\"/>", a);
  std::string threads;
  if (p.thread_priority > 0) {
    // One receive thread (so that it is the one named "recv"), it and the
    // delivery queue's thread under SCHED_FIFO.
    const std::string fifo =
        fmt::format("<Scheduling><Class>realtime</Class><Priority>{}</Priority></Scheduling>", p.thread_priority);
    threads = fmt::format(
        "<Threads><Thread Name=\"recv\">{0}</Thread><Thread Name=\"dq.user\">{0}</Thread></Threads>"
        "<Internal><MultipleReceiveThreads>false</MultipleReceiveThreads></Internal>",
        fifo);
  }
  // With DDS Security, the discovery trace (to no file: telenano's sink
  // reads it, net/refusals.hpp): what the station is told of the
  // participants it refuses. Discovery lines are written as participants and
  // endpoints come and go, none per sample.
  const std::string tracing =
      p.security_dir.empty() ? ""
                             : "<Tracing><Category>discovery</Category><OutputFile>/dev/null</OutputFile></Tracing>";
  // SPDPInterval 1 s: with multicast off a lost first announcement would
  // otherwise delay discovery by the 30 s default (a lossy link loses some).
  return fmt::format(
      "<CycloneDDS><Domain Id=\"any\">"
      "<General><Interfaces>{}</Interfaces><AllowMulticast>false</AllowMulticast></General>"
      "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>"
      "<Peers>{}</Peers><SPDPInterval>1s</SPDPInterval></Discovery>{}{}"
      "</Domain></CycloneDDS>",
      interfaces, peers, threads, tracing);
}

std::string insecure_network_warning(const DomainParams& p) {
  if (!p.security_dir.empty()) return "";
  for (const auto& a : p.interfaces)
    if (a.rfind("127.", 0) != 0)
      return fmt::format(
          "warning: DDS on interface {} without --security: anyone who can reach this network can join domain {} "
          "and command the station or read the session (make keys with `telenano keys`, docs/net.md \"Security\")",
          a, p.domain_id);
  if (config_source(p) == "environment")
    return "warning: DDS configured by CYCLONEDDS_URI without --security: if it reaches a network, anyone there can "
           "command the station or read the session";
  return "";
}

std::string config_source(const DomainParams& p) {
  return p.use_environment && p.interfaces.empty() && p.peers.empty() && environment_config_set() ? "environment"
                                                                                                  : "telenano";
}

TopicNames topic_names(const std::string& ns) {
  const std::string b = "rt/" + ns + "/";
  return {b + "master/stage_command", b + "master/state",          b + "master/config", b + "master/request",
          b + "slave/state",          b + "slave/config",          b + "slave/objects", b + "slave/tip_position",
          b + "slave/tip_wrench",     b + "master/rescan_request", b + "slave/rescan"};
}

Domain::Domain(const DomainParams& params) : params_(params) {
  validate(params_);
  if (params_.thread_priority > 0 && !realtime_permitted(params_.thread_priority)) params_.thread_priority = 0;
  topics_ = topic_names(params_.ns);
  // The enclave is checked before any DDS entity exists: a bad one fails
  // here, naming its file, and nothing has been sent.
  dds_qos_t* qos = nullptr;
  if (!params_.security_dir.empty()) {
    const EnclaveFiles files = enclave_files(params_.security_dir, params_.enclave);
    enclave_ = check_enclave(files);
    qos = dds_create_qos();
    for (const auto& [name, value] : security_properties(files)) dds_qset_prop(qos, name.c_str(), value.c_str());
  }
  const bool from_env = config_source(params_) == "environment";
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.domains.find(params_.domain_id);
  if (it == r.domains.end()) {
    Registry::Entry e;
    if (!from_env) {
      const std::string xml = cyclone_config(params_);
      e.domain = dds_check(dds_create_domain(params_.domain_id, xml.c_str()), "dds_create_domain");
    }
    it = r.domains.emplace(params_.domain_id, e).first;
  }
  // Before the participant: its first discovery lines are read as a secure one's.
  if (secure()) watch_refusals(params_.domain_id);
  const dds_entity_t p = dds_create_participant(params_.domain_id, qos, nullptr);
  if (qos != nullptr) dds_delete_qos(qos);
  if (p < 0) {
    if (secure()) release_refusals(params_.domain_id);
    if (it->second.users == 0) {
      if (it->second.domain > 0) dds_delete(it->second.domain);
      r.domains.erase(it);
    }
    if (!params_.security_dir.empty())
      throw Error(fmt::format("dds: dds_create_participant with DDS Security (enclave {}) failed: {}",
                              params_.security_dir, dds_strretcode(p)));
    dds_check(p, "dds_create_participant");
  }
  participant_ = p;
  ++it->second.users;
}

Domain::~Domain() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  dds_delete(participant_);
  if (secure()) release_refusals(params_.domain_id);
  auto it = r.domains.find(params_.domain_id);
  if (it != r.domains.end() && --it->second.users == 0) {
    if (it->second.domain > 0) dds_delete(it->second.domain);
    r.domains.erase(it);
  }
}

}  // namespace telenano::net
