#include "telenano/net/refusals.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <mutex>

#include <dds/dds.h>

#include "telenano/net/messages.hpp"

namespace telenano::net {

namespace {

// Cyclone's domain ids (DDS Security: 0 .. 230; without it up to 232).
constexpr std::uint32_t kDomainIds = 233;
// Remote participants followed per process; past that new ones are not told apart.
constexpr std::size_t kFollowed = 512;
// A participant that leaves unadmitted after this long is refused (a lab
// master that quits sooner than its handshake takes is not).
constexpr double kLeftUnadmitted = 1.0;  // [s]
// How much of Cyclone's line a refusal's log line quotes.
constexpr std::size_t kDetail = 160;

enum class State : std::uint8_t { kPending, kAdmitted, kRefused };

struct Followed {
  std::uint32_t domain = 0;
  std::uint32_t prefix[3] = {0, 0, 0};
  State state = State::kPending;
  bool timed_out = false;     // refused for a handshake that outlasted kHandshakeGrace
  std::int64_t since_ns = 0;  // when its handshake began (monotonic)
  char guid[40] = {};
  char detail[kDetail] = {};  // what Cyclone said of it last
};

struct Sink {
  std::array<std::atomic<int>, kDomainIds> secure{};  // secure Domains of each id now
  std::mutex mutex;                                   // everything below
  std::array<Followed, kFollowed> table{};
  std::size_t used = 0;
  std::array<std::array<std::uint64_t, 4>, kDomainIds> refused{};  // by RefusalReason
  std::array<std::uint64_t, kDomainIds> admitted{};
  std::array<std::uint64_t, kDomainIds> handshake_failures{};
  std::array<char[kDetail], kDomainIds> last_failure{};  // the latest handshake failure line, for the log
  std::uint64_t logged = 0;
};

// Never destroyed: Cyclone's threads may still log while the process exits.
Sink& sink() {
  static Sink* s = new Sink;
  return *s;
}

bool hex_word(std::string_view s, std::size_t& i, std::uint32_t& out) noexcept {
  const std::size_t start = i;
  std::uint32_t v = 0;
  while (i < s.size() && i - start < 8 && std::isxdigit(static_cast<unsigned char>(s[i])) != 0) {
    const char c = s[i];
    v = v * 16u + static_cast<std::uint32_t>(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
    ++i;
  }
  out = v;
  return i > start && (i == s.size() || std::isxdigit(static_cast<unsigned char>(s[i])) == 0);
}

// A GUID as Cyclone prints it (PGUIDFMT: four hex words joined by ':') at `at`.
bool guid_at(std::string_view s, std::size_t at, DiscoveryEvent& e) noexcept {
  if (at > s.size() || (at > 0 && std::isxdigit(static_cast<unsigned char>(s[at - 1])) != 0)) return false;
  std::uint32_t w[4] = {};
  std::size_t i = at;
  for (int k = 0; k < 4; ++k) {
    if (k > 0) {
      if (i >= s.size() || s[i] != ':') return false;
      ++i;
    }
    if (!hex_word(s, i, w[k])) return false;
  }
  for (int k = 0; k < 3; ++k) e.prefix[k] = w[k];
  const std::size_t n = std::min(i - at, sizeof e.guid - 1);
  std::memcpy(e.guid, s.data() + at, n);
  e.guid[n] = '\0';
  return true;
}

// The GUID right after `marker` in `s`.
bool guid_after(std::string_view s, std::string_view marker, DiscoveryEvent& e) noexcept {
  const std::size_t at = s.find(marker);
  return at != std::string_view::npos && guid_at(s, at + marker.size(), e);
}

bool has(std::string_view s, std::string_view part) noexcept { return s.find(part) != std::string_view::npos; }

Followed* find(Sink& k, std::uint32_t domain, const DiscoveryEvent& e) noexcept {
  for (std::size_t i = 0; i < k.used; ++i) {
    Followed& f = k.table[i];
    if (f.domain == domain && f.prefix[0] == e.prefix[0] && f.prefix[1] == e.prefix[1] && f.prefix[2] == e.prefix[2])
      return &f;
  }
  return nullptr;
}

Followed* add(Sink& k, std::uint32_t domain, const DiscoveryEvent& e, std::int64_t now) noexcept {
  if (k.used == kFollowed) return nullptr;
  Followed& f = k.table[k.used++];
  f.domain = domain;
  for (int i = 0; i < 3; ++i) f.prefix[i] = e.prefix[i];
  f.state = State::kPending;
  f.timed_out = false;
  f.since_ns = now;
  std::memcpy(f.guid, e.guid, sizeof f.guid);
  f.detail[0] = '\0';
  return &f;
}

// Under the mutex.
void refuse(Sink& k, Followed& f, RefusalReason r, std::string_view why) noexcept {
  f.state = State::kRefused;
  ++k.refused[f.domain][static_cast<std::size_t>(r)];
  if (k.logged++ < kLoggedRefusedParticipants)
    std::fprintf(stderr, "DDS Security: domain %" PRIu32 " refused participant %s: %s%s%.*s%s\n", f.domain, f.guid,
                 to_string(r), why.empty() ? "" : " (", static_cast<int>(why.size()), why.data(),
                 why.empty() ? "" : ")");
}

// Under the mutex: the handshakes that outlasted the grace.
void expire(Sink& k, std::uint32_t domain, std::int64_t now) noexcept {
  const auto grace = static_cast<std::int64_t>(kHandshakeGrace * 1e9);
  for (std::size_t i = 0; i < k.used; ++i) {
    Followed& f = k.table[i];
    if (f.domain == domain && f.state == State::kPending && now - f.since_ns > grace) {
      refuse(k, f, RefusalReason::kAuthentication,
             f.detail[0] != '\0' ? std::string_view(f.detail)
             : k.last_failure[domain][0] != '\0'
                 ? std::string_view(k.last_failure[domain])
                 : "its handshake did not complete: a certificate of another CA, or one "
                   "it could not verify");
      f.timed_out = true;
    }
  }
}

void apply(std::uint32_t domain, const DiscoveryEvent& e, std::string_view line) noexcept {
  Sink& k = sink();
  const std::int64_t now = monotonic_ns();
  std::lock_guard<std::mutex> lock(k.mutex);
  Followed* f = e.guid[0] != '\0' ? find(k, domain, e) : nullptr;
  if (e.kind == DiscoveryEvent::Kind::kHandshakeFailed) {
    ++k.handshake_failures[domain];
    const std::size_t n = std::min(line.size(), sizeof k.last_failure[domain] - 1);
    std::memcpy(k.last_failure[domain], line.data(), n);
    k.last_failure[domain][n] = '\0';
    if (e.guid[0] != '\0') {
      if (f == nullptr) f = add(k, domain, e, now);  // its handshake decides
      if (f != nullptr) std::memcpy(f->detail, k.last_failure[domain], sizeof f->detail);
    }
    expire(k, domain, now);
    return;
  }
  switch (e.kind) {
    case DiscoveryEvent::Kind::kSecureNew:
      if (f == nullptr) (void)add(k, domain, e, now);
      break;
    case DiscoveryEvent::Kind::kRefused:
      if (f == nullptr) f = add(k, domain, e, now);
      if (f != nullptr && f->state != State::kRefused)
        refuse(k, *f, e.reason,
               e.reason == RefusalReason::kUnauthenticated ? std::string_view() : line.substr(0, kDetail));
      break;
    case DiscoveryEvent::Kind::kAdmitted:
      if (f != nullptr && f->timed_out) {
        // A slow link's handshake, not a refusal after all.
        --k.refused[domain][static_cast<std::size_t>(RefusalReason::kAuthentication)];
        f->timed_out = false;
        f->state = State::kPending;
        f->detail[0] = '\0';
        std::fprintf(stderr,
                     "DDS Security: domain %" PRIu32 " admitted participant %s after all (its handshake took %.1f s)\n",
                     domain, f->guid, static_cast<double>(now - f->since_ns) * 1e-9);
      }
      if (f != nullptr && f->state == State::kPending) {
        f->state = State::kAdmitted;
        ++k.admitted[domain];
      }
      break;
    case DiscoveryEvent::Kind::kLeft:
      if (f != nullptr) {
        if (f->state == State::kPending && static_cast<double>(now - f->since_ns) * 1e-9 > kLeftUnadmitted)
          refuse(k, *f, RefusalReason::kAuthentication, "it left without completing its handshake");
        *f = k.table[--k.used];  // forgotten (its counts stay)
      }
      break;
    default: break;
  }
  expire(k, domain, now);
}

// The domain id of a message: its header's "[<id>]" ("[]" for none), as
// ddsrt's print_header writes it (Cyclone 0.10 leaves dds_log_data_t's
// domid unset).
std::uint32_t domain_of(const dds_log_data_t& data) noexcept {
  const std::string_view header(data.message - data.hdrsize, data.hdrsize);
  const std::size_t open = header.find('[');
  if (open == std::string_view::npos) return kDomainIds;
  std::uint32_t id = 0;
  std::size_t i = open + 1;
  for (; i < header.size() && i < open + 11 && header[i] >= '0' && header[i] <= '9'; ++i)
    id = id * 10u + static_cast<std::uint32_t>(header[i] - '0');
  return i > open + 1 && i < header.size() && header[i] == ']' ? id : kDomainIds;
}

void on_message(void* /*unused*/, const dds_log_data_t* data) {
  if (data == nullptr || data->message == nullptr) return;
  const std::string_view line(data->message, data->size);
  const std::uint32_t domain = domain_of(*data);
  if (domain < kDomainIds) {
    const bool secure = sink().secure[domain].load(std::memory_order_relaxed) > 0;
    const DiscoveryEvent e = parse_discovery(line, secure);
    if (e.kind != DiscoveryEvent::Kind::kNone && secure) {
      apply(domain, e, line);
      // A refusal is told once per participant (above), not each time a
      // handshake is retried; the first failures of a handshake still show.
      if (e.kind == DiscoveryEvent::Kind::kRefused) return;
      // "Remote secure participant ... not allowed": not final (its handshake decides, and is logged then).
      if (e.kind == DiscoveryEvent::Kind::kHandshakeFailed && e.guid[0] != '\0') return;
      if (e.kind == DiscoveryEvent::Kind::kHandshakeFailed) {
        std::lock_guard<std::mutex> lock(sink().mutex);
        if (sink().handshake_failures[domain] > kLoggedRefusedParticipants) return;
      }
    }
  }
  // As Cyclone's own sink: the log's categories on stderr, with their
  // header; the discovery trace telenano asks for is only read here.
  if ((data->priority & DDS_LOG_MASK) != 0) {
    (void)std::fwrite(data->message - data->hdrsize, 1, data->hdrsize + data->size + 1, stderr);
    (void)std::fflush(stderr);
  }
}

}  // namespace

const char* to_string(RefusalReason r) noexcept {
  switch (r) {
    case RefusalReason::kUnauthenticated:
      return "no DDS Security identity (the governance admits no unauthenticated participant)";
    case RefusalReason::kAuthentication: return "authentication failed";
    case RefusalReason::kPermissions: return "its permissions are refused";
    case RefusalReason::kEndpoint: return "a writer or reader its permissions do not allow";
  }
  return "refused";
}

DiscoveryEvent parse_discovery(std::string_view line, bool secure) noexcept {
  using Kind = DiscoveryEvent::Kind;
  DiscoveryEvent e;
  const auto refused = [&](RefusalReason r) {
    e.kind = Kind::kRefused;
    e.reason = r;
  };
  if (line.rfind("SPDP ST0 ", 0) == 0 && has(line, " NEW")) {
    if (!guid_at(line, 9, e)) return e;
    if (has(line, "(secure)"))
      e.kind = Kind::kSecureNew;
    else if (secure)
      refused(RefusalReason::kUnauthenticated);
  } else if (has(line, "Non secure remote writer ") || has(line, "Non secure remote reader ")) {
    if (guid_after(line, "Non secure remote writer ", e) || guid_after(line, "Non secure remote reader ", e))
      refused(RefusalReason::kUnauthenticated);
  } else if (has(line, "Remote secure participant ") && has(line, "not allowed")) {
    // Not final: also written for an announcement that came before the
    // local participant was made, and the next one (1 s on) is taken.
    if (guid_after(line, "Remote secure participant ", e)) e.kind = Kind::kHandshakeFailed;
  } else if (has(line, "Could not authenticate_peer_credential_token")) {
    if (guid_after(line, "remote participant ", e)) refused(RefusalReason::kAuthentication);
  } else if (has(line, "Could not get remote participant ") && has(line, "permissions")) {
    if (guid_after(line, "Could not get remote participant ", e)) refused(RefusalReason::kPermissions);
  } else if (has(line, "Plugin does not allow remote participant ")) {
    if (guid_after(line, "Plugin does not allow remote participant ", e)) refused(RefusalReason::kPermissions);
  } else if (has(line, "Access control does not allow remote writer ") ||
             has(line, "Access control does not allow remote reader ")) {
    if (guid_after(line, "remote writer ", e) || guid_after(line, "remote reader ", e))
      refused(RefusalReason::kEndpoint);
  } else if (line.rfind("send crypto tokens(", 0) == 0) {
    if (guid_after(line, " --> ", e)) e.kind = Kind::kAdmitted;
  } else if (has(line, "delete_proxy_participant_by_guid(")) {
    if (guid_after(line, "delete_proxy_participant_by_guid(", e)) e.kind = Kind::kLeft;
  } else if (has(line, "andshake") && has(line, "failed")) {
    e.kind = Kind::kHandshakeFailed;
  }
  return e;
}

void watch_refusals(std::uint32_t domain_id) {
  static std::once_flag once;
  std::call_once(once, [] {
    (void)sink();
    // The same function for both: a message in both is delivered once (ddsrt's log.c).
    dds_set_log_sink(on_message, nullptr);
    dds_set_trace_sink(on_message, nullptr);
  });
  if (domain_id < kDomainIds) sink().secure[domain_id].fetch_add(1, std::memory_order_relaxed);
}

void release_refusals(std::uint32_t domain_id) noexcept {
  if (domain_id < kDomainIds) sink().secure[domain_id].fetch_sub(1, std::memory_order_relaxed);
}

RefusalCounts refusals(std::uint32_t domain_id) noexcept {
  RefusalCounts c;
  if (domain_id >= kDomainIds) return c;
  Sink& k = sink();
  std::lock_guard<std::mutex> lock(k.mutex);
  expire(k, domain_id, monotonic_ns());
  c.unauthenticated = k.refused[domain_id][0];
  c.authentication = k.refused[domain_id][1];
  c.permissions = k.refused[domain_id][2];
  c.endpoint = k.refused[domain_id][3];
  c.admitted = k.admitted[domain_id];
  c.handshake_failures = k.handshake_failures[domain_id];
  return c;
}

}  // namespace telenano::net
