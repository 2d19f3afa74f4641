#include "telenano/net/master_station.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/runtime/stack_fixtures.hpp"

namespace telenano::net {

namespace {

const MasterStationParams& checked(const MasterStationParams& p) {
  if (!(std::isfinite(p.fade) && p.fade >= 0.0 && p.fade <= p.remote.link.timeout))
    throw InvalidParameter("fade", p.fade, "must be in [0, link_timeout] s");
  if (!(std::isfinite(p.state_rate_hz) && p.state_rate_hz >= 1.0 && p.state_rate_hz <= 1000.0))
    throw InvalidParameter("state_rate_hz", p.state_rate_hz, "must be in [1, 1000] Hz");
  RemoteSlaveParams r = p.remote;
  r.rate_hz = p.stack.session.rate_hz;
  validate(r);
  if (p.rescans) validate(p.rescan);
  return p;
}

RemoteSlaveParams remote_params(const MasterStationParams& p) {
  RemoteSlaveParams r = p.remote;
  r.rate_hz = p.stack.session.rate_hz;
  return r;
}

const char* architecture_name(control::Architecture a) {
  return a == control::Architecture::kPositionForce ? "position-force" : "position-position";
}

}  // namespace

// Every object the station published at its start (transient-local: they
// arrive just after the configuration).
void MasterStation::wait_for_objects() const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(params_.connect_timeout);
  while (remote_->objects().size() < station_.objects) {
    if (std::chrono::steady_clock::now() > until)
      throw Error(fmt::format("net: {} of the station's {} objects arrived within {} s", remote_->objects().size(),
                              station_.objects, params_.connect_timeout));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

MasterStation::MasterStation(Domain& domain, const MasterStationParams& params)
    : params_(checked(params)), domain_(domain) {
  device_ = runtime::make_stack_device(params_.stack);
  device_->open();
  device_->calibrate();
  remote_ = std::make_unique<RemoteSlave>(domain, remote_params(params_));
  station_ = remote_->connect(params_.connect_timeout);

  control::ControllerParams cp = runtime::stack_controller_params(params_.stack, device_->spec());
  cp.stage_limits.p_min = station_.range_min;
  cp.stage_limits.p_max = station_.range_max;
  if (station_.max_speed > 0.0) cp.stage_limits.max_speed = std::min(cp.stage_limits.max_speed, station_.max_speed);
  if (station_.max_actuation > 0.0)
    cp.stage_limits.max_actuation = std::min(cp.stage_limits.max_actuation, station_.max_actuation);
  cp.slave_timeout = params_.remote.link.timeout;
  cp.slave_fade = params_.fade;
  // The fixtures see the station's scan (the master's copy), its objects,
  // its cantilever's stiffness and its Fz_max, as a local stack's do; with
  // rescans (and so in the GUI, whose Fixtures panel sets them later) the
  // scan is loaded anyway.
  if (control::active_fixtures(params_.stack.fixtures) != 0 || params_.rescans) {
    scan_ = std::make_unique<surface::HeightMap>(load_station_scan(station_, params_.local_scan));
    heights_ = std::make_unique<runtime::ScanHeights>(*scan_);
    wait_for_objects();
    cp.fixtures = runtime::resolve_fixture_objects(params_.stack.fixtures, remote_->objects(), station_.tip_radius);
    cp.fixture_context = {heights_.get(), station_.kz, station_.max_force};
  }
  controller_ = std::make_unique<control::BilateralController>(cp, device_->spec());
  session_ = std::make_unique<runtime::Session>(runtime::SessionParts{*device_, *controller_, *remote_, nullptr},
                                                params_.stack.session);
  if (params_.rescans)
    rescans_ = std::make_unique<MasterRescans>(domain, *remote_, *scan_, remote_->objects(), params_.rescan);

  config_writer_ = std::make_unique<Writer<MasterConfigMessage>>(domain);
  if (params_.publish_state) state_writer_ = std::make_unique<Writer<MasterStateMessage>>(domain);
  MasterConfigMessage mc;
  mc.header = make_header(kDeviceFrame);
  mc.session = remote_->session();
  mc.device = params_.stack.device;
  mc.device_model = std::string(device_->spec().model);
  mc.rate_hz = params_.stack.session.rate_hz;
  mc.architecture = architecture_name(params_.stack.architecture);
  mc.position_scale = params_.stack.position_scale;
  mc.force_scale = params_.stack.force_scale;
  mc.passivity = params_.stack.passivity;
  mc.link_timeout = params_.remote.link.timeout;
  if (!config_writer_->write(mc)) throw Error("net: the master's configuration could not be published");
}

MasterStation::~MasterStation() {
  stop();
  rescans_.reset();
  session_.reset();
  remote_.reset();
  if (device_) device_->close();
}

void MasterStation::start() {
  session_->start();
  started_ = true;
  if ((params_.publish_state || polls_rescans()) && !publisher_.joinable()) {
    stop_publisher_.store(false, std::memory_order_relaxed);
    publisher_ = std::thread([this] { run_publisher(); });
  }
}

void MasterStation::stop() noexcept {
  if (session_) session_->stop();
  end();
}

void MasterStation::wait() noexcept {
  session_->wait();
  end();
}

void MasterStation::end() noexcept {
  stop_publisher_.store(true, std::memory_order_release);
  if (publisher_.joinable()) publisher_.join();
  if (started_ && !released_ && remote_) {
    released_ = true;
    try {
      remote_->release();
    } catch (const Error&) {
      // The request queue is full: the station will count a link loss, nothing worse.
    }
  }
}

std::uint64_t MasterStation::request_rescan(const imaging::ScanWindow& window, const std::string& reason) {
  if (!rescans_) throw Error("master station: made without rescans (MasterStationParams::rescans)");
  return rescans_->request(window, reason);
}

void MasterStation::run_publisher() noexcept {
  const auto period = std::chrono::duration<double>(1.0 / params_.state_rate_hz);
  auto next = std::chrono::steady_clock::now();
  std::uint64_t last_tick = ~std::uint64_t{0};
  while (!stop_publisher_.load(std::memory_order_acquire)) {
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
    const runtime::SessionSnapshot& s = session_->latest();
    if (polls_rescans()) {
      try {
        rescans_->poll(*session_, s);
      } catch (const std::exception& e) {
        // Out of memory for an image: that rescan is lost, the session goes on.
        std::fprintf(stderr, "master station: rescan: %s\n", e.what());
      }
    }
    if (!params_.publish_state || s.tick == last_tick) continue;
    last_tick = s.tick;
    const LinkSnapshot link = remote_->link().snapshot();
    MasterStateMessage m;
    m.header = make_header(kDeviceFrame);
    m.session = remote_->session();
    m.tick = s.tick;
    m.t = s.t;
    m.p_DM = s.device.p_DM;
    m.v_DM = s.device.v_DM;
    m.f_DM = s.out.f_DM;
    m.p_ST_ref = s.out.stage.p_ST_ref;
    m.buttons = s.device.buttons;
    m.forces_enabled = s.out.forces_enabled;
    m.control_status = static_cast<std::uint8_t>(s.control_status);
    m.control_flags = s.out.flags;
    m.passivity_energy = s.out.passivity_energy;
    m.rtt_p50 = link.rtt_p50;
    m.rtt_p99 = link.rtt_p99;
    m.link_losses = link.link_losses;
    (void)state_writer_->write(m);
  }
}

}  // namespace telenano::net
