// The GUI's Experiments panel inside a headless ImGui frame on EGL, the
// session's haptic thread running beside the run: with stand-in experiments,
// then with the experiment module's runners against the same experiments run
// headless (the same numbers, the same files, the figure in a texture, and
// the replay of the recorded session through the GUI's stack).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include "../viewer/gl_context.hpp"
#include "gui_harness.hpp"
#include "run_cli.hpp"
#include "telenano/core/error.hpp"
#include "telenano/experiment/deform_sequence.hpp"
#include "telenano/experiment/runners.hpp"
#include "telenano/experiment/touch.hpp"
#include "telenano/gui/gui_app.hpp"
#include "telenano/runtime/recorder_reader.hpp"

namespace telenano::gui {
namespace {

using test::eventually;
using test::GuiHarness;

// A magenta figure of 400 x 300 px: nothing else in the GUI has that colour.
experiment::RunOutcome write_figure(const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  viewer::RgbaImage img;
  img.width = 400;
  img.height = 300;
  img.pixels.resize(400 * 300 * 4);
  for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
    img.pixels[i] = 255;
    img.pixels[i + 1] = 0;
    img.pixels[i + 2] = 255;
    img.pixels[i + 3] = 255;
  }
  experiment::RunOutcome o;
  o.figure = out / "force.png";
  viewer::write_png(o.figure, img);
  o.files = {o.figure};
  o.summary = {{"pull-off", -80.7e-9, "N"}};
  return o;
}

GuiOptions stand_ins() {
  GuiOptions o;
  o.experiments = {{"figure", "writes a figure",
                    [](const std::filesystem::path&, const std::filesystem::path& out,
                       const std::function<void(double)>& progress, const std::atomic<bool>&) {
                      progress(0.5);
                      return write_figure(out);
                    }},
                   {"broken", "its config cannot be read",
                    [](const std::filesystem::path& config, const std::filesystem::path&,
                       const std::function<void(double)>&, const std::atomic<bool>&) -> experiment::RunOutcome {
                      throw FileError(config.string(), "cannot be opened");
                    }},
                   {"endless", "runs until cancelled",
                    [](const std::filesystem::path&, const std::filesystem::path&,
                       const std::function<void(double)>& progress, const std::atomic<bool>& cancel) {
                      for (int i = 0; i < 60000 && !cancel.load(); ++i) {
                        progress(0.25);
                        std::this_thread::sleep_for(std::chrono::milliseconds(1));
                      }
                      progress(0.25);  // throws once cancelled
                      return experiment::RunOutcome{};
                    }}};
  return o;
}

bool over(GuiApp& app) { return !app.experiment_runner().running(); }

TEST(GuiExperimentPanel, ARunShowsItsSummaryAndItsFigure) {
  TELENANO_REQUIRE_GL();
  GuiHarness h;
  GuiApp app(test::small_gui_settings(), stand_ins());
  ASSERT_NE(app.stack(), nullptr) << app.error();
  const auto out = ::telenano::test::temp_path("panel-figure");
  ASSERT_TRUE(app.run_experiment("figure", "", out.string())) << app.error();
  viewer::RgbaImage img;
  ASSERT_TRUE(eventually([&] { return over(app); }, [&] { img = h.frame(app); }));
  for (int i = 0; i < 3; ++i) img = h.frame(app);  // the column scrolls to the results, then draws them
  EXPECT_EQ(app.experiment_runner().state(), GuiExperimentRunner::State::kFinished);
  EXPECT_TRUE(app.error().empty()) << app.error();
  EXPECT_NE(app.experiment_status().find(out.string()), std::string::npos) << app.experiment_status();
  // The PNG went into a GL texture of its size ...
  EXPECT_EQ(app.figure_width(), 400);
  EXPECT_EQ(app.figure_height(), 300);
  ASSERT_NE(app.figure_texture(), 0u);
  GLint w = 0, h_px = 0;
  glBindTexture(GL_TEXTURE_2D, app.figure_texture());
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h_px);
  glBindTexture(GL_TEXTURE_2D, 0);
  EXPECT_EQ(w, 400);
  EXPECT_EQ(h_px, 300);
  // ... drawn in the panel column (left of the view) at about its width, aspect kept.
  const ViewRect v = view_rect(test::kGuiWidth, test::kGuiHeight);
  int magenta = 0;
  for (int y = 0; y < test::kGuiHeight; ++y)
    for (int x = 0; x < static_cast<int>(v.x); ++x) {
      const viewer::Rgb8 c = img.at(x, y);
      magenta += c.r > 240 && c.g < 15 && c.b > 240 ? 1 : 0;
    }
  EXPECT_GT(magenta, 300 * 220) << "the figure is not in the column";
  EXPECT_LT(magenta, 380 * 290);
  std::filesystem::remove_all(out);
}

