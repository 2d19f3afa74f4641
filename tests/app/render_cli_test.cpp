// `telenano render` and `telenano bench render` through the real executable.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "samples.hpp"

namespace {

using telenano::test::CliResult;
using telenano::test::run_cli;
using telenano::test::temp_path;

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23).
std::pair<std::uint32_t, std::uint32_t> png_size(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::vector<unsigned char> b(24);
  in.read(reinterpret_cast<char*>(b.data()), 24);
  if (in.gcount() != 24 || b[1] != 'P' || b[2] != 'N' || b[3] != 'G') return {0, 0};
  auto be = [&](int i) { return (std::uint32_t{b[i]} << 24) | (b[i + 1] << 16) | (b[i + 2] << 8) | b[i + 3]; };
  return {be(16), be(20)};
}

// A render that failed because the machine has no EGL device: fail under
// CI, skip with the reason elsewhere.
#define SKIP_WITHOUT_EGL(result)                                                   \
  if ((result).exit_code == 2 && (result).err.find("EGL:") != std::string::npos) { \
    if (telenano::test::running_in_ci()) {                                         \
      FAIL() << (result).err;                                                      \
    } else {                                                                       \
      GTEST_SKIP() << "no headless OpenGL context: " << (result).err;              \
    }                                                                              \
  }

TEST(RenderCli, WritesAPngOfTheAskedSizeInBothViews) {
  for (const std::string view : {"3d", "2d"}) {
    const auto out = temp_path("shot-" + view + ".png");
    const CliResult r = run_cli(TELENANO_EXE, {"render", "--surface", "synthetic:tips,xres=64,yres=64", "--view", view,
                                               "--tip", "4.5e-6,4.5e-6,0.75e-6", "--force", "0,0,-8e-8", "--out",
                                               out.string(), "--size", "320x240", "--json"});
    SKIP_WITHOUT_EGL(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc["view"], view);
    EXPECT_EQ(doc["in_contact"], false);  // 50 nm above the 700 nm apex
    EXPECT_EQ(doc["palette"], view == "2d" ? "gray" : "gold");
    EXPECT_EQ(png_size(out), (std::pair<std::uint32_t, std::uint32_t>{320, 240}));
    std::filesystem::remove(out);
  }
}

TEST(RenderCli, ContactIsDetectedFromTheTipSphereOrForced) {
  const auto out = temp_path("contact.png");
  auto contact = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"render",
                                  "--surface",
                                  "synthetic:tips,xres=64,yres=64",
                                  "--tip",
                                  "4.5e-6,4.5e-6,0.3e-6",
                                  "--out",
                                  out.string(),
                                  "--size",
                                  "64x48",
                                  "--no-overlay",
                                  "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(TELENANO_EXE, args);
  };
  const CliResult touching = contact({});
  SKIP_WITHOUT_EGL(touching);
  ASSERT_EQ(touching.exit_code, 0) << touching.err;
  EXPECT_EQ(nlohmann::json::parse(touching.out)["in_contact"], true);  // the sphere is inside the tip cone
  const CliResult forced = contact({"--contact", "no"});
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(nlohmann::json::parse(forced.out)["in_contact"], false);
  std::filesystem::remove(out);
}

TEST(RenderCli, TheTipCanBePlacedAboveTheSurfaceAndDentIt) {
  const auto out = temp_path("dent.png");
  const CliResult r = run_cli(TELENANO_EXE, {"render", "--surface", "synthetic:rough,xres=64,yres=64", "--tip",
                                             "5e-7,5e-7,-1e-9", "--tip-above-surface", "--dent", "1e-9", "--force",
                                             "0,0,3e-8", "--out", out.string(), "--size", "64x48", "--json"});
  SKIP_WITHOUT_EGL(r);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["in_contact"], true);                      // 1 nm into the surface
  EXPECT_LT(std::abs(doc["tip"][2].get<double>()), 5e-9);  // the rough surface is about 1 nm high
  std::filesystem::remove(out);
}

