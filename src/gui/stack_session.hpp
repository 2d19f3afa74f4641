// The GUI's own session: a runtime::TeleopStack (device, controller and the
// simulated AFM in this process) seen as a GuiSession. Private to the gui
// module (its tests include it).
#pragma once

#include <memory>
#include <string>

#include "telenano/gui/gui_session.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::gui {

class StackSession final : public GuiSession {
 public:
  explicit StackSession(std::unique_ptr<runtime::TeleopStack> stack) : stack_(std::move(stack)) {}

  runtime::TeleopStack& stack() noexcept { return *stack_; }

  runtime::Session& session() override { return stack_->session(); }
  master::HapticDevice& device() override { return stack_->device(); }
  master::VirtualDevice* virtual_device() override { return stack_->virtual_device(); }
  const surface::HeightMap& scan() const override { return stack_->scan(); }
  const std::string& surface_format() const override { return stack_->surface_format(); }
  objects::Scene objects() const override { return stack_->objects(); }
  Vec3 start_point() const override { return stack_->start(); }
  double kz() const override { return stack_->afm().cantilever().kz(); }
  double tip_radius() const override { return stack_->config().afm.interaction.contact.radius; }
  void start() override { stack_->session().start(); }

 private:
  std::unique_ptr<runtime::TeleopStack> stack_;
};

}  // namespace telenano::gui
