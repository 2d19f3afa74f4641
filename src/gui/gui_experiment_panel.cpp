// The GUI's Experiments panel: choose one of the injected experiments, run
// it on the runner's thread with a progress bar and Cancel, then show its
// summary in SI units, where its files went, its figure (force.png as a GL
// texture) and a button that replays its recorded session in the view.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui_widgets.hpp"
#include "telenano/core/error.hpp"
#include "telenano/gui/gui_app.hpp"
#include "telenano/viewer/image.hpp"
#include "telenano/viewer/image_texture.hpp"

namespace telenano::gui {
namespace {

const experiment::Runner* find_experiment(const std::vector<experiment::Runner>& list, const std::string& name) {
  const auto it = std::find_if(list.begin(), list.end(), [&](const experiment::Runner& e) { return e.name == name; });
  return it == list.end() ? nullptr : &*it;
}

}  // namespace

bool GuiApp::run_experiment(const std::string& name, const std::string& config, const std::string& out) {
  const experiment::Runner* e = find_experiment(options_.experiments, name);
  if (e == nullptr) {
    std::string offered;
    for (const experiment::Runner& x : options_.experiments) offered += (offered.empty() ? "" : ", ") + x.name;
    error_ = fmt::format("experiment {}: not offered here (offered: {})", name, offered.empty() ? "none" : offered);
    return false;
  }
  if (out.empty()) {
    error_ = fmt::format("experiment {}: the output folder is empty", name);
    return false;
  }
  if (!runner_.start(*e, config, out)) {
    error_ = fmt::format("experiment {}: {} is still running; cancel it first", name, runner_.name());
    return false;
  }
  figure_.reset();
  experiment_status_.clear();
  experiment_pick_ = name;
  experiment_config_ = config;
  experiment_out_ = out;
  run_out_ = out;
  experiments_open_ = true;
  return true;
}

void GuiApp::follow_experiment() {
  if (!runner_.running()) return;
  switch (runner_.poll()) {
    case GuiExperimentRunner::State::kFinished: {
      const experiment::RunOutcome& o = *runner_.outcome();
      experiment_status_ = fmt::format("{} done: {} files in {}", runner_.name(), o.files.size(), run_out_);
      scroll_to_results_ = true;
      if (o.figure.empty()) break;
      try {
        auto texture = std::make_unique<viewer::ImageTexture>();
        texture->upload(viewer::read_png(o.figure));
        figure_ = std::move(texture);
      } catch (const Error& err) {
        error_ = err.what();
      }
      break;
    }
    case GuiExperimentRunner::State::kFailed:
      error_ = runner_.error();
      experiment_status_ = fmt::format("{} failed", runner_.name());
      break;
    case GuiExperimentRunner::State::kCancelled:
      experiment_status_ = fmt::format("{} cancelled at {:.0f} %; the files it had written are in {}", runner_.name(),
                                       100.0 * runner_.progress(), run_out_);
      break;
    default: break;
  }
}

bool GuiApp::replay_experiment() {
  const std::optional<experiment::RunOutcome>& o = runner_.outcome();
  if (runner_.state() != GuiExperimentRunner::State::kFinished || !o || o->session.empty()) {
    error_ = "replay: no finished experiment with a recorded session";
    return false;
  }
  GuiSettings s = settings_;
  s.stack = o->stack;
  s.stack.device = "replay";
  s.stack.replay_session = o->session.string();
  s.stack.session.realtime = settings_.stack.session.realtime;  // the GUI's scheduling choice, not the run's
  s.levelling = viewer::Levelling::kNone;                       // the slave touches the surface the run touched
  s.instrument_from_stack = true;  // the run's contact pair and stage gains: the slave repeats it bit for bit
  return apply(s);
}

unsigned int GuiApp::figure_texture() const noexcept { return figure_ ? figure_->id() : 0u; }
int GuiApp::figure_width() const noexcept { return figure_ ? figure_->width() : 0; }
int GuiApp::figure_height() const noexcept { return figure_ ? figure_->height() : 0; }

void GuiApp::panel_experiments() {
  const std::vector<experiment::Runner>& list = options_.experiments;
  if (find_experiment(list, experiment_pick_) == nullptr) {
    experiment_pick_ = list.front().name;
    experiment_out_ = default_experiment_out(experiment_pick_);
  }
  if (ImGui::BeginCombo("experiment", experiment_pick_.c_str())) {
    for (const experiment::Runner& e : list) {
      if (ImGui::Selectable(e.name.c_str(), e.name == experiment_pick_) && e.name != experiment_pick_) {
        // The folder follows the choice unless the user typed one.
        if (experiment_out_ == default_experiment_out(experiment_pick_))
          experiment_out_ = default_experiment_out(e.name);
        experiment_pick_ = e.name;
      }
    }
    ImGui::EndCombo();
  }
  ImGui::TextDisabled("%s", find_experiment(list, experiment_pick_)->description.c_str());
  ImGui::InputTextWithHint("config", "paper's values (configs/paper.toml)", &experiment_config_);
  ImGui::InputText("output folder", &experiment_out_);
  if (runner_.running()) {
    const double f = runner_.progress();
    ImGui::ProgressBar(static_cast<float>(f), {-1.0f, 0.0f},
                       fmt::format("{} {:.0f} %", runner_.name(), 100.0 * f).c_str());
    if (ImGui::Button("Cancel")) cancel_experiment();
  } else if (ImGui::Button("Run")) {
    run_experiment(experiment_pick_, experiment_config_, experiment_out_);
  }
  experiment_results();
}

void GuiApp::experiment_results() {
  if (scroll_to_results_) ImGui::SetScrollHereY(0.0f);  // a run just ended: its results at the column's top
  scroll_to_results_ = false;
  const std::optional<experiment::RunOutcome>& o = runner_.outcome();
  const bool done = runner_.state() == GuiExperimentRunner::State::kFinished && o;
  if (!experiment_status_.empty()) {
    if (done) ImGui::PushStyleColor(ImGuiCol_Text, kGreen);
    ImGui::TextWrapped("%s", experiment_status_.c_str());
    if (done) ImGui::PopStyleColor();
  }
  if (!done) return;
  if (ImGui::BeginTable("summary", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    for (const experiment::Quantity& q : o->summary) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(q.name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(format_quantity(q).c_str());
    }
    ImGui::EndTable();
  }
  std::string names;
  for (const std::filesystem::path& p : o->files) names += (names.empty() ? "" : ", ") + p.filename().string();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("wrote %s", names.c_str());
  ImGui::PopStyleColor();
  if (figure_) {
    // The figure at the column's width, its aspect kept.
    const float w = ImGui::GetContentRegionAvail().x;
    const float h = w * static_cast<float>(figure_->height()) / static_cast<float>(std::max(figure_->width(), 1));
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(figure_->id())), {w, h});
  }
  if (!o->session.empty()) {
    if (ImGui::Button("Replay in the view")) replay_experiment();
    ImGui::SameLine();
    ImGui::TextDisabled("%s", o->session.filename().string().c_str());
  }
}

}  // namespace telenano::gui