TEST(GuiExperimentPanel, AFailedRunIsTheGuisErrorAndTheSessionKeepsRunning) {
  TELENANO_REQUIRE_GL();
  GuiHarness h;
  GuiApp app(test::small_gui_settings(), stand_ins());
  runtime::TeleopStack* running = app.stack();
  ASSERT_NE(running, nullptr) << app.error();
  ASSERT_TRUE(app.run_experiment("broken", "/nonexistent/paper.toml", "/tmp/unused"));
  ASSERT_TRUE(eventually([&] { return over(app); }, [&] { h.frame(app); }));
  h.frame(app);
  EXPECT_EQ(app.experiment_runner().state(), GuiExperimentRunner::State::kFailed);
  EXPECT_NE(app.error().find("/nonexistent/paper.toml"), std::string::npos) << app.error();
  EXPECT_EQ(app.stack(), running);
  EXPECT_EQ(app.figure_texture(), 0u);
  const std::uint64_t ticks = running->session().ticks();
  EXPECT_TRUE(eventually([&] { return running->session().ticks() > ticks + 50; }, [&] { h.frame(app); }));
  // Nothing to replay; an unknown name or an empty folder is refused before a thread starts.
  EXPECT_FALSE(app.replay_experiment());
  EXPECT_NE(app.error().find("replay"), std::string::npos) << app.error();
  EXPECT_FALSE(app.run_experiment("touch-q", "", "/tmp/unused"));
  EXPECT_NE(app.error().find("touch-q"), std::string::npos) << app.error();
  EXPECT_NE(app.error().find("figure, broken, endless"), std::string::npos) << app.error();
  EXPECT_FALSE(app.run_experiment("figure", "", ""));
  EXPECT_EQ(app.stack(), running);
}

TEST(GuiExperimentPanel, CancelEndsTheRunAndSaysSo) {
  TELENANO_REQUIRE_GL();
  GuiHarness h;
  GuiApp app(test::small_gui_settings(), stand_ins());
  const auto out = ::telenano::test::temp_path("panel-endless");
  ASSERT_TRUE(app.run_experiment("endless", "", out.string()));
  ASSERT_TRUE(eventually([&] { return app.experiment_runner().progress() > 0.2; }, [&] { h.frame(app); }));
  h.frame(app);  // the progress bar and Cancel are drawn
  EXPECT_TRUE(app.experiment_runner().running());
  EXPECT_FALSE(app.run_experiment("figure", "", out.string())) << "one run at a time";
  EXPECT_NE(app.error().find("endless is still running"), std::string::npos) << app.error();
  app.cancel_experiment();
  ASSERT_TRUE(eventually([&] { return over(app); }, [&] { h.frame(app); }));
  EXPECT_EQ(app.experiment_runner().state(), GuiExperimentRunner::State::kCancelled);
  EXPECT_NE(app.experiment_status().find("endless cancelled at 25 %"), std::string::npos) << app.experiment_status();
  EXPECT_FALSE(app.experiment_runner().outcome().has_value());
}

// The experiment module's runners, from the panel.

namespace fs = std::filesystem;

// touch-z reduced as in touch_test.cpp: a 128 px Fig. 5 surface and a 1 s
// approach, 0.2 s hold, 1 s retract (the same 30 nm of tip travel). The
// sample is a stiffer silicon than the GUI's material table holds (E = 180
// GPa against 169), so that a replay on the GUI's own materials would differ.
fs::path reduced_config() {
  const fs::path p = ::telenano::test::temp_path("gui-reduced.toml");
  std::ofstream f(p);
  f << "[surface]\nspec = \"synthetic:tips,xres=128,yres=128\"\n"
       "[sample]\nyoungs_modulus = 180e9\n"
       "[master]\napproach_time = 1.0\nhold_time = 0.2\nretract_time = 1.0\n";
  return p;
}

