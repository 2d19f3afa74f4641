// The GUI's own session: a runtime::TeleopStack (device, controller and the
// simulated AFM in this process) seen as a GuiSession. Private to the gui
// module (its tests include it).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "telenano/gui/gui_session.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/runtime/object_record.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::gui {

class StackSession final : public GuiSession {
 public:
  explicit StackSession(std::unique_ptr<runtime::TeleopStack> stack) : stack_(std::move(stack)) {
    // The objects as they start; the session's feed then brings their changes.
    if (const objects::ObjectWorld* w = stack_->object_world()) {
      for (std::size_t i = 0; i < w->capacity() && i < w->size(); ++i)
        states_.push_back(runtime::make_object_record(0.0, 0, static_cast<std::uint32_t>(i), w->object(i)));
    }
  }

  runtime::TeleopStack& stack() noexcept { return *stack_; }

  runtime::Session& session() override { return stack_->session(); }
  master::HapticDevice& device() override { return stack_->device(); }
  master::VirtualDevice* virtual_device() override { return stack_->virtual_device(); }
  const surface::HeightMap& scan() const override { return stack_->scan(); }
  const std::string& surface_format() const override { return stack_->surface_format(); }
  // The objects as the haptic thread last moved them.
  objects::Scene objects() const override {
    follow_objects();
    objects::Scene scene;
    for (const runtime::ObjectRecord& r : states_) {
      if (r.present == 0) continue;
      objects::add_object(scene, r.kind == 0 ? objects::ObjectKind::kSphere : objects::ObjectKind::kRod,
                          runtime::to_vec3(r.end0_S), runtime::to_vec3(r.end1_S), r.radius,
                          std::string(physics::materials()[r.material].name), r.joined != 0);
    }
    return scene;
  }
  std::uint64_t objects_version() const override {
    follow_objects();
    return applied_;
  }
  long pushed_object() const override {
    follow_objects();
    return pushed_;
  }
  Vec3 start_point() const override { return stack_->start(); }
  double kz() const override { return stack_->afm().cantilever().kz(); }
  double tip_radius() const override { return stack_->config().afm.interaction.contact.radius; }
  void start() override { stack_->session().start(); }

 private:
  // Takes the object states the session's feed holds (GUI thread).
  void follow_objects() const {
    runtime::ObjectRecord r;
    while (stack_->session().pop_object(r)) {
      if (r.id >= states_.size()) {
        runtime::ObjectRecord none;
        none.present = 0;  // not seen yet
        states_.resize(r.id + 1, none);
      }
      states_[r.id] = r;
      ++applied_;
      pushed_ = static_cast<long>(r.id);  // the feed carries objects that moved, changed mode or broke
    }
  }

  std::unique_ptr<runtime::TeleopStack> stack_;
  mutable std::vector<runtime::ObjectRecord> states_;  // by object id
  mutable std::uint64_t applied_ = 0;                  // object states taken from the feed
  mutable long pushed_ = -1;                           // the object that moved last
};

}  // namespace telenano::gui
