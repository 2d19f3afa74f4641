// Encryption on the wire: commands written between two processes in a
// network namespace of the test's own, its loopback captured with a raw
// AF_PACKET socket. Without DDS Security the capture sees the command's
// bytes and the topic's name; with it, neither.
#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <net/ethernet.h>
#include <net/if.h>

#include "net_fixture.hpp"
#include "security_fixture.hpp"
#include "telenano/net/channels.hpp"
#include "telenano/net/messages.hpp"

namespace telenano::net {
namespace {

// The command's x: its 8 bytes (IEEE 754, little-endian as CDR writes them
// on this machine) are what the capture looks for.
constexpr double kMarker = 1.2345678901234567e-7;  // [m]

struct WireResult {
  int setup = -1;  // 0: namespace, loopback and socket in place
  char note[256] = {};
  std::uint32_t matched = 0;
  std::uint64_t written = 0;
  std::uint64_t frames = 0;                // frames captured on lo
  std::uint64_t with_marker = 0;           // ... holding the command's bytes
  std::uint64_t with_topic = 0;            // ... holding the topic's name
  std::atomic<std::uint64_t> received{0};  // commands the reader took
  std::atomic<bool> done{false};
};

void wire_note(WireResult& r, const std::string& text) { std::strncpy(r.note, text.c_str(), sizeof r.note - 1); }

bool loopback_up() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, "lo", IFNAMSIZ - 1);
  bool ok = ::ioctl(fd, SIOCGIFFLAGS, &ifr) == 0;
  ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP);
  ok = ok && ::ioctl(fd, SIOCSIFFLAGS, &ifr) == 0;
  ::close(fd);
  return ok;
}

int wire_session(const DomainParams& writer_dp, const DomainParams& reader_dp, WireResult& r) {
  if (::unshare(CLONE_NEWNET) != 0) {
    wire_note(r, std::string("unshare(CLONE_NEWNET): ") + std::strerror(errno));
    return 1;
  }
  if (!loopback_up()) {
    wire_note(r, std::string("bringing lo up: ") + std::strerror(errno));
    return 2;
  }
  const int sock = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
  if (sock < 0) {
    wire_note(r, std::string("AF_PACKET socket: ") + std::strerror(errno));
    return 3;
  }
  sockaddr_ll sll{};
  sll.sll_family = AF_PACKET;
  sll.sll_protocol = htons(ETH_P_ALL);
  sll.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
  timeval tv{0, 20000};
  if (::bind(sock, reinterpret_cast<sockaddr*>(&sll), sizeof sll) != 0 ||
      ::setsockopt(sock, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) {
    wire_note(r, std::string("binding the capture to lo: ") + std::strerror(errno));
    ::close(sock);
    return 3;
  }
  r.setup = 0;
  // The reader, in a process of its own (forked before any DDS entity here).
  test::Child reader([&] {
    Domain d(reader_dp);
    Reader<CommandMessage> in(d);
    CommandMessage m;
    (void)test::eventually(
        [&] {
          while (in.take(m)) r.received.fetch_add(1);
          return r.done.load();
        },
        60.0);
    return 0;
  });
  std::atomic<bool> stop{false};
  std::thread capture([&] {
    unsigned char frame[65536];
    unsigned char marker[sizeof kMarker];
    std::memcpy(marker, &kMarker, sizeof marker);
    const std::string topic = "stage_command";
    while (!stop.load()) {
      const ssize_t n = ::recv(sock, frame, sizeof frame, 0);
      if (n <= 0) continue;
      const auto len = static_cast<std::size_t>(n);
      ++r.frames;
      if (::memmem(frame, len, marker, sizeof marker) != nullptr) ++r.with_marker;
      if (::memmem(frame, len, topic.data(), topic.size()) != nullptr) ++r.with_topic;
    }
  });
  {
    Domain d(writer_dp);
    Writer<CommandMessage> out(d);
    (void)test::eventually([&] { return out.matched() > 0; }, 30.0);
    r.matched = out.matched();
    CommandMessage m;
    m.header = make_header(kSampleFrame);
    m.link.session = 99;
    m.command.p_ST_ref = Vec3(kMarker, 0.0, 0.0);
    for (int i = 0; i < 200; ++i) {
      m.link.seq = ++r.written;
      m.link.sent_ns = monotonic_ns();
      (void)out.write(m);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    (void)test::eventually([&] { return r.received.load() > 0; }, 5.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    r.done = true;
    (void)reader.wait(20.0);
  }
  stop = true;
  capture.join();
  ::close(sock);
  return 0;
}

// Runs a session in a namespace; false with the reason when the machine cannot.
bool on_the_wire(const DomainParams& writer_dp, const DomainParams& reader_dp, WireResult& out, std::string& why) {
  if (::geteuid() != 0) {
    why = "needs root for a network namespace and a raw socket (run the tests as root)";
    return false;
  }
  void* mem = mmap(nullptr, sizeof(WireResult), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) {
    why = "mmap failed";
    return false;
  }
  WireResult* r = new (mem) WireResult;
  int rc = 0;
  {
    test::Child child([&] { return wire_session(writer_dp, reader_dp, *r); });
    rc = child.wait(90.0);
  }
  out.setup = r->setup;
  std::memcpy(out.note, r->note, sizeof out.note);
  out.matched = r->matched;
  out.written = r->written;
  out.frames = r->frames;
  out.with_marker = r->with_marker;
  out.with_topic = r->with_topic;
  out.received = r->received.load();
  r->~WireResult();
  munmap(mem, sizeof(WireResult));
  if (out.setup != 0) {
    why = out.note;
    return false;
  }
  EXPECT_EQ(rc, 0) << "the namespace's writer failed";
  return true;
}

TEST(SecurityWire, WithSecurityNoCommandBytesNorTopicNameCrossTheLoopbackInTheClearAndWithoutItTheyDo) {
  std::string why;
  WireResult plain;
  const bool ok = on_the_wire(test::test_domain("wire"), test::test_domain("wire"), plain, why);
  if (!ok) {
    if (std::getenv("CI") != nullptr) FAIL() << "network-namespace test: " << why;
    GTEST_SKIP() << "network-namespace test skipped: " << why;
  }
  // The same capture sees the plain command: it can see what it looks for.
  EXPECT_GT(plain.matched, 0u);
  EXPECT_GT(plain.received.load(), 0u);
  EXPECT_GT(plain.with_marker, 0u) << plain.frames << " frames";
  EXPECT_GT(plain.with_topic, 0u);

  const test::TestKeys& k = test::test_keys();
  WireResult secure;
  ASSERT_TRUE(on_the_wire(test::secure_domain("wire", k.lab, "master"), test::secure_domain("wire", k.lab, "slave"),
                          secure, why))
      << why;
  EXPECT_GT(secure.matched, 0u);
  EXPECT_GT(secure.received.load(), 0u) << "the commands arrived, decrypted";
  EXPECT_GT(secure.frames, plain.frames / 4) << "the capture saw the secure session's traffic";
  EXPECT_EQ(secure.with_marker, 0u) << "a command's bytes crossed the wire in the clear";
  EXPECT_EQ(secure.with_topic, 0u) << "the topic's name crossed the wire in the clear (discovery not encrypted)";
}

}  // namespace
}  // namespace telenano::net
