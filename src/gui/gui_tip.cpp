#include "telenano/gui/gui_tip.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <initializer_list>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/imaging/tip_shape.hpp"

namespace telenano::gui {
namespace {

// The library's parameter names as the panel labels its fields, so that a
// message names what the operator typed.
using Names = std::initializer_list<std::pair<std::string_view, std::string_view>>;

[[noreturn]] void rethrow_as(const InvalidParameter& e, Names names) {
  for (const auto& [library, panel] : names)
    if (e.parameter() == library) throw e.renamed(panel);
  throw e;
}

// Runs `job` into an Outcome, its failure as the message the panel shows
// (`button` says which button it came from).
template <typename Job>
GuiTipWorker::Outcome guarded(const char* button, Job&& job) {
  try {
    return job();
  } catch (const Error& e) {
    return {std::nullopt, std::nullopt, fmt::format("{}: {}", button, e.what())};
  } catch (const std::exception& e) {
    return {std::nullopt, std::nullopt, fmt::format("{}: internal error: {}", button, e.what())};
  }
}

TipEstimate estimate_of(const surface::HeightMap& image, std::size_t tip_px, std::optional<double> threshold,
                        const std::string& what) {
  TipEstimate out;
  out.source = what;
  // Villarrubia's threshold must pass the noise's extremes over the image,
  // or noise carves the tip; the CLI's default (docs/imaging.md).
  out.threshold = threshold ? *threshold : 4.0 * imaging::image_noise(image, what);
  imaging::BlindTip est;
  try {
    est = imaging::estimate_tip(image, {tip_px, out.threshold, 50}, what);
  } catch (const InvalidParameter& e) {
    rethrow_as(e, {{"blind_tip.tip_px", "tip width [px]"}, {"blind_tip.threshold", "threshold [m]"}});
  }
  out.apex = imaging::fit_tip_apex(est.tip, "the estimate");
  out.iterations = est.iterations;
  out.converged = est.converged;
  const surface::HeightMap& tip = est.tip;
  out.section_nm.reserve(tip.xres);
  for (std::size_t c = 0; c < tip.xres; ++c)
    out.section_nm.push_back(static_cast<float>(1e9 * tip.at(tip.yres / 2, c)));
  out.tip = std::move(est.tip);
  return out;
}

}  // namespace

GuiTipWorker::~GuiTipWorker() {
  if (future_.valid()) future_.wait();
}

bool GuiTipWorker::start_estimate(surface::HeightMap image, const TipFields& fields, std::string what) {
  if (busy()) return false;
  const auto tip_px = static_cast<std::size_t>(std::max(fields.tip_px, 0));  // a negative width is refused as < 3
  const std::optional<double> threshold =
      fields.threshold_from_noise ? std::nullopt : std::optional<double>(fields.threshold);
  future_ = std::async(std::launch::async, [image = std::move(image), tip_px, threshold, what = std::move(what)] {
    return guarded("Estimate tip", [&] { return Outcome{estimate_of(image, tip_px, threshold, what), {}, {}}; });
  });
  job_ = Job::kEstimate;
  return true;
}

bool GuiTipWorker::start_erosion(surface::HeightMap image, surface::HeightMap tip, bool model, std::string tip_name,
                                 std::string what) {
  if (busy()) return false;
  future_ = std::async(std::launch::async, [image = std::move(image), tip = std::move(tip), model,
                                            tip_name = std::move(tip_name), what = std::move(what)] {
    return guarded("Erode", [&] {
      TipErosion e{what, tip_name, model, tip, imaging::erode(image, tip, what), 0.0};
      e.certain_fraction = static_cast<double>(e.result.certain) / static_cast<double>(image.data.size());
      return Outcome{{}, std::move(e), {}};
    });
  });
  job_ = Job::kErode;
  return true;
}

GuiTipWorker::Job GuiTipWorker::poll() {
  if (job_ == Job::kNone || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return Job::kNone;
  Outcome o = future_.get();
  const Job ended = std::exchange(job_, Job::kNone);
  error_ = std::move(o.error);
  if (o.estimate) estimate_ = std::move(o.estimate);
  if (o.erosion) erosion_ = std::move(o.erosion);
  return ended;
}

surface::HeightMap model_tip_for(const surface::HeightMap& image, const TipFields& f) {
  try {
    return imaging::make_tip({f.model_radius, f.model_half_angle}, image.dx(), image.dy(), 5.0 * f.model_radius);
  } catch (const InvalidParameter& e) {
    rethrow_as(e, {{"tip.apex_radius", "model radius [m]"},
                   {"tip.depth", "model radius [m]"},
                   {"tip.half_angle_deg", "model half angle [deg]"}});
  }
}

}  // namespace telenano::gui
