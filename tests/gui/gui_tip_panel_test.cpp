// The Tip panel as the operator works it, in a headless ImGui frame on EGL:
// a characterizer (sharp cones) imaged by a known tip and opened as the
// session's scan gives that tip back from "Estimate tip" (its apex radius
// within 25 %, as the CLI's test); "Erode" of the image read from its file
// with that tip gives the characterizer back wherever the certainty map says
// certain, shows the reconstruction in the view and back, and "Save" writes
// the maps; the newest rescan is an image to erode too; bad input gives the
// panel's error, not a crash.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "../viewer/gl_context.hpp"
#include "gui_harness.hpp"
#include "telenano/gui/gui_app.hpp"
#include "telenano/imaging/dilation.hpp"
#include "telenano/imaging/erosion.hpp"
#include "telenano/imaging/tip_shape.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/viewer/surface_source.hpp"
#include "temp_path.hpp"

namespace telenano::gui {
namespace {

using test::eventually;
using test::GuiHarness;
using test::press;

// A TGT1-like characterizer (the CLI test's): 5 deg cones of 0.5 nm apex,
// 60 nm high at a 66 nm pitch, on 2 nm pixels; far sharper than the tip.
constexpr const char* kTipCharacterizer =
    "synthetic:tips,xres=128,yres=128,xreal=256e-9,yreal=256e-9,height=60e-9,pitch=66e-9,half_angle=0.0873,"
    "apex_radius=0.5e-9";
constexpr double kKnownRadius = 10e-9;  // [m]
constexpr double kKnownAngle = 20.0;    // [deg]

struct Imaged {
  surface::HeightMap surface;  // the characterizer
  surface::HeightMap image;    // as the known tip images it
  std::string file;            // the image as .gsf
};

// The known tip as the panel's model makes it (5 radii deep), dilating the
// characterizer into an image written to `name`.
Imaged imaged_characterizer(const std::string& name) {
  Imaged m;
  m.surface = viewer::load_display_surface(kTipCharacterizer);
  const surface::HeightMap tip =
      imaging::make_tip({kKnownRadius, kKnownAngle}, m.surface.dx(), m.surface.dy(), 5.0 * kKnownRadius);
  m.image = imaging::dilate(m.surface, tip, "characterizer");
  m.file = telenano::test::temp_path(name).string();
  surface::write_gsf_file(m.file, m.image);
  return m;
}

GuiOptions panels_only() {
  GuiOptions o;
  o.start_session = false;  // the panel's work is the GUI thread's and the worker's
  return o;
}

TEST(GuiTipPanel, EstimateFromTheSessionsScanGivesTheKnownApexRadius) {
  TELENANO_REQUIRE_GL();
  const Imaged m = imaged_characterizer("tip-panel-estimate.gsf");
  GuiSettings s = test::small_gui_settings();
  s.stack.surface = m.file;
  GuiHarness h;
  GuiApp app(s, panels_only());
  ASSERT_NE(app.stack(), nullptr) << app.error();
  TipFields& f = app.tip_fields();
  EXPECT_EQ(f.source, TipSource::kScan);
  EXPECT_EQ(f.tip_px, 21) << "the CLI's default";
  f.tip_px = 15;  // as the CLI's test: 30 nm across, no threshold on a noiseless image
  f.threshold_from_noise = false;
  f.threshold = 0.0;

  h.frame(app);          // the panel column exists
  press(h, app, "Tip");  // the header opens
  ASSERT_TRUE(job_succeeds(h, app, "Estimate tip"));
  const std::optional<TipEstimate>& est = app.tip_worker().estimate();
  ASSERT_TRUE(est.has_value());
  EXPECT_EQ(est->source, "the session's scan");
  ASSERT_EQ(est->tip.xres, 15u);
  ASSERT_EQ(est->tip.yres, 15u);
  EXPECT_EQ(est->threshold, 0.0);
  EXPECT_TRUE(est->converged);
  EXPECT_NEAR(est->apex.apex_radius, kKnownRadius, 0.25 * kKnownRadius);
  EXPECT_NEAR(est->apex.half_angle_deg, kKnownAngle, 5.0);
  // Villarrubia's bound: never below the tip that made the image (to the
  // float rounding of the 60 nm heights).
  const surface::HeightMap known =
      imaging::make_tip({kKnownRadius, kKnownAngle}, m.surface.dx(), m.surface.dy(), 5.0 * kKnownRadius, 15);
  const double ulp = 8.0 * std::numeric_limits<float>::epsilon() * 65e-9;
  for (std::size_t i = 0; i < known.data.size(); ++i) ASSERT_GE(est->tip.data[i], known.data[i] - ulp) << i;
  // The cross-section: the row through the apex in nm, 0 at the apex.
  ASSERT_EQ(est->section_nm.size(), 15u);
  for (std::size_t c = 0; c < 15; ++c) EXPECT_EQ(est->section_nm[c], static_cast<float>(1e9 * est->tip.at(7, c))) << c;
  EXPECT_EQ(est->section_nm[7], 0.0f);
  EXPECT_LT(est->section_nm.front(), -1.0f) << "the flanks fall [nm]";
  EXPECT_LT(est->section_nm.back(), -1.0f);
  std::printf("estimated apex radius %.3g nm, half angle %.3g deg, %zu passes\n", 1e9 * est->apex.apex_radius,
              est->apex.half_angle_deg, est->iterations);
}

TEST(GuiTipPanel, ErosionGivesTheSurfaceBackWhereCertainInTheViewAndSaved) {
  TELENANO_REQUIRE_GL();
  const Imaged m = imaged_characterizer("tip-panel-erode.gsf");
  GuiHarness h;
  GuiApp app(test::small_gui_settings(), panels_only());  // a 64 px scan of its own
  ASSERT_NE(app.stack(), nullptr) << app.error();
  TipFields& f = app.tip_fields();
  f.source = TipSource::kFile;
  f.file = m.file;
  f.erode_with_model = true;
  f.model_radius = kKnownRadius;
  f.model_half_angle = kKnownAngle;

  h.frame(app);
  press(h, app, "Tip");
  ASSERT_TRUE(job_succeeds(h, app, "Erode"));
  const std::optional<TipErosion>& ero = app.tip_worker().erosion();
  ASSERT_TRUE(ero.has_value());
  const surface::HeightMap& rec = ero->result.surface;
  const surface::HeightMap& cert = ero->result.certainty;
  ASSERT_EQ(rec.xres, m.surface.xres);
  ASSERT_EQ(rec.yres, m.surface.yres);
  // Where certain, the surface itself, to the float rounding of its heights;
  // never below it anywhere.
  const double ulp = 8.0 * std::numeric_limits<float>::epsilon() * 65e-9;
  std::size_t certain = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < rec.data.size(); ++i) {
    ASSERT_GE(rec.data[i], m.surface.data[i] - ulp) << i;
    if (cert.data[i] < 0.5f) continue;
    ++certain;
    worst = std::max(worst, std::abs(static_cast<double>(rec.data[i] - m.surface.data[i])));
  }
  EXPECT_LE(worst, ulp);
  EXPECT_EQ(certain, ero->result.certain);
  EXPECT_DOUBLE_EQ(ero->certain_fraction, static_cast<double>(certain) / static_cast<double>(rec.data.size()));
  EXPECT_GT(ero->certain_fraction, 0.1) << "the floor between the cones and their apexes";
  EXPECT_LT(ero->certain_fraction, 0.99) << "not the cones' flanks, which the tip never reaches";
  std::printf("%.1f %% certain, largest error there %.3g m\n", 100.0 * ero->certain_fraction, worst);

