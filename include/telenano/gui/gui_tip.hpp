// The Tip panel's work (docs/gui.md, "Tip"): blind tip estimation and
// erosion (imaging/blind_tip.hpp, erosion.hpp; Villarrubia, J. Res. NIST
// 102:425, 1997) of the image the panel chose, as `telenano tip estimate`
// and `tip erode` do them, one job at a time on a background thread that
// the GUI thread polls once a frame.
//
// Threads: a job works on copies of its image and tip and touches neither
// the session, the GL context nor ImGui. Everything else here is the GUI
// thread's. The destructor waits for a job still going (a blind estimate of
// a 512 px image takes seconds; there is no stopping one halfway).
#pragma once

#include <cstddef>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "telenano/imaging/blind_tip.hpp"
#include "telenano/imaging/erosion.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::gui {

// The image the panel works on.
enum class TipSource {
  kScan,    // the scan the session touches
  kRescan,  // the newest finished rescan's height image (the Rescan panel's)
  kFile,    // a surface spec the user types: file path[,key=value...] or synthetic:NAME
};

// What the panel's fields hold, with the CLI's defaults (src/app/cmd_tip.cpp).
struct TipFields {
  TipSource source = TipSource::kScan;
  std::string file;  // kFile's spec
  int channel = -1;  // its channel id (-1: the first)
  int tip_px = 21;   // the estimate's width [px]: odd, >= 3, at most the image's
  // Villarrubia's noise threshold: 4 x the image's noise (imaging::image_noise),
  // as the CLI takes it by default, or `threshold` [m].
  bool threshold_from_noise = true;
  double threshold = 0.0;  // [m], >= 0
  // "Erode" with the model tip (a sphere-capped cone, as `tip model` makes
  // it, 5 radii deep) instead of the estimate.
  bool erode_with_model = false;
  double model_radius = 10e-9;       // [m]
  double model_half_angle = 20.0;    // [deg]
  std::string out = "telenano-tip";  // the folder "Save" writes into
};

// A finished estimate, as the panel shows it.
struct TipEstimate {
  std::string source;      // what it was estimated from ("the session's scan", a rescan, the file)
  surface::HeightMap tip;  // the tip map on the image's pixels, apex 0 at the centre [m]
  imaging::TipApex apex;   // apex radius [m] and half angle [deg] (sphere and flank fits)
  double threshold = 0.0;  // the threshold used [m]
  std::size_t iterations = 0;
  bool converged = false;
  std::vector<float> section_nm;  // the tip's row through the apex, left to right [nm]
};

// A finished erosion.
struct TipErosion {
  std::string source;             // what was eroded
  std::string tip_name;           // "the estimate" or the model's radius and angle
  bool model = false;             // the tip was the model tip, not the estimate
  surface::HeightMap tip;         // the tip it used
  imaging::Erosion result;        // the reconstruction and its certainty map
  double certain_fraction = 0.0;  // certain pixels over all [-]
};

// One job at a time. start_*() hand it copies; poll() collects it once it
// is over, keeping the last estimate and the last erosion.
class GuiTipWorker {
 public:
  enum class Job { kNone, kEstimate, kErode };
  // What a job hands back: its result, or the message of its failure.
  struct Outcome {
    std::optional<TipEstimate> estimate;
    std::optional<TipErosion> erosion;
    std::string error;
  };

  GuiTipWorker() = default;
  ~GuiTipWorker();
  GuiTipWorker(const GuiTipWorker&) = delete;
  GuiTipWorker& operator=(const GuiTipWorker&) = delete;

  // Blind estimation of `image` (called `what` in messages) with the
  // fields' tip_px and threshold, 50 passes at most as the CLI. False
  // (nothing started) while a job is going.
  bool start_estimate(surface::HeightMap image, const TipFields& fields, std::string what);
  // Erosion of `image` by `tip` (named `tip_name` in the panel; `model`:
  // the model tip, not the estimate).
  bool start_erosion(surface::HeightMap image, surface::HeightMap tip, bool model, std::string tip_name,
                     std::string what);

  // Collects a finished job; returns the job that just ended (kNone while
  // one runs or none was started). Its failure, if any, is in error().
  Job poll();
  // The job going (kNone when idle).
  Job running() const noexcept { return job_; }
  bool busy() const noexcept { return job_ != Job::kNone; }
  const std::optional<TipEstimate>& estimate() const noexcept { return estimate_; }
  const std::optional<TipErosion>& erosion() const noexcept { return erosion_; }
  // Why the job that ended last failed ("" when it did not), naming the image and the field.
  const std::string& error() const noexcept { return error_; }

 private:
  std::future<Outcome> future_;
  Job job_ = Job::kNone;
  std::optional<TipEstimate> estimate_;
  std::optional<TipErosion> erosion_;
  std::string error_;
};

// The model tip for `image`'s pixels (TipFields' radius and half angle, 5
// radii deep as `tip model` makes it). Throws InvalidParameter naming the
// panel's field.
surface::HeightMap model_tip_for(const surface::HeightMap& image, const TipFields& fields);

}  // namespace telenano::gui
