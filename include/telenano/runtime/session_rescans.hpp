// The rescans of one running session, as `run`, the GUI and the slave
// station use them (docs/imaging.md, "Local rescans"): the object feed
// followed on the control thread, rescans on request (around the tip, an
// object or a rectangle), after every push, and every N seconds on a
// reference feature; each one's image written beside the recording and
// noted in it. Control thread only; not real-time.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "telenano/deformation/surface_deformer.hpp"
#include "telenano/imaging/drift_estimator.hpp"
#include "telenano/objects/object_world.hpp"
#include "telenano/runtime/drift_tracker.hpp"
#include "telenano/runtime/object_replica.hpp"
#include "telenano/runtime/rescanner.hpp"

namespace telenano::runtime {

struct RescanPolicy {
  bool after_push = false;        // rescan where objects moved, once nothing has moved for `quiet`
  double quiet = 0.5;             // [s] of loop time: a push has ended (a hand pauses that long between pushes)
  double every = 0.0;             // [s], > 0: rescan `reference` this often (drift, docs/imaging.md)
  Vec3 reference = Vec3::Zero();  // the reference feature's centre in S [m]
  std::filesystem::path folder;   // "": keep the images in memory only; else rescan-NNN.gwy there
  // Feed the drift estimated from the reference rescans forward to the stage
  // (needs `every`): the operator's positions stay on the sample.
  bool compensate_drift = false;
  imaging::DriftEstimatorParameters estimator;
};

class SessionRescans {
 public:
  // `scan` is the substrate the slave touches and `world` its objects at the
  // start (nullptr: none). Throws InvalidParameter naming "rescan.*" or
  // "--rescan-every", FileError when the folder cannot be made.
  SessionRescans(Session& session, const surface::HeightMap& scan, const objects::ObjectWorld* world,
                 const slave::SimulatedAfmParameters& instrument, const RescanSettings& settings,
                 const RescanPolicy& policy);

  // A new policy from now on (the GUI's checkboxes): the next reference
  // rescan comes `every` after the session's time now. The drift is measured
  // from the first reference rescan on whether compensated or not, so that
  // compensation turned on later feeds forward at once (from the third
  // measurement); another reference point starts the measurements over, and
  // compensation turned off sends the session a zero feed-forward. Throws as
  // the constructor does, and then keeps the old policy.
  void set_policy(const RescanPolicy& policy);
  const RescanPolicy& policy() const noexcept { return policy_; }

  // Takes what the object feed holds now (poll() does too): for a view that
  // draws replica() between polls. Returns how many states it took.
  std::size_t follow() { return replica_.follow(session_); }
  // Queues a rescan of `window` (frame S) for `reason`.
  void request(const imaging::ScanWindow& window, std::string reason);
  // Follows the feed, applies the policy and drives the rescans; returns
  // the rescan that just finished imaging, or nullptr.
  const Rescan* poll();
  bool busy() const noexcept { return driver_.busy(); }
  // After the session has stopped: what the policy still asks for (a push
  // that ended too late to be rescanned in the session) and what was
  // requested and not imaged yet, imaged now on the last world. Returns how many.
  std::size_t finish();

  // The substrate the rescans image: the session's scan, with the lasting
  // dents of a plastic session (deformation module). A viewer that replays
  // the session's deformation events on a plastic deformer of its own hands
  // its deformed() surface here (nullptr: the scan again), which must outlive
  // the rescans or the next call. Without a viewer, follow_dents() has the
  // rescans replay the events themselves on a plastic deformer over the scan
  // (they then take the events the session queues for a viewer). Throws
  // InvalidParameter as SurfaceDeformer does.
  void set_substrate(const surface::HeightMap* dented) noexcept { dented_ = dented; }
  void follow_dents(const deformation::DeformerParams& params);
  const surface::HeightMap& substrate() const noexcept { return dented_ != nullptr ? *dented_ : scan_; }

  const Rescanner& rescanner() const noexcept { return rescanner_; }
  Rescanner& rescanner() noexcept { return rescanner_; }
  const ObjectReplica& replica() const noexcept { return replica_; }
  // The image file of rescan `index` (from 1), "" when none is written.
  std::string file_of(std::size_t index) const;
  // The drift measured on the reference rescans (their displacements from
  // the first), and what the feed-forward holds now [m] at loop time t.
  const imaging::DriftEstimator& drift() const noexcept { return drift_.estimator(); }
  std::size_t failed_registrations() const noexcept { return drift_.failed_registrations(); }

 private:
  static void check_policy(const RescanPolicy& policy);
  void save(const Rescan& r);
  void apply_policy(double t, bool reference);
  void measure_drift(const Rescan& r);
  void replay_dents();

  Session& session_;
  const surface::HeightMap& scan_;
  RescanPolicy policy_;
  ObjectReplica replica_;
  Rescanner rescanner_;
  RescanDriver driver_;
  double next_reference_ = 0.0;  // loop time of the next reference rescan [s]
  DriftTracker drift_;
  const surface::HeightMap* dented_ = nullptr;           // the substrate with its dents, when set
  std::unique_ptr<deformation::SurfaceDeformer> dents_;  // follow_dents()'s own
};

}  // namespace telenano::runtime