TEST(RenderCli, BadInputExitsTwoWithAClearMessage) {
  const auto dir = temp_path("inputs");
  std::filesystem::create_directories(dir);
  // A Gwyddion Simple Field whose every sample is NaN, and an ASCII matrix of a single value.
  {
    std::ofstream gsf(dir / "nan.gsf", std::ios::binary);
    const std::string header = "Gwyddion Simple Field 1.0\nXRes = 2\nYRes = 2\nXReal = 1e-6\nYReal = 1e-6\n";
    gsf << header << std::string(4 - header.size() % 4, '\0');
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 4; ++i) gsf.write(reinterpret_cast<const char*>(&nan), sizeof nan);
  }
  std::ofstream(dir / "flat.txt") << "1e-9 1e-9 1e-9\n1e-9 1e-9 1e-9\n";
  const std::string out = (dir / "o.png").string();
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases{
      {{"--surface", (dir / "missing.gwy").string()}, "missing.gwy"},
      {{"--surface", "synthetic:tips,xres=16,yres=16", "--channel", "4"}, "--channel"},
      {{"--surface", (dir / "nan.gsf").string()}, "no finite value"},
      {{"--surface", (dir / "flat.txt").string() + ",xreal=1e-6,yreal=1e-6"}, "constant"},
      {{"--surface", "synthetic:tips", "--tip", "1e-6,abc,0"}, "--tip"},
      {{"--surface", "synthetic:tips", "--tip", "1e-6,1e-6,0", "--force", "1,2"}, "--force"},
      {{"--surface", "synthetic:tips", "--view", "4d"}, "--view"},
      {{"--surface", "synthetic:tips", "--size", "640"}, "--size"},
      {{"--surface", "synthetic:tips", "--palette", "rainbow"}, "palette"},
      {{"--surface", "synthetic:tips", "--contact", "maybe"}, "--contact"},
      {{"--surface", "synthetic:tips", "--camera", "10"}, "--camera"},
      {{"--surface", "synthetic:tips", "--level", "sphere"}, "--level"},
      {{"--surface", "synthetic:tips", "--dent", "1e-9"}, "--dent"},
      {{"--surface", "synthetic:tips", "--tip", "1e-6,1e-6,0", "--dent", "-1e-9"}, "--dent"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args{"render", "--out", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliResult r = run_cli(TELENANO_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << c.says << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

TEST(RenderCli, ReplacedNaNsAreReported) {
  const auto dir = temp_path("holes");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "holes.txt") << "1e-9 nan\n2e-9 3e-9\n";
  const auto out = dir / "o.png";
  const CliResult r =
      run_cli(TELENANO_EXE, {"render", "--surface", (dir / "holes.txt").string() + ",xreal=1e-6,yreal=1e-6", "--out",
                             out.string(), "--size", "64x48"});
  SKIP_WITHOUT_EGL(r);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1 non-finite samples were replaced by the mean"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(RenderCli, BenchPrintsExactlyTheIssueKeys) {
  const CliResult r = run_cli(TELENANO_EXE, {"bench", "render", "--json", "--frames", "2", "--size", "64x48"});
  SKIP_WITHOUT_EGL(r);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc.size(), 5u);
  for (const char* key : {"fps_200", "fps_1024", "fps_4096", "fps_1024_full_mesh", "patch_upload_ms"}) {
    ASSERT_TRUE(doc.contains(key)) << key;
    EXPECT_GT(doc[key].get<double>(), 0.0) << key;
  }
}

// A scene file with these objects' lines, written for one test.
std::filesystem::path scene_file(const std::string& name, const std::string& text) {
  const auto path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

TEST(RenderCli, ObjectsFromASceneFileAreDrawnAndBadOnesNamed) {
  const std::string sphere = "[[sphere]]\nx = 4e-7\ny = 5e-7\nradius = 25e-9\nmaterial = \"gold\"\n";
  const std::string rod = "[[rod]]\nx0 = 2e-7\ny0 = 2e-7\nx1 = 8e-7\ny1 = 3e-7\nradius = 8e-9\nmaterial = \"cnt\"\n";
  const auto good = scene_file("good.toml", sphere + rod);
  const auto out = temp_path("objects.png");
  const std::vector<std::string> base = {"render",     "--surface", "synthetic:rough,xres=64,yres=64",
                                         "--size",     "160x120",   "--out",
                                         out.string(), "--json",    "--objects"};
  CliResult r = run_cli(TELENANO_EXE, [&] {
    auto a = base;
    a.push_back(good.string());
    return a;
  }());
  SKIP_WITHOUT_EGL(r);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["objects"], 2);
  EXPECT_EQ(png_size(out), (std::pair<std::uint32_t, std::uint32_t>{160, 120}));

  // Overlapping, off the 1 um scan, a bad material, a misspelt key: exit 2,
  // the file, the object and the key named, no picture written.
  const std::pair<std::string, std::string> bad[] = {
      {sphere + "[[sphere]]\nx = 4.2e-7\ny = 5e-7\nradius = 25e-9\nmaterial = \"gold\"\n", "sphere 1 of 2"},
      {"[[sphere]]\nx = 4e-7\ny = 1.5e-6\nradius = 25e-9\nmaterial = \"gold\"\n", "sphere 1 of 1: y"},
      {"[[sphere]]\nx = 4e-7\ny = 5e-7\nradius = 25e-9\nmaterial = \"cheese\"\n", "sphere 1 of 1: material"},
      {"[[rod]]\nx0 = 2e-7\ny0 = 2e-7\nx1 = 8e-7\ny1 = 3e-7\nradious = 8e-9\nmaterial = \"cnt\"\n", "'radious'"},
  };
  int i = 0;
  for (const auto& [text, named] : bad) {
    std::filesystem::remove(out);
    const auto file = scene_file("bad" + std::to_string(i++) + ".toml", text);
    auto a = base;
    a.push_back(file.string());
    r = run_cli(TELENANO_EXE, a);
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "nothing half-done: " << text;
    std::filesystem::remove(file);
  }
  std::filesystem::remove(good);
}

}  // namespace
