// The GUI's own session: a runtime::TeleopStack (device, controller and the
// simulated AFM in this process) seen as a GuiSession, with its rescans.
// Private to the gui module (its tests include it).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "session_gui_rescans.hpp"
#include "telenano/gui/gui_session.hpp"
#include "telenano/runtime/session_rescans.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::gui {

class StackSession final : public GuiSession {
 public:
  // The rescans start from the stack's scan and objects, with `settings`
  // and `policy` (images kept in memory: no folder). Throws as
  // runtime::SessionRescans does.
  StackSession(std::unique_ptr<runtime::TeleopStack> stack, const runtime::RescanSettings& settings,
               runtime::RescanPolicy policy)
      : stack_(std::move(stack)),
        rescans_(stack_->session(), stack_->scan(), stack_->object_world(), stack_->config().afm, settings,
                 in_memory(std::move(policy))),
        gui_rescans_(stack_->session(), rescans_) {}
  explicit StackSession(std::unique_ptr<runtime::TeleopStack> stack) : StackSession(std::move(stack), {}, {}) {}

  runtime::TeleopStack& stack() noexcept { return *stack_; }

  runtime::Session& session() override { return stack_->session(); }
  master::HapticDevice& device() override { return stack_->device(); }
  master::VirtualDevice* virtual_device() override { return stack_->virtual_device(); }
  const surface::HeightMap& scan() const override { return stack_->scan(); }
  const std::string& surface_format() const override { return stack_->surface_format(); }
  // The objects as the haptic thread last moved them (the rescans' replica
  // of the feed: the one reader it has).
  objects::Scene objects() const override {
    (void)rescans_.follow();
    return rescans_.replica().scene();
  }
  std::uint64_t objects_version() const override {
    (void)rescans_.follow();
    return rescans_.replica().applied();
  }
  long pushed_object() const override {
    (void)rescans_.follow();
    return rescans_.replica().last_changed();
  }
  GuiRescans* rescans() override { return &gui_rescans_; }
  runtime::SessionRescans& session_rescans() noexcept { return rescans_; }
  Vec3 start_point() const override { return stack_->start(); }
  double kz() const override { return stack_->afm().cantilever().kz(); }
  double tip_radius() const override { return stack_->config().afm.interaction.contact.radius; }
  void start() override { stack_->session().start(); }

 private:
  static runtime::RescanPolicy in_memory(runtime::RescanPolicy p) {
    p.folder.clear();
    return p;
  }

  std::unique_ptr<runtime::TeleopStack> stack_;
  mutable runtime::SessionRescans rescans_;  // follows the session's object feed on the GUI thread
  SessionGuiRescans gui_rescans_;
};

}  // namespace telenano::gui
