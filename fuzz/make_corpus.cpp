// Writes a small seed corpus for the fuzzers from our own generated files:
//   fuzz_make_corpus DIR   ->  DIR/<reader>/seed_*.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fixtures.hpp"
#include "telenano/net/keystore.hpp"
#include "telenano/objects/scene_file.hpp"
#include "telenano/runtime/recorder.hpp"
#include "telenano/surface/file_bytes.hpp"
#include "telenano/surface/read_png.hpp"
#include "telenano/surface/synthetic.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/surface/write_gwy.hpp"

using namespace telenano;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_corpus DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  for (const char* r :
       {"gwy", "gsf", "nanoscope", "sxm", "ascii", "png", "scene", "recording", "fixture", "permissions"})
    std::filesystem::create_directories(dir / r);
  const surface::HeightMap maps[] = {surface::make_tips({.xres = 8, .yres = 6}),
                                     surface::make_rough({.xres = 5, .yres = 7, .seed = 2}),
                                     surface::make_steps({.xres = 3, .yres = 1})};
  int i = 0;
  for (const auto& m : maps) {
    surface::write_file_bytes(dir / "gwy" / fmt::format("seed_{}.gwy", i), surface::write_gwy(std::span(&m, 1)));
    surface::write_file_bytes(dir / "gsf" / fmt::format("seed_{}.gsf", i), surface::write_gsf(m));
    double zmin = 0, zmax = 0;
    surface::write_file_bytes(dir / "png" / fmt::format("seed_{}.png", i), surface::write_png16(m, zmin, zmax));
    std::string txt = i == 0 ? "# Channel: Height\n# Width: 1.000 um\n# Height: 1.000 um\n# Value units: m\n" : "";
    for (std::size_t r = 0; r < m.yres; ++r) {
      for (std::size_t c = 0; c < m.xres; ++c) txt += fmt::format("{:.5g}{}", m.at(r, c), c + 1 < m.xres ? "\t" : "\n");
    }
    surface::write_file_bytes(dir / "ascii" / fmt::format("seed_{}.txt", i), test::to_bytes(txt));
    ++i;
  }
  std::vector<surface::HeightMap> multi(std::begin(maps), std::end(maps));
  for (std::size_t k = 0; k < multi.size(); ++k) multi[k].id = static_cast<int>(2 * k + 1);  // ids 1, 3, 5
  surface::write_file_bytes(dir / "gwy" / "seed_multi.gwy", surface::write_gwy(multi));
  surface::write_file_bytes(dir / "nanoscope" / "seed_0.000", test::nanoscope_file(2, 2, 2, {1, -2, 3, 4}));
  surface::write_file_bytes(dir / "nanoscope" / "seed_1.spm", test::nanoscope_file(3, 1, 4, {1 << 20, -5, 7}));
  surface::write_file_bytes(dir / "sxm" / "seed_down.sxm", test::sxm_file(2, 2, "down", {1, 2, 3, 4}, {5, 6, 7, 8}));
  surface::write_file_bytes(dir / "sxm" / "seed_up.sxm", test::sxm_file(1, 3, "up", {1, 2, 3}, {4, 5, 6}));
  objects::Scene scene;
  scene.spheres.push_back({Vec3(1e-6, 1.2e-6, 0.0), 25e-9, "gold"});
  scene.rods.push_back({Vec3(0.4e-6, 0.5e-6, 0.0), Vec3(0.9e-6, 0.5e-6, 0.0), 1e-9, "cnt"});
  surface::write_file_bytes(dir / "scene" / "seed_0.toml", test::to_bytes(objects::format_scene(scene)));

  // A session file with a block of each kind: samples, an event, object states.
  {
    runtime::Recorder rec(dir / "recording" / "seed_0.tnsess", runtime::RecorderParams{});
    for (std::uint64_t t = 0; t < 3; ++t) {
      runtime::LoopSample s;
      s.tick = t;
      s.t = 1e-3 * static_cast<double>(t);
      rec.push(s);
      runtime::ObjectRecord o;
      o.tick = t;
      o.id = static_cast<std::uint32_t>(t);
      o.radius = 25e-9;
      rec.push_object(o);
      runtime::FixtureRecord f;
      f.tick = t;
      f.active = control::fixture_bits::kHeight;
      rec.push_fixture(f);
    }
    rec.push_event(runtime::make_event(0.0, 0, runtime::EventCode::kNote, 1.0, "seed"));
    rec.stop();
  }
  // --fixture specs, one a line: every kind, and its options.
  surface::write_file_bytes(dir / "fixture" / "seed_0.txt",
                            test::to_bytes("height=2e-08,k=200\nline=0,0,1e-06,1e-06,compliance=0.2\n"
                                           "keep-out=1e-06,2e-06,5e-08\nkeep-out=1e-06,2e-06,1e-08,5e-08,b=0.1\n"
                                           "keep-out=object:0,margin=3e-09\nmax-force=0.8\n"));
  surface::write_file_bytes(dir / "fixture" / "seed_1.txt", test::to_bytes("force=5e-08,bandwidth=10\n"));
  // The DDS Security documents telenano keys writes (before signing).
  surface::write_file_bytes(dir / "permissions" / "seed_0.xml", test::to_bytes(net::governance_xml()));
  surface::write_file_bytes(
      dir / "permissions" / "seed_1.xml",
      test::to_bytes(net::permissions_xml(net::Role::kMaster, "CN=master", net::valid_for_days(365.0))));
  std::cout << "seed corpus written to " << dir.string() << "\n";
  return 0;
}
