// The experiment runner's thread, cancel and errors, and the SI display of
// summary values, with stand-in experiments (the experiment module's own, run
// from the panel: gui_experiment_panel_test.cpp).
#include "telenano/gui/gui_experiment.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "gui_harness.hpp"
#include "telenano/core/error.hpp"

namespace telenano::gui {
namespace {

using test::eventually;

experiment::Runner stand_in(experiment::RunFunction run) { return {"stand-in", "a test's experiment", std::move(run)}; }

// Reports progress every millisecond for up to 60 s, or until the progress
// function throws (cancel).
experiment::RunOutcome endless(const std::function<void(double)>& progress) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (int i = 0; std::chrono::steady_clock::now() < until; ++i) {
    progress(1e-4 * (i % 10000));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return {};
}

void wait_over(GuiExperimentRunner& r) {
  ASSERT_TRUE(eventually([&] { return r.poll() != GuiExperimentRunner::State::kRunning; }, [] {}));
}

TEST(GuiExperiment, QuantitiesShowWithAnSiPrefix) {
  EXPECT_EQ(format_quantity({"pull-off", -80.7e-9, "N"}), "-80.7 nN");
  EXPECT_EQ(format_quantity({"jump-off", 9.3333e-9, "m"}), "9.33 nm");
  EXPECT_EQ(format_quantity({"hand", 0.4, "N"}), "400 mN");
  EXPECT_EQ(format_quantity({"noise", 1.5e-12, "N"}), "1.50 pN");
  EXPECT_EQ(format_quantity({"far", 0.0, "N"}), "0.00 N");
  EXPECT_EQ(format_quantity({"ticks", 1234.0, ""}), "1234");
  EXPECT_EQ(default_experiment_out("touch-z"), "telenano-experiments/touch-z");
}

TEST(GuiExperimentRunner, RunsOnItsThreadAndGivesTheOutcome) {
  GuiExperimentRunner r;
  EXPECT_EQ(r.poll(), GuiExperimentRunner::State::kIdle);
  std::thread::id ran_on;
  ASSERT_TRUE(r.start(stand_in([&](const std::filesystem::path& config, const std::filesystem::path& out,
                                   const std::function<void(double)>& progress, const std::atomic<bool>&) {
                        ran_on = std::this_thread::get_id();
                        progress(0.5);
                        experiment::RunOutcome o;
                        o.summary = {{"config", 1.0, ""}, {"out", 2.0, ""}};
                        o.files = {config, out};
                        return o;
                      }),
                      "my.toml", "/tmp/out"));
  wait_over(r);
  ASSERT_EQ(r.state(), GuiExperimentRunner::State::kFinished);
  EXPECT_NE(ran_on, std::this_thread::get_id());
  EXPECT_EQ(r.progress(), 0.5);
  ASSERT_TRUE(r.outcome().has_value());
  ASSERT_EQ(r.outcome()->files.size(), 2u);
  EXPECT_EQ(r.outcome()->files[0], "my.toml");
  EXPECT_EQ(r.outcome()->files[1], "/tmp/out");
  EXPECT_EQ(r.name(), "stand-in");
}

TEST(GuiExperimentRunner, CancelStopsTheRunAtItsNextProgressReport) {
  GuiExperimentRunner r;
  const experiment::Runner e =
      stand_in([](const std::filesystem::path&, const std::filesystem::path&,
                  const std::function<void(double)>& progress, const std::atomic<bool>&) { return endless(progress); });
  ASSERT_TRUE(r.start(e, "", "/tmp/out"));
  EXPECT_FALSE(r.start(e, "", "/tmp/out")) << "one run at a time";
  EXPECT_TRUE(r.running());
  r.cancel();
  wait_over(r);
  EXPECT_EQ(r.state(), GuiExperimentRunner::State::kCancelled);
  EXPECT_FALSE(r.outcome().has_value());
  EXPECT_TRUE(r.start(e, "", "/tmp/out")) << "a new run after the cancelled one";
  r.cancel();
  wait_over(r);
}

TEST(GuiExperimentRunner, AnErrorNamesTheExperimentAndTheCause) {
  GuiExperimentRunner r;
  ASSERT_TRUE(
      r.start(stand_in([](const std::filesystem::path& config, const std::filesystem::path&,
                          const std::function<void(double)>&, const std::atomic<bool>&) -> experiment::RunOutcome {
                throw FileError(config.string(), "cannot be opened");
              }),
              "/nonexistent/paper.toml", "/tmp/out"));
  wait_over(r);
  EXPECT_EQ(r.state(), GuiExperimentRunner::State::kFailed);
  EXPECT_NE(r.error().find("experiment stand-in"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("/nonexistent/paper.toml"), std::string::npos) << r.error();
}

TEST(GuiExperimentRunner, TheDestructorCancelsAndJoinsARunStillGoing) {
  std::atomic<bool> saw_cancel{false};
  {
    GuiExperimentRunner r;
    ASSERT_TRUE(r.start(stand_in([&](const std::filesystem::path&, const std::filesystem::path&,
                                     const std::function<void(double)>& progress, const std::atomic<bool>& cancel) {
                          try {
                            return endless(progress);
                          } catch (const experiment::RunCancelled&) {
                            saw_cancel = cancel.load();
                            throw;
                          }
                        }),
                        "", "/tmp/out"));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(saw_cancel.load()) << "the run ended by itself, not cancelled";
}

}  // namespace
}  // namespace telenano::gui