  // The view holds the reconstruction, its uncertain cells tinted; no objects over it.
  EXPECT_TRUE(app.reconstruction_shown());
  EXPECT_EQ(app.renderer().info().xres, rec.xres);
  const auto renderer_holds = [&](const surface::HeightMap& map) {
    const viewer::HeightPyramid& gpu = app.renderer().pyramid();
    double off = 0.0;
    for (std::size_t row = 0; row < map.yres; ++row)
      for (std::size_t col = 0; col < map.xres; ++col)
        off = std::max(
            off, std::abs(gpu.data(0)[(map.yres - 1 - row) * map.xres + col] -
                          static_cast<double>(static_cast<float>(map.at(row, col) - app.renderer().frame().z_ref))));
    return off;
  };
  EXPECT_LT(renderer_holds(rec), 1e-15);
  const viewer::AgeGrid& tint = app.scene().age;
  ASSERT_EQ(tint.cells_x, 64u);
  ASSERT_EQ(tint.cells_y, 64u);
  const auto washed = std::count(tint.stale.begin(), tint.stale.end(), std::uint8_t{1});
  EXPECT_GT(washed, 0);
  EXPECT_LT(washed, 64 * 64);
  EXPECT_TRUE(app.scene().objects.empty());

  // Back to the session's surface.
  press(h, app, "Show the reconstruction");
  EXPECT_FALSE(app.reconstruction_shown());
  const surface::HeightMap& scan = app.stack()->scan();
  EXPECT_EQ(app.renderer().info().xres, scan.xres);
  ASSERT_EQ(app.dents_shown(), 0u);
  EXPECT_LT(renderer_holds(scan), 1e-15);

