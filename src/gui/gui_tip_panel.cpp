// The Tip panel (docs/gui.md, "Tip"): blind tip estimation and erosion of
// the session's scan, the newest rescan or a scan file, as `telenano tip
// estimate` and `tip erode` do them (docs/imaging.md), on the tip worker's
// thread (gui_tip.hpp); the reconstruction in the view with its uncertain
// cells washed gray; the maps written as .gsf.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui_widgets.hpp"
#include "telenano/core/error.hpp"
#include "telenano/gui/gui_app.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/viewer/surface_source.hpp"

namespace telenano::gui {
namespace {

// The overlay's cells over the reconstruction, at most this many a side: a
// quad each, drawn every frame [-].
constexpr std::size_t kTintCells = 64;

// The certainty map as the age overlay's grid: a cell "stale" (washed gray)
// when most of its pixels are uncertain.
viewer::AgeGrid uncertain_cells(const surface::HeightMap& certainty) {
  viewer::AgeGrid g;
  g.cells_x = std::min(certainty.xres, kTintCells);
  g.cells_y = std::min(certainty.yres, kTintCells);
  g.stale.assign(g.cells_x * g.cells_y, 0);
  for (std::size_t row = 0; row < g.cells_y; ++row) {
    for (std::size_t col = 0; col < g.cells_x; ++col) {
      const std::size_t r0 = row * certainty.yres / g.cells_y, r1 = (row + 1) * certainty.yres / g.cells_y;
      const std::size_t c0 = col * certainty.xres / g.cells_x, c1 = (col + 1) * certainty.xres / g.cells_x;
      std::size_t uncertain = 0;
      for (std::size_t r = r0; r < r1; ++r)
        for (std::size_t c = c0; c < c1; ++c) uncertain += certainty.at(r, c) < 0.5f ? 1 : 0;
      g.stale[row * g.cells_x + col] = 2 * uncertain > (r1 - r0) * (c1 - c0) ? 1 : 0;
    }
  }
  return g;
}

// A button that starts `job`, greyed while any job runs, with what the job
// is doing beside it while it runs (the GUI draws on meanwhile).
bool job_button(const GuiTipWorker& worker, const char* label, GuiTipWorker::Job job, const char* doing) {
  ImGui::BeginDisabled(worker.busy());
  const bool pressed = ImGui::Button(label);
  ImGui::EndDisabled();
  if (worker.running() == job) {
    ImGui::SameLine();
    ImGui::TextColored(kRed, "%s", doing);
  }
  return pressed;
}

}  // namespace

// A copy of the image the fields choose, and its name in messages; nullopt
// with error() when there is none.
std::optional<surface::HeightMap> GuiApp::tip_source(std::string& what) {
  const TipFields& f = tip_fields_;
  try {
    switch (f.source) {
      case TipSource::kScan:
        if (session_ == nullptr) {
          error_ = "Tip: no session, so no scan: open a surface or choose a file";
          return std::nullopt;
        }
        what = "the session's scan";
        return session_->scan();
      case TipSource::kRescan:
        if (const surface::HeightMap* h = newest_rescan_image()) {
          what = "the newest rescan";
          return *h;
        }
        error_ = rescans() == nullptr ? "Tip: this session cannot rescan: choose a file"
                                      : "Tip: no rescan has finished yet (the Rescan panel makes them)";
        return std::nullopt;
      case TipSource::kFile:
        if (f.file.empty()) {
          error_ = "Tip: type the path of a scan file (or a synthetic:NAME spec) to take the image from";
          return std::nullopt;
        }
        what = f.file;
        return viewer::load_display_surface(f.file, f.channel);
    }
  } catch (const Error& e) {
    error_ = fmt::format("Tip: {}", e.what());
  }
  return std::nullopt;
}

bool GuiApp::start_tip_estimate() {
  if (tip_worker_.busy()) {
    error_ = "Tip: wait for the job going to end";
    return false;
  }
  std::string what;
  std::optional<surface::HeightMap> image = tip_source(what);
  return image && tip_worker_.start_estimate(std::move(*image), tip_fields_, std::move(what));
}

bool GuiApp::start_erosion() {
  if (tip_worker_.busy()) {
    error_ = "Tip: wait for the job going to end";
    return false;
  }
  const std::optional<TipEstimate>& est = tip_worker_.estimate();
  if (!tip_fields_.erode_with_model && !est) {
    error_ = "Erode: no estimated tip yet: press \"Estimate tip\", or erode with the model tip";
    return false;
  }
  std::string what;
  std::optional<surface::HeightMap> image = tip_source(what);
  if (!image) return false;
  surface::HeightMap tip;
  std::string name = "the estimate";
  if (tip_fields_.erode_with_model) {
    try {
      tip = model_tip_for(*image, tip_fields_);
    } catch (const Error& e) {
      error_ = fmt::format("Erode: {}", e.what());
      return false;
    }
    name = fmt::format("the {:.3g} nm, {:.3g} deg model", 1e9 * tip_fields_.model_radius, tip_fields_.model_half_angle);
  } else {
    tip = est->tip;
  }
  return tip_worker_.start_erosion(std::move(*image), std::move(tip), tip_fields_.erode_with_model, std::move(name),
                                   std::move(what));
}

bool GuiApp::set_show_reconstruction(bool show) {
  const std::optional<TipErosion>& e = tip_worker_.erosion();
  try {
    if (show) {
      if (!e) {
        error_ = "Tip: no reconstruction to show: press \"Erode\" first";
        return false;
      }
      renderer_.set_surface(e->result.surface);
      show_eroded_ = true;
      uncertain_ = uncertain_cells(e->result.certainty);
    } else if (show_eroded_) {
      // Back to the session's surface as the view shows it: the scan, with
      // the picture and the dents uploaded over it all.
      show_eroded_ = false;
      scene_.age = {};
      if (session_ != nullptr) {
        const surface::HeightMap& scan = session_->scan();
        renderer_.set_surface(scan);
        shown_ = scan;
        upload_shown({0, 0, scan.yres, scan.xres});
      }
    }
  } catch (const Error& x) {
    error_ = fmt::format("Tip: the reconstruction cannot be shown: {}", x.what());
    return false;
  }
  show_objects();
  return true;
}

// Once a frame: a job that ended (an erosion goes into the view), and the
// view's overlays while it holds the reconstruction.
void GuiApp::follow_tip() {
  const GuiTipWorker::Job ended = tip_worker_.poll();
  if (ended != GuiTipWorker::Job::kNone && !tip_worker_.error().empty()) {
    error_ = tip_worker_.error();
  } else if (ended == GuiTipWorker::Job::kErode) {
    (void)set_show_reconstruction(true);
  }
  if (!show_eroded_) return;
  // The rescans' age and windows belong to the session's surface.
  scene_.rects.clear();
  if (tint_uncertain_) {
    scene_.age = uncertain_;
  } else {
    scene_.age = {};
  }
}

bool GuiApp::save_tip_results(const std::string& folder) {
  const std::optional<TipEstimate>& est = tip_worker_.estimate();
  const std::optional<TipErosion>& ero = tip_worker_.erosion();
  if (!est && !ero) {
    error_ = "Save: nothing to save yet: estimate a tip or erode first";
    return false;
  }
  if (folder.empty()) {
    error_ = "Save: type the folder to write the maps into";
    return false;
  }
  try {
    const std::filesystem::path dir(folder);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw FileError(folder, fmt::format("cannot make the folder: {}", ec.message()));
    if (!std::filesystem::is_directory(dir)) throw FileError(folder, "not a folder");
    std::vector<std::string> wrote;
    const auto write = [&](const char* name, const surface::HeightMap& map) {
      surface::write_gsf_file(dir / name, map);
      wrote.emplace_back(name);
    };
    if (est) write("tip.gsf", est->tip);
    if (ero) {
      if (ero->model) write("model-tip.gsf", ero->tip);
      write("eroded.gsf", ero->result.surface);
      write("certainty.gsf", ero->result.certainty);
    }
    tip_status_ = fmt::format("wrote {} in {}", fmt::join(wrote, ", "), folder);
    return true;
  } catch (const Error& e) {
    error_ = fmt::format("Save: {}", e.what());
  }
  return false;
}

void GuiApp::panel_tip() {
  TipFields& f = tip_fields_;
  int source = static_cast<int>(f.source);
  ImGui::RadioButton("scan##tip", &source, static_cast<int>(TipSource::kScan));
  ImGui::SameLine();
  ImGui::RadioButton("newest rescan##tip", &source, static_cast<int>(TipSource::kRescan));
  ImGui::SameLine();
  ImGui::RadioButton("a file##tip", &source, static_cast<int>(TipSource::kFile));
  f.source = static_cast<TipSource>(source);
  if (f.source == TipSource::kFile) {
    ImGui::InputText("scan file", &f.file);
    ImGui::InputInt("channel (-1: first)##tip", &f.channel);
  }
  ImGui::InputInt("tip width [px]", &f.tip_px, 2, 10);
  ImGui::Checkbox("threshold from the noise (4 x)", &f.threshold_from_noise);
  ImGui::BeginDisabled(f.threshold_from_noise);
  input_scaled("threshold [nm]", f.threshold, 1e9, "%.3f");
  ImGui::EndDisabled();

  if (job_button(tip_worker_, "Estimate tip", GuiTipWorker::Job::kEstimate, "estimating...")) start_tip_estimate();
  ImGui::Separator();
  int model = f.erode_with_model ? 1 : 0;
  ImGui::RadioButton("the estimate", &model, 0);
  ImGui::SameLine();
  ImGui::RadioButton("a model tip", &model, 1);
  f.erode_with_model = model == 1;
  if (f.erode_with_model) {
    input_scaled("model radius [nm]", f.model_radius, 1e9, "%.2f");
    input_scaled("model half angle [deg]", f.model_half_angle, 1.0, "%.1f");
  }
  if (job_button(tip_worker_, "Erode", GuiTipWorker::Job::kErode, "eroding...")) start_erosion();
  tip_results();
}

// What the last estimate and erosion found, and "Save".
void GuiApp::tip_results() {
  if (const std::optional<TipEstimate>& est = tip_worker_.estimate()) {
    ImGui::Separator();
    ImGui::TextWrapped("tip of %s: apex radius %.3g nm, half angle %.3g deg, %zu x %zu px", est->source.c_str(),
                       1e9 * est->apex.apex_radius, est->apex.half_angle_deg, est->tip.xres, est->tip.yres);
    ImGui::TextDisabled("threshold %.3g nm, %zu passes%s", 1e9 * est->threshold, est->iterations,
                        est->converged ? "" : ", not converged");
    const auto lowest = *std::min_element(est->section_nm.begin(), est->section_nm.end());
    const std::string label = fmt::format("through the apex, {:.3g} .. 0 nm", lowest);
    ImGui::PlotLines("##tip section", est->section_nm.data(), static_cast<int>(est->section_nm.size()), 0,
                     label.c_str(), lowest, 0.0f, ImVec2(-1.0f, 80.0f));
  }
  if (const std::optional<TipErosion>& ero = tip_worker_.erosion()) {
    ImGui::Separator();
    ImGui::TextWrapped("%s eroded by %s: %.1f %% of it certain", ero->source.c_str(), ero->tip_name.c_str(),
                       100.0 * ero->certain_fraction);
    bool shown = show_eroded_;
    if (ImGui::Checkbox("Show the reconstruction", &shown)) set_show_reconstruction(shown);
    ImGui::SameLine();
    ImGui::Checkbox("tint uncertain", &tint_uncertain_);
  }
  if (!tip_worker_.estimate() && !tip_worker_.erosion()) return;
  ImGui::InputText("folder##tip", &tip_fields_.out);
  if (ImGui::Button("Save##tip")) save_tip_results(tip_fields_.out);
  if (!tip_status_.empty()) ImGui::TextColored(kGreen, "%s", tip_status_.c_str());
}

}  // namespace telenano::gui