GuiOptions with_experiments() {
  GuiOptions o;
  o.experiments = experiment::runners();
  return o;
}

// A run is seconds of simulated loop stepped as fast as the machine goes;
// the guard only stops a hang (a loaded machine under ASan is slow).
constexpr std::chrono::seconds kRunGuard{240};

// The GUI with the experiment module's runners, drawn frame by frame.
struct Gui {
  GuiHarness h;
  GuiApp app{test::small_gui_settings(), with_experiments()};

  // Frames until the run started last is over; its state then.
  GuiExperimentRunner::State finish() {
    const bool ended = eventually([&] { return !app.experiment_runner().running(); }, [&] { h.frame(app); }, kRunGuard);
    h.frame(app);
    return ended ? app.experiment_runner().state() : GuiExperimentRunner::State::kRunning;
  }
  GuiExperimentRunner::State run(const std::string& name, const fs::path& config, const fs::path& out) {
    if (!app.run_experiment(name, config.string(), out.string())) return GuiExperimentRunner::State::kIdle;
    return finish();
  }
};

const experiment::Quantity& quantity(const experiment::RunOutcome& o, const std::string& name) {
  for (const experiment::Quantity& q : o.summary)
    if (q.name == name) return q;
  throw Error("no summary value " + name);
}

TEST(GuiRunners, TouchZFromThePanelEqualsTheHeadlessRunAndReplaysInTheView) {
  TELENANO_REQUIRE_GL();
  const fs::path config = reduced_config();
  const fs::path out = ::telenano::test::temp_path("gui-touch-z");
  Gui gui;
  GuiApp& app = gui.app;
  GuiHarness& h = gui.h;
  runtime::TeleopStack* live = app.stack();
  ASSERT_NE(live, nullptr) << app.error();
  const std::uint64_t ticks_before = live->session().ticks();
  ASSERT_EQ(gui.run("touch-z", config, out), GuiExperimentRunner::State::kFinished) << app.error();
  EXPECT_TRUE(app.error().empty()) << app.error();
  EXPECT_EQ(app.stack(), live) << "the GUI's session is left alone by a run";
  EXPECT_GT(live->session().ticks(), ticks_before) << "and kept ticking beside it";
  const std::uint64_t ticks_after = live->session().ticks();
  EXPECT_TRUE(eventually([&] { return live->session().ticks() > ticks_after + 50; }, [&] { h.frame(app); }))
      << "and ticks on";

  // The numbers shown are the headless run's: the run is deterministic.
  const experiment::TouchZResult headless = experiment::run_touch_z(experiment::load_config(config), {});
  const experiment::RunOutcome& o = *app.experiment_runner().outcome();
  const experiment::Quantity& pull_off = quantity(o, "pull-off");
  EXPECT_EQ(pull_off.unit, "N");
  EXPECT_NEAR(pull_off.value, headless.pull_off_N, 1e-12 * std::abs(headless.pull_off_N));
  EXPECT_NEAR(pull_off.value, -80e-9, 0.15 * 80e-9);  // the silicon pair's pull-off
  char shown[32];
  std::snprintf(shown, sizeof shown, "%.1f nN", 1e9 * headless.pull_off_N);
  EXPECT_EQ(format_quantity(pull_off), shown);
  EXPECT_NEAR(quantity(o, "max repulsive").value, headless.max_repulsive_N, 1e-12 * headless.max_repulsive_N);
  EXPECT_EQ(quantity(o, "jump-off separation").value, headless.jump_off_separation_m);
  EXPECT_EQ(quantity(o, "ticks in contact").value, static_cast<double>(headless.contact_ticks));

  // Its files, and force.png (PLplot's 1000 x 750) in a texture of its size.
  for (const char* f : {"trace.csv", "summary.json", "force.png", "session.tnrec"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_NE(std::find(o.files.begin(), o.files.end(), out / f), o.files.end()) << f;
  }
  EXPECT_NE(app.figure_texture(), 0u);
  EXPECT_EQ(app.figure_width(), 1000);
  EXPECT_EQ(app.figure_height(), 750);

  // Replay: the GUI's stack rebuilt with the replay device over the run's
  // session and instrument; the slave repeats the run tick for tick.
  ASSERT_TRUE(app.replay_experiment()) << app.error();
  ASSERT_NE(app.stack(), nullptr);
  const runtime::StackConfig& c = app.stack()->config();
  EXPECT_EQ(c.device, "replay");
  EXPECT_EQ(c.replay_session, (out / "session.tnrec").string());
  EXPECT_EQ(c.surface, "synthetic:tips,xres=128,yres=128");
  EXPECT_EQ(app.stack()->virtual_device(), nullptr);
  const double rate = c.session.rate_hz;
  const double end = headless.trace.back().t;
  std::size_t compared = 0, contact_frames = 0;
  double worst = 0.0;
  auto compare = [&] {
    h.frame(app);
    const runtime::SessionSnapshot s = app.stack()->session().latest();
    const auto i = static_cast<std::ptrdiff_t>(std::llround(s.t * rate)) - 1;
    for (std::ptrdiff_t k = std::max<std::ptrdiff_t>(0, i - 1);
         k <= i + 1 && k < static_cast<std::ptrdiff_t>(headless.trace.size()); ++k) {
      const experiment::TraceRow& row = headless.trace[static_cast<std::size_t>(k)];
      if (row.t != s.t) continue;
      worst = std::max(worst, (s.sensed.f_T_S - row.f_T_S).norm() + (s.sensed.p_ST - row.p_ST).norm());
      ++compared;
    }
    contact_frames += app.scene().tip.in_contact ? 1 : 0;
  };
  ASSERT_TRUE(eventually([&] { return app.stack()->session().latest().t >= end; }, compare, kRunGuard));
  EXPECT_EQ(worst, 0.0) << "the replay differs from the run";
  // (how many frames land on the replay depends on the frame rate)
  EXPECT_GT(compared, 0u);
  EXPECT_GT(contact_frames, 0u) << "the view never showed the tip in contact";
  RecordProperty("pull_off_nN", std::to_string(1e9 * pull_off.value));
  RecordProperty("replay_frames_compared", static_cast<int>(compared));
  // The live plot takes one snapshot per GUI frame: it shows the attraction
  // of the retract, never more than the run's pull-off; how close to it the
  // frame nearest the jump-off comes depends on the frame rate (a frame every
  // 0.3 s under the sanitizers lands up to ~30 nN short).
  const double plot_min_nN = app.plots().fz_nN.range().first;
  EXPECT_LT(plot_min_nN, -1.0) << "the attraction in the live plot [nN]";
  EXPECT_GE(plot_min_nN, 1e9 * pull_off.value - 1e-6) << "the live plot [nN] beyond the run's pull-off";
  fs::remove_all(out);
  fs::remove(config);
}

TEST(GuiRunners, TouchXyFromThePanelEqualsTheHeadlessRunAndReplaysFromItsStart) {
  TELENANO_REQUIRE_GL();
  const fs::path config = ::telenano::test::temp_path("gui-xy.toml");
  {
    std::ofstream f(config);  // as touch_test.cpp reduces it: a 2 s out-and-back on a 128 px surface
    f << "[surface]\nspec = \"synthetic:tips,xres=128,yres=128\"\n[touch_xy]\nperiod = 2.0\n";
  }
  const fs::path out = ::telenano::test::temp_path("gui-touch-xy");
  Gui gui;
  ASSERT_EQ(gui.run("touch-xy", config, out), GuiExperimentRunner::State::kFinished) << gui.app.error();
  const experiment::TouchXyResult headless = experiment::run_touch_xy(experiment::load_config(config), {});
  const experiment::RunOutcome& o = *gui.app.experiment_runner().outcome();
  EXPECT_EQ(quantity(o, "Fx min").value, headless.fx_min_N);
  EXPECT_EQ(quantity(o, "Fx max").value, headless.fx_max_N);
  EXPECT_EQ(quantity(o, "Fz max").value, headless.fz_max_N);
  EXPECT_LT(quantity(o, "Fx min").value, -50e-9);  // the flank pushes back
  EXPECT_EQ(gui.app.figure_width(), 1000);
  // The replay starts where the run put the tip, beside the feature, not over the highest pixel.
  ASSERT_TRUE(gui.app.replay_experiment()) << gui.app.error();
  const runtime::StackConfig& c = gui.app.stack()->config();
  EXPECT_EQ(c.device, "replay");
  EXPECT_EQ(c.start, runtime::StartPoint::kGiven);
  EXPECT_EQ(c.start_xyz, headless.start_S);
  fs::remove_all(out);
  fs::remove(config);
}

TEST(GuiRunners, ABadConfigOrFolderIsTheGuisErrorAndTheSessionKeepsRunning) {
  TELENANO_REQUIRE_GL();
  Gui gui;
  GuiApp& app = gui.app;
  runtime::TeleopStack* live = app.stack();
  ASSERT_NE(live, nullptr) << app.error();
  EXPECT_EQ(gui.run("touch-z", "/nonexistent/paper.toml", ::telenano::test::temp_path("gui-unused")),
            GuiExperimentRunner::State::kFailed);
  EXPECT_NE(app.error().find("/nonexistent/paper.toml"), std::string::npos) << app.error();
  EXPECT_NE(app.error().find("experiment touch-z"), std::string::npos) << app.error();
  app.clear_error();
  EXPECT_EQ(gui.run("touch-z", "", "/proc/telenano-no-such-folder"),
            GuiExperimentRunner::State::kFailed);  // not creatable
  EXPECT_NE(app.error().find("/proc/telenano-no-such-folder"), std::string::npos) << app.error();
  EXPECT_EQ(app.stack(), live);
  const std::uint64_t ticks = live->session().ticks();
  EXPECT_TRUE(eventually([&] { return live->session().ticks() > ticks + 50; }, [&] { gui.h.frame(app); }));
  EXPECT_FALSE(app.replay_experiment()) << "nothing to replay";
  EXPECT_EQ(app.stack(), live);
}

TEST(GuiRunners, ACancelledTouchZLeavesAReadableSessionFile) {
  TELENANO_REQUIRE_GL();
  const fs::path config = reduced_config();
  const fs::path out = ::telenano::test::temp_path("gui-cancel");
  Gui gui;
  ASSERT_TRUE(gui.app.run_experiment("touch-z", config.string(), out.string())) << gui.app.error();
  // Cancelled at once: the run stops at its first progress report, after its first tick.
  gui.app.cancel_experiment();
  ASSERT_EQ(gui.finish(), GuiExperimentRunner::State::kCancelled);
  EXPECT_TRUE(gui.app.error().empty()) << gui.app.error();
  EXPECT_NE(gui.app.experiment_status().find("touch-z cancelled"), std::string::npos) << gui.app.experiment_status();
  // The recorder was let go and closed: what it holds reads back, a tick of the 2201.
  const runtime::Recording r = runtime::read_recording(out / "session.tnrec");
  EXPECT_LE(r.samples.size(), 1u);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(out);
  fs::remove(config);
}

TEST(GuiRunners, DeformSequenceRendersBesideTheGuisFramesWithTheHeadlessNumbers) {
  TELENANO_REQUIRE_GL();
  const fs::path out = ::telenano::test::temp_path("gui-deform");
  Gui gui;
  GuiApp& app = gui.app;
  // The run draws its stills' overlay with ImGui on its thread while the GUI draws its frames.
  ASSERT_EQ(gui.run("deform-sequence", "", out), GuiExperimentRunner::State::kFinished) << app.error();
  const experiment::RunOutcome& o = *app.experiment_runner().outcome();
  const experiment::DeformSequenceResult headless =
      experiment::run_deform_sequence(experiment::paper_config(), {}, {}, false);
  for (const experiment::SequenceFrame& f : headless.frames) {
    EXPECT_EQ(quantity(o, f.name + ": Fz").value, f.f_T_S.z()) << f.name;
    EXPECT_EQ(quantity(o, f.name + ": dent").value, f.dent) << f.name;
  }
  EXPECT_GT(quantity(o, "harder: dent").value, 3e-9);  // polystyrene under about 240 nN
  ASSERT_EQ(o.files.size(), 5u);
  for (const fs::path& f : o.files) EXPECT_TRUE(fs::exists(f)) << f;
  EXPECT_EQ(app.figure_width(), 1600);  // the 2 x 2 contact sheet of 800 x 600 frames
  EXPECT_EQ(app.figure_height(), 1200);
  EXPECT_TRUE(o.session.empty());
  EXPECT_FALSE(app.replay_experiment()) << "no session recorded to replay";
  fs::remove_all(out);
}

}  // namespace
}  // namespace telenano::gui
