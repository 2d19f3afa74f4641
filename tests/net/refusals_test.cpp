// How the lines of Cyclone DDS 0.10's log and discovery trace are read into
// the refusals of a secure station (net/refusals.hpp). The lines are those a
// station wrote in the refusal test (security_refusal_test.cpp), headers off.
#include "telenano/net/refusals.hpp"

#include <string>

#include <gtest/gtest.h>

namespace telenano::net {
namespace {

using Kind = DiscoveryEvent::Kind;

TEST(Refusals, TheLinesOfARefusedAnAdmittedAndAGoneParticipantAreReadWithTheirGuid) {
  // A participant without DDS Security, discovered by a secure station.
  DiscoveryEvent e = parse_discovery(
      "SPDP ST0 1106a3c:937251be:268af80a:1c1 bes fc3f NEW (0x00000000-0x0000002c-0x00000000-0x00000000-0x00000000 "
      "vm/0.10.2/Linux/Linux) (data udp/127.0.0.1:58913@1 meta udp/127.0.0.1:58912@1) QOS={}",
      true);
  EXPECT_EQ(e.kind, Kind::kRefused);
  EXPECT_EQ(e.reason, RefusalReason::kUnauthenticated);
  EXPECT_EQ(std::string(e.guid), "1106a3c:937251be:268af80a:1c1");
  EXPECT_EQ(e.prefix[0], 0x1106a3cu);
  EXPECT_EQ(e.prefix[1], 0x937251beu);
  EXPECT_EQ(e.prefix[2], 0x268af80au);
  // ... an ordinary peer of a station without security.
  EXPECT_EQ(parse_discovery("SPDP ST0 1106a3c:937251be:268af80a:1c1 bes fc3f NEW (data)", false).kind, Kind::kNone);
  // Its endpoints: Cyclone's warning joined to the discovery line that follows it (no newline between).
  e = parse_discovery(
      "Non secure remote writer 1106a3c:937251be:268af80a:3c2 is not allowed.connect_proxy_writer_with_reader (pwr "
      "1106a3c:937251be:268af80a:3c2) with (rd 9035d2b2:1d25afa:80d793cd:3c7) not allowed by security",
      true);
  EXPECT_EQ(e.kind, Kind::kRefused);
  EXPECT_EQ(e.reason, RefusalReason::kUnauthenticated);
  EXPECT_EQ(std::string(e.guid), "1106a3c:937251be:268af80a:3c2");
  EXPECT_EQ(e.prefix[0], 0x1106a3cu) << "the same participant as its SPDP";

  // A participant with an identity: its handshake begins, then it is admitted.
  e = parse_discovery("SPDP ST0 b6baef0a:caed194c:53231d84:1c1 bes ffffc3f (secure) NEW (0x00000000) QOS={}", true);
  EXPECT_EQ(e.kind, Kind::kSecureNew);
  EXPECT_EQ(std::string(e.guid), "b6baef0a:caed194c:53231d84:1c1");
  e = parse_discovery("send crypto tokens(9035d2b2:1d25afa:80d793cd:1c1 --> b6baef0a:caed194c:53231d84:1c1)", true);
  EXPECT_EQ(e.kind, Kind::kAdmitted);
  EXPECT_EQ(std::string(e.guid), "b6baef0a:caed194c:53231d84:1c1") << "the remote one, after the arrow";
  // Not allowed for now (another CA's identity token, or an announcement
  // before the local participant existed): its handshake decides.
  e = parse_discovery("Remote secure participant 9035d2b2:1d2fbf0:dfe3c9c0:1c1 not allowed", true);
  EXPECT_EQ(e.kind, Kind::kHandshakeFailed);
  EXPECT_EQ(std::string(e.guid), "9035d2b2:1d2fbf0:dfe3c9c0:1c1");
  // A failed handshake names no GUID: counted as a failure, the participant by its pending handshake.
  EXPECT_EQ(parse_discovery("Begin handshake reply failed: Certificate not valid: error: certificate signature "
                            "failure; subject: /CN=slave(code: 200)",
                            true)
                .kind,
            Kind::kHandshakeFailed);
  e = parse_discovery("Could not get remote participant 1:2:3:1c1 permissions from plugin: bad (code: 1)", true);
  EXPECT_EQ(e.kind, Kind::kRefused);
  EXPECT_EQ(e.reason, RefusalReason::kPermissions);
  e = parse_discovery("Access control does not allow remote writer a:b:c:102: not allowed (code: 1)", true);
  EXPECT_EQ(e.kind, Kind::kRefused);
  EXPECT_EQ(e.reason, RefusalReason::kEndpoint);
  EXPECT_EQ(e.prefix[2], 0xcu);
  // Gone (a dispose, or its lease ran out).
  e = parse_discovery(
      "SPDP ST3 110e19e:76c7bc6:6bd1ccdd:1c1ddsi_delete_proxy_participant_by_guid(110e19e:76c7bc6:6bd1ccdd:1c1) - "
      "deleting",
      true);
  EXPECT_EQ(e.kind, Kind::kLeft);
  EXPECT_EQ(std::string(e.guid), "110e19e:76c7bc6:6bd1ccdd:1c1");
}

TEST(Refusals, LinesThatAreNotRefusalsOrWhoseGuidIsMalformedAreNothing) {
  for (const char* line :
       {"", "SPDP ST0", "SPDP ST0 zz:1:2:3 bes 1 NEW", "SPDP ST0 1:2:3 bes 1 NEW", "Non secure remote writer 1:2",
        "Remote secure participant 123456789:1:2:3 not allowed", "send crypto tokens(1:2:3:4 --> )",
        "match_proxy_writer_with_readers(pwr f4ab41ac:bf25271c:352b8661:3c2) scanning participants tgt=3c7",
        "write_sample 9035d2b2:1d2fbf0:dfe3c9c0:803 #4804: ST0 rt/x/slave/tip_wrench"})
    EXPECT_EQ(parse_discovery(line, true).kind, Kind::kNone) << line;
  for (const RefusalReason r : {RefusalReason::kUnauthenticated, RefusalReason::kAuthentication,
                                RefusalReason::kPermissions, RefusalReason::kEndpoint})
    EXPECT_GT(std::string(to_string(r)).size(), 10u);
}

}  // namespace
}  // namespace telenano::net