  // "Save" writes the maps, which read back.
  const std::filesystem::path out = telenano::test::temp_path("tip-panel-out");
  std::filesystem::remove_all(out);
  f.out = out.string();
  press(h, app, "Save##tip");
  ASSERT_TRUE(app.error().empty()) << app.error();
  EXPECT_NE(app.tip_status().find("eroded.gsf"), std::string::npos) << app.tip_status();
  EXPECT_FALSE(std::filesystem::exists(out / "tip.gsf")) << "no estimate was made";
  const surface::HeightMap saved = surface::load_surface((out / "eroded.gsf").string()).channels.front();
  ASSERT_EQ(saved.data.size(), rec.data.size());
  EXPECT_EQ(saved.data, rec.data);
  const surface::HeightMap saved_cert = surface::load_surface((out / "certainty.gsf").string()).channels.front();
  EXPECT_EQ(static_cast<std::size_t>(std::count(saved_cert.data.begin(), saved_cert.data.end(), 1.0f)), certain);
  const surface::HeightMap saved_tip = surface::load_surface((out / "model-tip.gsf").string()).channels.front();
  EXPECT_EQ(saved_tip.data, ero->tip.data);
  std::filesystem::remove_all(out);
  std::filesystem::remove(m.file);
}

TEST(GuiTipPanel, TheNewestRescanIsAnImageToErode) {
  TELENANO_REQUIRE_GL();
  GuiHarness h;
  GuiApp app(test::small_gui_settings());  // its session runs: the rescan needs loop time
  ASSERT_NE(app.rescans(), nullptr) << app.error();
  runtime::RescanSettings quick;
  quick.px = 16;  // 16 lines at 32 lines/s: half a second of loop time
  quick.line_rate = 32.0;
  ASSERT_TRUE(app.set_rescan_settings(quick)) << app.error();
  h.frame(app);
  ASSERT_TRUE(app.rescan_around_tip()) << app.error();
  const runtime::SessionRescans& rescans = *app.session_rescans();
  ASSERT_TRUE(
      eventually([&] { return rescans.rescanner().rescans().size() == 1 && !rescans.busy(); }, [&] { h.frame(app); }));
  const surface::HeightMap rescan = rescans.rescanner().rescans().back().height;
  ASSERT_EQ(rescan.xres, 16u);

  TipFields& f = app.tip_fields();
  f.source = TipSource::kRescan;
  f.erode_with_model = true;
  f.model_radius = 4.0 * rescan.dx();  // a tip a few of the rescan's pixels wide
  press(h, app, "Tip");
  ASSERT_TRUE(job_succeeds(h, app, "Erode"));
  const std::optional<TipErosion>& ero = app.tip_worker().erosion();
  ASSERT_TRUE(ero.has_value());
  EXPECT_EQ(ero->source, "the newest rescan");
  // The rescan's heights, eroded by the model tip on its pixels.
  const imaging::Erosion want = imaging::erode(rescan, model_tip_for(rescan, f), "rescan");
  EXPECT_EQ(ero->result.surface.data, want.surface.data);
  EXPECT_EQ(ero->result.certain, want.certain);
  EXPECT_EQ(app.renderer().info().xres, 16u) << "the view shows the window's reconstruction";
  ASSERT_TRUE(app.set_show_reconstruction(false));
  EXPECT_EQ(app.renderer().info().xres, app.stack()->scan().xres);
}

TEST(GuiTipPanel, BadInputGivesThePanelsErrorAndNoCrash) {
  TELENANO_REQUIRE_GL();
  GuiHarness h;
  GuiApp app(test::small_gui_settings(), panels_only());
  ASSERT_NE(app.stack(), nullptr) << app.error();
  TipFields& f = app.tip_fields();
  h.frame(app);
  press(h, app, "Tip");

  // A file that is not there: named, and nothing started.
  f.source = TipSource::kFile;
  f.file = "/nonexistent/scan.gsf";
  press(h, app, "Estimate tip");
  EXPECT_NE(app.error().find("/nonexistent/scan.gsf"), std::string::npos) << app.error();
  EXPECT_FALSE(app.tip_worker().busy());
  app.clear_error();

  // A tip wider than the image: refused by the job, named by the field.
  f.file = "synthetic:rough,xres=32,yres=32,xreal=64e-9,yreal=64e-9";
  f.tip_px = 33;
  press(h, app, "Estimate tip");
  ASSERT_TRUE(tip_job_ends(h, app));
  h.frame(app);
  EXPECT_NE(app.error().find("tip width [px]"), std::string::npos) << app.error();
  EXPECT_FALSE(app.tip_worker().estimate().has_value());
  app.clear_error();

  // Eroding with an estimate there is not, or a model tip that cannot be.
  press(h, app, "Erode");
  EXPECT_NE(app.error().find("no estimated tip"), std::string::npos) << app.error();
  app.clear_error();
  f.erode_with_model = true;
  f.model_half_angle = 95.0;
  press(h, app, "Erode");
  EXPECT_NE(app.error().find("model half angle"), std::string::npos) << app.error();
  EXPECT_FALSE(app.tip_worker().busy());
  app.clear_error();

  // No rescan yet; nothing to save yet.
  f.source = TipSource::kRescan;
  EXPECT_FALSE(app.start_tip_estimate());
  EXPECT_NE(app.error().find("no rescan"), std::string::npos) << app.error();
  app.clear_error();
  EXPECT_FALSE(app.save_tip_results("anywhere"));
  EXPECT_NE(app.error().find("nothing to save"), std::string::npos) << app.error();
  app.clear_error();

  // A folder that cannot be made (under a file), after a good erosion.
  f.source = TipSource::kScan;
  f.model_half_angle = 20.0;
  ASSERT_TRUE(job_succeeds(h, app, "Erode"));
  ASSERT_TRUE(app.tip_worker().erosion().has_value());
  EXPECT_TRUE(app.reconstruction_shown());
  const std::filesystem::path file = telenano::test::temp_path("tip-panel-not-a-folder");
  surface::write_gsf_file(file, app.tip_worker().erosion()->tip);
  const std::string under = (file / "out").string();
  EXPECT_FALSE(app.save_tip_results(under));
  EXPECT_NE(app.error().find(under), std::string::npos) << app.error();
  std::filesystem::remove(file);
  h.frame(app);  // and the GUI draws on
}

}  // namespace
}  // namespace telenano::gui
