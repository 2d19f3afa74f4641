#include "telenano/objects/scene_file.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "temp_path.hpp"

namespace telenano::objects {
namespace {

// The issue's example, as a user writes it.
constexpr const char* kExample = R"(
[[sphere]]
x = 1.0e-6          # centre [m]
y = 1.2e-6
radius = 25e-9
material = "gold"

[[rod]]
x0 = 0.4e-6         # end points [m]
y0 = 0.5e-6
x1 = 0.9e-6
y1 = 0.5e-6
radius = 1.0e-9
material = "cnt"
)";

// What parse_scene throws for this text (any telenano::Error), or "".
std::string error_of(const std::string& text) {
  try {
    (void)parse_scene(text, "bad.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFile, TheExampleReadsAsWritten) {
  const Scene s = parse_scene(kExample, "example.toml");
  ASSERT_EQ(s.spheres.size(), 1u);
  ASSERT_EQ(s.rods.size(), 1u);
  EXPECT_DOUBLE_EQ(s.spheres[0].centre_S.x(), 1.0e-6);
  EXPECT_DOUBLE_EQ(s.spheres[0].centre_S.y(), 1.2e-6);
  EXPECT_DOUBLE_EQ(s.spheres[0].radius, 25e-9);
  EXPECT_EQ(s.spheres[0].material, "gold");
  EXPECT_DOUBLE_EQ(s.rods[0].end0_S.x(), 0.4e-6);
  EXPECT_DOUBLE_EQ(s.rods[0].end1_S.x(), 0.9e-6);
  EXPECT_DOUBLE_EQ(s.rods[0].end1_S.y(), 0.5e-6);
  EXPECT_DOUBLE_EQ(s.rods[0].radius, 1.0e-9);
  EXPECT_EQ(s.rods[0].material, "cnt");
  EXPECT_TRUE(parse_scene("", "empty.toml").empty());
  // Integers are numbers too.
  EXPECT_DOUBLE_EQ(
      parse_scene("[[sphere]]\nx = 1\ny = 0\nradius = 1\nmaterial = \"latex\"\n", "i.toml").spheres[0].centre_S.x(),
      1.0);
}

TEST(SceneFile, WrittenAndReadBackIsTheSameSceneBitForBit) {
  Scene s = parse_scene(kExample, "example.toml");
  s.spheres.push_back(s.spheres[0]);
  s.spheres[1].centre_S.x() = 1.0e-6 / 3.0;  // not a short decimal
  s.spheres[1].material = "silica";
  const auto path = test::temp_path("scene.toml");
  write_scene(path, s);
  const Scene back = load_scene(path);
  ASSERT_EQ(back.spheres.size(), 2u);
  ASSERT_EQ(back.rods.size(), 1u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.spheres[i].centre_S.x(), s.spheres[i].centre_S.x());
    EXPECT_EQ(back.spheres[i].centre_S.y(), s.spheres[i].centre_S.y());
    EXPECT_EQ(back.spheres[i].radius, s.spheres[i].radius);
    EXPECT_EQ(back.spheres[i].material, s.spheres[i].material);
  }
  EXPECT_EQ(back.rods[0].end0_S, s.rods[0].end0_S);
  EXPECT_EQ(back.rods[0].end1_S, s.rods[0].end1_S);
  EXPECT_EQ(format_scene(back), format_scene(s));
  std::filesystem::remove(path);
}

TEST(SceneFile, WholeNumbersAndHugeOnesRoundTrip) {
  // Integers are numbers; a huge coordinate written as %.17g has no '.' or
  // exponent, and must still read back as the same float (a fuzzer's find).
  const Scene s =
      parse_scene("[[rod]]\nx0 = 31999999e9\ny0 = 1\nx1 = 9\ny1 = 499e-07\nradius = 1\nmaterial = 'cnt'\n", "big.toml");
  ASSERT_EQ(s.rods.size(), 1u);
  EXPECT_EQ(s.rods[0].end0_S.x(), 31999999e9);
  EXPECT_EQ(s.rods[0].end0_S.y(), 1.0);
  const std::string text = format_scene(s);
  EXPECT_NE(text.find("x0 = 31999999000000000.0"), std::string::npos) << text;
  const Scene back = parse_scene(text, "big-written.toml");
  EXPECT_EQ(back.rods[0].end0_S, s.rods[0].end0_S);
  EXPECT_EQ(format_scene(back), text);
  // An integer beyond what the reader can hold is refused, not wrapped.
  EXPECT_THROW((void)parse_scene("[[sphere]]\nx = 99999999999999999999\ny = 1\nradius = 1\nmaterial = 'gold'\n",
                                 "overflow.toml"),
               FormatError);
}

TEST(SceneFile, AFailedWriteLeavesTheOldFileWhole) {
  const auto dir = test::temp_path("scene-dir");
  std::filesystem::create_directories(dir);
  const auto path = dir / "scene.toml";
  write_scene(path, parse_scene(kExample, "example.toml"));
  const std::string before = format_scene(load_scene(path));
  // A folder where the scene should go cannot be replaced by a file.
  EXPECT_THROW(write_scene(dir, Scene{}), FileError);
  EXPECT_THROW(write_scene(dir / "missing" / "x.toml", Scene{}), FileError);
  EXPECT_EQ(format_scene(load_scene(path)), before);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "scene.toml") << "no temporary file is left";
  std::filesystem::remove_all(dir);
}

TEST(SceneFile, BadFilesAreNamedWithTheObjectAndTheKey) {
  EXPECT_NE(error_of("[[sphere]]\nx = 1e-6\n").find("bad.toml: scene: sphere 1 of 1: y is missing"), std::string::npos)
      << error_of("[[sphere]]\nx = 1e-6\n");
  const std::string typo = "[[sphere]]\nx = 1e-6\ny = 1e-6\nradius = 2e-8\nmaterial = \"gold\"\nradios = 3\n";
  EXPECT_NE(error_of(typo).find("sphere 1 of 1: unknown key 'radios' (line 6)"), std::string::npos) << error_of(typo);
  EXPECT_NE(error_of("[[cube]]\nx = 1\n").find("unknown table or key 'cube'"), std::string::npos);
  EXPECT_NE(error_of("sphere = 3\n").find("'sphere' must be an array of tables"), std::string::npos);
  EXPECT_NE(error_of("[sphere]\nx = 1\n").find("'sphere' must be an array of tables"), std::string::npos);
  const std::string text_x = "[[rod]]\nx0 = \"a\"\ny0 = 0\nx1 = 1\ny1 = 0\nradius = 1e-9\nmaterial = \"cnt\"\n";
  EXPECT_NE(error_of(text_x).find("rod 1 of 1: x0 must be a number (line 2)"), std::string::npos) << error_of(text_x);
  const std::string negative = "[[sphere]]\nx = 0\ny = 0\nradius = -2e-8\nmaterial = \"gold\"\n";
  EXPECT_NE(error_of(negative).find("bad.toml: sphere 1 of 1: radius = -2e-08"), std::string::npos)
      << error_of(negative);
  const std::string metal = "[[sphere]]\nx = 0\ny = 0\nradius = 2e-8\nmaterial = \"mithril\"\n";
  EXPECT_NE(error_of(metal).find("sphere 1 of 1: material = 'mithril'"), std::string::npos) << error_of(metal);
  EXPECT_NE(error_of("[[sphere]\n").find("bad.toml: scene: line 1"), std::string::npos) << error_of("[[sphere]\n");
  EXPECT_THROW(load_scene(test::temp_path("no-such-scene.toml")), FileError);
}

TEST(SceneFile, LoadedOnASubstrateTheObjectsRestAndMustLieInIt) {
  const auto path = test::temp_path("on.toml");
  write_scene(path, parse_scene(kExample, "example.toml"));
  const Scene s = load_scene_on(path, surface::make_height_map(100, 100, 2e-6, 2e-6));
  EXPECT_NEAR(s.spheres[0].centre_S.z(), 25e-9, 1e-15);
  EXPECT_NEAR(s.rods[0].end1_S.z(), 1e-9, 1e-15);
  try {
    (void)load_scene_on(path, surface::make_height_map(100, 100, 1e-6, 1e-6));  // y = 1.2 um is off this scan
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": sphere 1 of 1: y"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace telenano::objects

namespace telenano::objects {
namespace {

constexpr const char* kBentTube = R"(
[[rod]]
x0 = 0.4e-6
y0 = 0.5e-6
x1 = 0.45e-6
y1 = 0.5e-6
radius = 15e-9
material = "cnt"

[[rod]]
x0 = 0.45e-6
y0 = 0.5e-6
x1 = 0.5e-6
y1 = 0.52e-6
radius = 15e-9
material = "cnt"
joined = true
)";

TEST(SceneFile, AJoinedRodContinuesTheRodBeforeAndRoundTrips) {
  const Scene s = parse_scene(kBentTube, "bent.toml");
  ASSERT_EQ(s.rods.size(), 2u);
  EXPECT_FALSE(s.rods[0].joined);
  EXPECT_TRUE(s.rods[1].joined);
  const Scene back = parse_scene(format_scene(s), "bent-written.toml");
  ASSERT_EQ(back.rods.size(), 2u);
  EXPECT_TRUE(back.rods[1].joined);
  EXPECT_EQ(back.rods[1].end0_S, s.rods[1].end0_S);
  // Joined rods touch at their joint by design: not an overlap.
  const surface::HeightMap flat = surface::make_height_map(100, 100, 1e-6, 1e-6);
  Scene rested = s;
  EXPECT_NO_THROW(rest_on(rested, flat, "bent.toml"));
  EXPECT_EQ(rested.rods[1].end0_S, rested.rods[0].end1_S);
}

TEST(SceneFile, AJoinedRodThatDoesNotContinueTheOneBeforeIsRefusedNamingIt) {
  // kBentTube with its last `from` replaced by `to` gives an error naming `expected`.
  const auto refused = [](const std::string& from, const std::string& to, const std::string& expected) {
    std::string text = kBentTube;
    text.replace(text.rfind(from), from.size(), to);
    const std::string e = error_of(text);
    EXPECT_NE(e.find(expected), std::string::npos) << from << " -> " << to << ": " << e;
  };
  refused("material = \"cnt\"\n\n", "material = \"cnt\"\njoined = true\n\n", "rod 1 of 2: joined");
  refused("x0 = 0.45e-6", "x0 = 0.46e-6", "rod 2 of 2: joined");
  refused("radius = 15e-9", "radius = 16e-9", "rod 2 of 2: joined");
  refused("joined = true", "joined = 1", "joined must be true or false");
}

}  // namespace
}  // namespace telenano::objects
