// `telenano export` through the real executable. The session file is written
// here byte by byte from docs/recording.md (not with the recorder), so the
// test also pins the documented format.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

std::uint32_t crc32(const unsigned char* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return ~c;
}

template <class T>
void put(std::vector<unsigned char>& b, std::size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof(T));
}

// Header (256 bytes) + one block of `n` 192-byte samples whose t = i ms,
// tick = i, p_DM = (i mm, 0, 0), contact = i odd.
std::filesystem::path write_documented_session(std::size_t n, bool torn) {
  const auto path = telenano::test::temp_path("cli.tnsess");
  std::vector<unsigned char> h(256, 0);
  const char magic[8] = {'T', 'N', 'S', 'E', 'S', 'S', '\0', '\1'};
  std::memcpy(h.data(), magic, 8);
  put<std::uint32_t>(h, 8, 1);
  put<std::uint32_t>(h, 12, 0x01020304u);
  put<std::uint32_t>(h, 16, 256);
  put<std::uint32_t>(h, 20, 192);
  put<std::uint32_t>(h, 24, 72);
  put<double>(h, 32, 1000.0);
  std::memcpy(h.data() + 48, "cli test", 8);
  put<std::uint32_t>(h, 252, crc32(h.data(), 252));

  std::vector<unsigned char> payload(192 * n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char* r = payload.data() + 192 * i;
    const double t = 1e-3 * static_cast<double>(i), x = 1e-3 * static_cast<double>(i);
    const std::uint64_t tick = i;
    std::memcpy(r + 0, &t, 8);
    std::memcpy(r + 8, &tick, 8);
    std::memcpy(r + 16, &x, 8);       // p_DM.x
    r[184] = static_cast<unsigned char>(i % 2);  // contact
  }
  std::vector<unsigned char> b(32, 0);
  put<std::uint32_t>(b, 0, 0x4B4C4254u);
  put<std::uint32_t>(b, 4, 1);
  put<std::uint64_t>(b, 8, 0);
  put<std::uint32_t>(b, 16, static_cast<std::uint32_t>(n));
  put<std::uint32_t>(b, 20, crc32(payload.data(), payload.size()));
  put<std::uint32_t>(b, 28, crc32(b.data(), 28));

  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(h.data()), 256);
  f.write(reinterpret_cast<const char*>(b.data()), 32);
  f.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  if (torn) f.write(reinterpret_cast<const char*>(b.data()), 20);  // a block header cut short
  return path;
}

TEST(ExportCli, CsvFromADocumentedSessionFile) {
  const auto session = write_documented_session(5, true);
  const auto out = std::filesystem::path(session).replace_extension(".csv");
  const auto r = telenano::test::run_cli(TELENANO_EXE, {"export", session.string(), "--csv", "--out", out.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["samples"], 5);
  EXPECT_EQ(doc["tail_bytes_dropped"], 20);
  std::ifstream in(out);
  std::string header, row;
  std::getline(in, header);
  for (int i = 0; i < 4; ++i) std::getline(in, row);
  EXPECT_EQ(row.rfind("0.0030000000000000001,3,0.0030000000000000001,0,0,", 0), 0u) << row;
  EXPECT_NE(row.find(",1,0,0"), std::string::npos) << row;  // contact 1, statuses 0
  std::filesystem::remove(out);
  std::filesystem::remove(std::filesystem::path(out).replace_extension(".events.csv"));
  std::filesystem::remove(session);
}

TEST(ExportCli, Hdf5DefaultOutputName) {
  const auto session = write_documented_session(3, false);
  const auto r = telenano::test::run_cli(TELENANO_EXE, {"export", session.string(), "--hdf5"});
  const auto h5 = std::filesystem::path(session).replace_extension(".h5");
  if (r.exit_code == 2 && r.err.find("without HDF5") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(h5, std::ios::binary);
  std::array<char, 8> sig{};
  in.read(sig.data(), 8);
  EXPECT_EQ(std::string(sig.data(), 8), std::string("\x89HDF\r\n\x1a\n", 8));
  std::filesystem::remove(h5);
  std::filesystem::remove(session);
}

TEST(ExportCli, BadInputExitsWith2AndNamesTheProblem) {
  auto r = telenano::test::run_cli(TELENANO_EXE, {"export", "/nonexistent.tnsess", "--csv"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent.tnsess"), std::string::npos) << r.err;
  const auto session = write_documented_session(1, false);
  r = telenano::test::run_cli(TELENANO_EXE, {"export", session.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--csv/--hdf5"), std::string::npos) << r.err;
  std::filesystem::remove(session);
}

}  // namespace
