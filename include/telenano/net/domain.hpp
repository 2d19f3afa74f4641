// The DDS domain a station joins (Eclipse Cyclone DDS), and the names of its
// topics.
//
// Without configuration Cyclone DDS may pick a real network interface and
// multicast. telenano's default confines it to the loopback interface:
// unicast only, discovery through the peer 127.0.0.1. A station on a real
// network names its interfaces and peers (--interface, --peer); a user's own
// CYCLONEDDS_URI is used as it is when neither is given.
//
// Setup only: construction and destruction may block and throw; nothing
// here is real-time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "telenano/net/refusals.hpp"
#include "telenano/net/security.hpp"

namespace telenano::net {

struct DomainParams {
  std::uint32_t domain_id = 0;          // DDS domain (ROS_DOMAIN_ID), 0 .. 232
  std::string ns = "telenano";          // topic namespace: rt/<ns>/slave/state, ...
  std::vector<std::string> interfaces;  // IPv4 addresses of the interfaces to use
  std::vector<std::string> peers;       // unicast discovery peers (IPv4 addresses or host names)
  bool use_environment = true;          // a set CYCLONEDDS_URI wins when interfaces and peers are empty
  int thread_priority = 0;              // SCHED_FIFO priority of DDS's receive and delivery threads,
                                        // 0 .. 99 (0: normal scheduling; dropped when not permitted)
  std::string security_dir;             // DDS Security: a keystore or an enclave (security.hpp);
                                        // empty: none, as before
  std::string enclave;                  // the keystore's enclave to use (enclaves/<enclave>)
};

// Validates the parameters (InvalidParameter naming "domain_id", "namespace",
// "interface" or "peer").
void validate(const DomainParams& params);

// The Cyclone DDS configuration telenano uses for `params`: the given
// interfaces (127.0.0.1 when none), multicast off, the given peers
// (127.0.0.1 when none), automatic participant index; with thread_priority,
// one receive thread and the delivery thread under SCHED_FIFO (a sample is
// then handed on within microseconds even when the machine is busy). Hand it
// to CYCLONEDDS_URI to run Cyclone's own tools the same way.
std::string cyclone_config(const DomainParams& params);

// Which configuration a Domain with `params` uses: "environment" (the user's
// CYCLONEDDS_URI) or "telenano" (cyclone_config).
std::string config_source(const DomainParams& params);

// The warning a station on a network without DDS Security deserves (an
// interface off the loopback, 127.0.0.0/8, or the user's own
// CYCLONEDDS_URI), "" when there is none.
std::string insecure_network_warning(const DomainParams& params);

// Topic names of one namespace (ROS 2 convention: "rt/" + the ROS name).
struct TopicNames {
  std::string stage_command;   // rt/<ns>/master/stage_command
  std::string master_state;    // rt/<ns>/master/state
  std::string master_config;   // rt/<ns>/master/config
  std::string request;         // rt/<ns>/master/request
  std::string slave_state;     // rt/<ns>/slave/state
  std::string slave_config;    // rt/<ns>/slave/config
  std::string slave_objects;   // rt/<ns>/slave/objects (one instance per object)
  std::string tip_position;    // rt/<ns>/slave/tip_position (geometry_msgs/PointStamped)
  std::string tip_wrench;      // rt/<ns>/slave/tip_wrench (geometry_msgs/WrenchStamped)
  std::string rescan_request;  // rt/<ns>/master/rescan_request
  std::string slave_rescan;    // rt/<ns>/slave/rescan (the images)
};
TopicNames topic_names(const std::string& ns);

// One DDS participant on a domain. Several Domains of the same id in one
// process share the domain (Cyclone allows one configuration per domain and
// process) and deliver to each other without the network. Not copyable.
class Domain {
 public:
  // Creates the domain (with cyclone_config, unless the environment's
  // configuration applies) and a participant; with security_dir, checks the
  // enclave first (check_enclave: nothing is sent from a bad one) and runs
  // the participant with it. Throws InvalidParameter for bad params,
  // FileError or FormatError naming a bad enclave file, Error when DDS
  // refuses (the message names the call and DDS's reason).
  explicit Domain(const DomainParams& params);
  ~Domain();
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  // The parameters in use (thread_priority 0 when SCHED_FIFO was not permitted).
  const DomainParams& params() const noexcept { return params_; }
  const TopicNames& topics() const noexcept { return topics_; }
  // The participant's DDS entity handle (dds_entity_t), for the channels.
  std::int32_t participant() const noexcept { return participant_; }
  // Whether the participant runs with DDS Security, and the enclave's identity.
  bool secure() const noexcept { return !params_.security_dir.empty(); }
  const EnclaveSummary& enclave() const noexcept { return enclave_; }
  // The remote participants this domain refused and admitted (net/refusals.hpp); none without security.
  RefusalCounts refusals() const noexcept { return secure() ? net::refusals(params_.domain_id) : RefusalCounts{}; }

 private:
  DomainParams params_;
  TopicNames topics_;
  std::int32_t participant_ = 0;
  EnclaveSummary enclave_;
};

}  // namespace telenano::net
