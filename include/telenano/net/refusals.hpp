// The participants a secure station refuses, as it sees them.
//
// Cyclone DDS 0.10 says nothing of most refusals on the refusing side (its
// warning for a participant without security lacks a newline and is joined
// to a discovery trace line that is not logged; a handshake that fails is
// reported by whichever side checked the other's certificate). So with the
// first secure Domain, telenano puts a sink on Cyclone's log and trace and
// asks for the discovery trace category (cyclone_config), and follows each
// remote participant through the lines Cyclone writes for it:
//   "SPDP ST0 <guid> bes ... NEW"           discovered without DDS Security: refused
//   "Non secure remote writer <guid> ..."    its endpoints refused (the same participant)
//   "SPDP ST0 <guid> bes ... (secure) NEW"  discovered with an identity: its handshake begins
//   "send crypto tokens(<local> --> <guid>)" authenticated and permitted: admitted
//   "Remote secure participant <guid> not allowed"  not yet (also written for an
//                                            announcement before the local participant existed)
//   "Could not get remote participant <guid> permissions ...", "Plugin does not
//   allow remote participant <guid>", "Access control does not allow remote
//   writer <guid>"                           refused (permissions, endpoint)
//   "... delete_proxy_participant_by_guid(<guid>) ..." gone
//   "... handshake ... failed: <reason>"     no GUID: the reason given when a pending one is refused
// A secure participant that is neither admitted nor refused within
// kHandshakeGrace, or that leaves unadmitted after more than a second, is
// counted as refused by its handshake (another CA's certificate, or one its
// peer's check refused); admitted later (a slow link), it is taken back.
// docs/net.md, "What a station sees of a refusal", has the cases and the
// source of each line.
//
// The sink runs on Cyclone's threads: it parses a line, and for the lines
// above takes one mutex over a fixed table (no allocation, no I/O but the
// first kLoggedRefusedParticipants lines on stderr). Every other message of
// Cyclone's log goes to stderr as Cyclone's own sink has it. Nothing here is
// called from a real-time loop.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace telenano::net {

enum class RefusalReason : std::uint8_t {
  kUnauthenticated = 0,  // a participant without DDS Security: the governance admits none
  kAuthentication,       // its handshake failed or never completed: another CA's certificate, an invalid one
  kPermissions,          // authenticated, but its permissions are not valid for this domain
  kEndpoint,             // a writer or reader its permissions do not allow
};
const char* to_string(RefusalReason r) noexcept;

// The remote participants one DDS domain of this process refused or
// admitted since the process started, each counted once, under the reason
// it was first refused for.
struct RefusalCounts {
  std::uint64_t unauthenticated = 0;
  std::uint64_t authentication = 0;
  std::uint64_t permissions = 0;
  std::uint64_t endpoint = 0;
  std::uint64_t admitted = 0;            // completed the handshake and were permitted
  std::uint64_t handshake_failures = 0;  // Cyclone's "... handshake ... failed" lines (retried each second)
  std::uint64_t participants() const noexcept { return unauthenticated + authentication + permissions + endpoint; }
};

// What a line of Cyclone's log says of a remote participant.
struct DiscoveryEvent {
  enum class Kind : std::uint8_t { kNone, kSecureNew, kRefused, kAdmitted, kLeft, kHandshakeFailed };
  Kind kind = Kind::kNone;
  RefusalReason reason = RefusalReason::kUnauthenticated;  // kRefused
  std::uint32_t prefix[3] = {0, 0, 0};                     // the remote participant's GUID prefix
  char guid[40] = {};                                      // as Cyclone prints it ("1a2b3c4d:5e6f:7a8b:1c1")
};

// Reads one message of Cyclone's (without its header). `secure`: the
// domain's local participant runs with DDS Security (a participant
// discovered without it is then refused; on a domain without security it is
// an ordinary peer and kNone).
DiscoveryEvent parse_discovery(std::string_view line, bool secure) noexcept;

// Installs the sink (once per process) and marks `domain_id` secure until
// the matching release_refusals(). Setup: call before the domain is made.
void watch_refusals(std::uint32_t domain_id);
void release_refusals(std::uint32_t domain_id) noexcept;

// The counts of one domain id (any thread; counts and logs the secure
// participants whose handshake outlasted kHandshakeGrace).
RefusalCounts refusals(std::uint32_t domain_id) noexcept;

// A handshake on a working link takes milliseconds (retries: 1 s each).
inline constexpr double kHandshakeGrace = 3.0;  // [s]
// How many refused participants the process logs on stderr; later ones are counted only.
inline constexpr std::uint64_t kLoggedRefusedParticipants = 20;

}  // namespace telenano::net
