#include "telenano/experiment/config.hpp"

#include <cmath>
#include <initializer_list>
#include <set>
#include <utility>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "telenano/core/error.hpp"
#include "telenano/core/text_file.hpp"
#include "telenano/slave/surface_friction.hpp"

namespace telenano::experiment {

ExperimentConfig paper_config() {
  ExperimentConfig c;
  // Everything else is already the paper's case in the models' own defaults:
  // the Sec. 5 cantilever and bridge, the Si/Si Maugis-Dugdale pair, the
  // Fig. 5 surface, a 1 kHz loop.
  c.stack.surface = "synthetic:tips";
  // Fig. 8 touches the silicon surface: the flat substrate between the tips,
  // where the sphere-on-flat contact model holds exactly.
  c.stack.start = runtime::StartPoint::kLowest;
  // The operator felt attraction before contact (Sec. 5, Fig. 10 "close"):
  // the van der Waals tail of the free state is on in the experiments.
  c.stack.afm.interaction.van_der_waals = true;
  return c;
}

ExperimentConfig push_config() {
  ExperimentConfig c = paper_config();
  // A polished silicon wafer: 2 x 2 um, 0.15 nm rms roughness over a 20 nm
  // correlation length (typical of prime wafers, e.g. Bhushan, Principles
  // and Applications of Tribology, 2nd ed., 2013, ch. 2), 8 nm pixels.
  c.stack.surface = "synthetic:rough,xres=256,yres=256,xreal=2e-6,yreal=2e-6,rms=0.15e-9";
  return c;
}

ExperimentConfig push_rod_config() {
  ExperimentConfig c = push_config();
  // A stiff tapping-mode lever (e.g. MikroMasch NSC15, nominal 40 N/m): the
  // paper's 8 N/m lever rides up over a 32 nm tube before it moves it.
  c.stack.afm.cantilever.kz = 40.0;
  return c;
}

ExperimentConfig drift_config() {
  // The wafer of the pushing experiments; the drift is the stage's default
  // (slave::default_stage: 0.5 nm/min in x and y, 1 nm/min in z).
  return push_config();
}

namespace {

// Reads typed values out of a parsed TOML table and remembers which keys it
// used, so that anything left over (a misspelt key) is reported.
class Reader {
 public:
  Reader(const toml::table& root, std::string name) : root_(root), name_(std::move(name)) {}

  void number(const char* table, const char* key, double& out) {
    if (const toml::node* n = find(table, key)) {
      if (auto v = n->value<double>()) {
        out = *v;
      } else {
        wrong_type(table, key, "a number");
      }
    }
  }
  // Several numbers of one table: {key, where it goes}.
  void numbers(const char* table, std::initializer_list<std::pair<const char*, double*>> keys) {
    for (const auto& [key, out] : keys) number(table, key, *out);
  }
  void number(const char* table, const char* key, std::optional<double>& out) {
    double v = out.value_or(0.0);
    if (find(table, key) != nullptr) {
      number(table, key, v);
      out = v;
    }
  }
  template <class Int>
  void integer(const char* table, const char* key, Int& out) {
    if (const toml::node* n = find(table, key)) {
      auto v = n->value_exact<std::int64_t>();
      if (!v) wrong_type(table, key, "an integer");
      out = static_cast<Int>(*v);
      if (static_cast<std::int64_t>(out) != *v)
        throw FormatError(name_, "toml", fmt::format("{}.{} = {} is out of range", table, key, *v));
    }
  }
  void boolean(const char* table, const char* key, bool& out) {
    if (const toml::node* n = find(table, key)) {
      auto v = n->value_exact<bool>();
      if (!v) wrong_type(table, key, "true or false");
      out = *v;
    }
  }
  void string(const char* table, const char* key, std::string& out) {
    if (const toml::node* n = find(table, key)) {
      auto v = n->value_exact<std::string>();
      if (!v) wrong_type(table, key, "a string");
      out = *v;
    }
  }

  // Every table and key of the file must have been read.
  void check_all_used() const {
    for (const auto& [tkey, tnode] : root_) {
      const std::string t(tkey.str());
      const toml::table* tbl = tnode.as_table();
      if (tbl == nullptr || tables_.count(t) == 0)
        throw FormatError(name_, "toml", fmt::format("unknown table '{}' (line {})", t, tnode.source().begin.line));
      for (const auto& [k, v] : *tbl) {
        const std::string full = t + "." + std::string(k.str());
        if (used_.count(full) == 0)
          throw FormatError(name_, "toml", fmt::format("unknown key '{}' (line {})", full, v.source().begin.line));
      }
    }
  }

 private:
  const toml::node* find(const char* table, const char* key) {
    tables_.insert(table);
    used_.insert(std::string(table) + "." + key);
    const toml::table* t = root_[table].as_table();
    if (t == nullptr) return nullptr;
    return t->get(key);
  }
  [[noreturn]] void wrong_type(const char* table, const char* key, const char* want) const {
    throw FormatError(name_, "toml", fmt::format("{}.{} must be {}", table, key, want));
  }

  const toml::table& root_;
  std::string name_;
  std::set<std::string> tables_;
  std::set<std::string> used_;
};

runtime::StartPoint start_of(const std::string& s, const std::string& name) {
  if (s == "highest") return runtime::StartPoint::kHighest;
  if (s == "centre" || s == "center") return runtime::StartPoint::kCentre;
  if (s == "lowest") return runtime::StartPoint::kLowest;
  throw FormatError(name, "toml",
                    fmt::format("surface.start = \"{}\" must be \"highest\", \"lowest\" or \"centre\"", s));
}

control::Architecture architecture_of(const std::string& s, const std::string& name) {
  if (s == "position-force") return control::Architecture::kPositionForce;
  if (s == "position-position") return control::Architecture::kPositionPosition;
  throw FormatError(
      name, "toml",
      fmt::format("control.architecture = \"{}\" must be \"position-force\" or \"position-position\"", s));
}

control::ForceFilter force_filter_of(const std::string& s, const std::string& name) {
  if (s == "off") return control::ForceFilter::kOff;
  if (s == "kalman") return control::ForceFilter::kKalman;
  throw FormatError(name, "toml", fmt::format("control.force_filter = \"{}\" must be \"off\" or \"kalman\"", s));
}

}  // namespace

ExperimentConfig parse_config(const std::string& text, const std::string& name) {
  return parse_config(text, name, paper_config());
}

ExperimentConfig parse_config(const std::string& text, const std::string& name, const ExperimentConfig& base) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw FormatError(name, "toml", fmt::format("line {}: {}", e.source().begin.line, e.description()));
  }
  ExperimentConfig c = base;
  c.source = name;
  Reader r(root, name);
  runtime::StackConfig& s = c.stack;

  r.string("surface", "spec", s.surface);
  r.integer("surface", "channel", s.channel);
  r.string("surface", "objects", s.objects_file);
  std::string start;
  r.string("surface", "start", start);
  if (!start.empty()) s.start = start_of(start, name);
  r.number("surface", "clearance", s.start_clearance);

  physics::MaugisDugdaleParameters& md = s.afm.interaction.contact;
  r.numbers("tip", {{"radius", &md.radius},
                    {"youngs_modulus", &md.tip.youngs_modulus},
                    {"poisson", &md.tip.poisson},
                    {"work_of_adhesion", &md.work_of_adhesion},
                    {"z0", &md.z0}});
  r.numbers("sample", {{"youngs_modulus", &md.sample.youngs_modulus}, {"poisson", &md.sample.poisson}});

  r.boolean("forces", "van_der_waals", s.afm.interaction.van_der_waals);
  r.number("forces", "hamaker", s.afm.interaction.hamaker);
  r.boolean("forces", "capillary", s.afm.interaction.capillary);
  r.number("forces", "relative_humidity", s.afm.interaction.relative_humidity);
  r.number("forces", "friction_coefficient", s.afm.interaction.friction_coefficient);

  slave::SurfaceFrictionParameters& fr = s.afm.interaction.friction;
  std::string law = slave::to_string(fr.law);
  r.string("friction", "law", law);
  if (const auto l = slave::friction_law_from_string(law)) {
    fr.law = *l;
  } else {
    throw InvalidParameter("friction.law", law, "must be \"lugre\", \"coulomb\" or \"tomlinson\"");
  }
  r.number("friction", "bristle_stiffness", fr.bristle_stiffness);
  r.numbers("friction", {{"static_ratio", &fr.static_ratio},
                         {"stribeck_speed", &fr.stribeck_speed},
                         {"viscous", &fr.viscous},
                         {"lattice_constant", &fr.lattice_constant},
                         {"corrugation", &fr.corrugation}});

  physics::CantileverParameters& cl = s.afm.cantilever;
  r.numbers(
      "cantilever",
      {{"length", &cl.length}, {"width", &cl.width}, {"thickness", &cl.thickness}, {"tip_height", &cl.tip_height}});
  r.number("cantilever", "kz", cl.kz);
  double tilt_deg = cl.tilt * 180.0 / M_PI;
  r.number("cantilever", "tilt_deg", tilt_deg);
  cl.tilt = tilt_deg * M_PI / 180.0;
  r.number("cantilever", "poisson", cl.poisson);
  r.number("cantilever", "youngs_modulus", cl.youngs_modulus);
  r.number("cantilever", "yield_strength", cl.yield_strength);
  r.number("cantilever", "density", cl.density);

  // One noise for the three stage axes' position sensors (the paper's stage: 0.05 nm).
  double stage_noise = s.afm.stage.axes[0].sensor_noise;
  r.number("stage", "sensor_noise", stage_noise);
  for (auto& axis : s.afm.stage.axes) axis.sensor_noise = stage_noise;
  r.numbers("stage", {{"drift_x", &s.afm.stage.axes[0].drift_rate},
                      {"drift_y", &s.afm.stage.axes[1].drift_rate},
                      {"drift_z", &s.afm.stage.axes[2].drift_rate}});

  r.number("sensor", "sensitivity", s.afm.sensor.sensitivity);
  // Absent: the end-angle detector's value from `sensitivity` (docs/slave.md, "Lateral channel").
  r.number("sensor", "lateral_sensitivity", s.afm.sensor.lateral_sensitivity);
  r.number("sensor", "electronic_noise", s.afm.sensor.electronic_noise);
  r.integer("sensor", "adc_bits", s.afm.sensor.adc_bits);
  r.number("sensor", "temperature", s.afm.sensor.temperature);

  r.string("master", "device", s.device);
  r.string("master", "spec", s.device_spec);
  r.string("master", "profile", s.profile.name);
  r.numbers("master", {{"depth", &s.profile.depth},
                       {"approach_time", &s.profile.approach_time},
                       {"hold_time", &s.profile.hold_time},
                       {"retract_time", &s.profile.retract_time},
                       {"width", &s.profile.width},
                       {"period", &s.profile.period}});
  r.integer("master", "cycles", s.profile.cycles);

  std::string arch = "position-force";
  r.string("control", "architecture", arch);
  s.architecture = architecture_of(arch, name);
  r.number("control", "alpha_p", s.position_scale);
  r.number("control", "alpha_f", s.force_scale);
  r.boolean("control", "passivity", s.passivity);
  r.number("control", "local_damping", s.local_damping);
  std::string filter = control::to_string(s.force_filter);
  r.string("control", "force_filter", filter);
  s.force_filter = force_filter_of(filter, name);
  r.numbers("control", {{"force_filter_tracking_index", &s.force_filter_tracking_index},
                        {"force_filter_gate", &s.force_filter_gate},
                        {"force_filter_free_lateral_tracking_index", &s.force_filter_free_lateral_tracking_index}});

  r.number("loop", "rate_hz", s.session.rate_hz);
  r.number("loop", "max_substep", s.max_substep);
  r.integer("loop", "seed", s.afm.seed);

  r.numbers("touch_xy", {{"height", &c.touch_xy.height},
                         {"offset", &c.touch_xy.offset},
                         {"travel", &c.touch_xy.travel},
                         {"period", &c.touch_xy.period}});

  // How objects are pushed (objects/object_world.hpp); the tip radius is the [tip] one.
  objects::ObjectWorldParameters& ow = s.object_world;
  r.string("objects", "tip_material", ow.tip_material);
  r.string("objects", "substrate_material", ow.substrate_material);
  r.boolean("objects", "gravity", ow.gravity);
  r.numbers("objects", {{"rolling_distance_per_radius", &ow.rolling_distance_per_radius},
                        {"tip_friction", &ow.tip_friction},
                        {"default_friction", &ow.default_friction},
                        {"kinetic_fraction", &ow.kinetic_fraction},
                        {"max_step", &ow.max_step},
                        {"rod_segment_length", &ow.rod_segment_length},
                        {"search_range", &ow.search_range}});
  r.integer("objects", "rod_piece_capacity", ow.rod_piece_capacity);

  PushParticleParams& pp = c.push_particle;
  r.numbers("push_particle", {{"x", &pp.x},
                              {"y", &pp.y},
                              {"radius", &pp.radius},
                              {"apex_height", &pp.apex_height},
                              {"gap", &pp.gap},
                              {"push", &pp.push},
                              {"speed", &pp.speed},
                              {"hold", &pp.hold}});
  r.string("push_particle", "material", pp.material);
  PushRodParams& pr = c.push_rod;
  r.numbers("push_rod", {{"x", &pr.x},
                         {"y", &pr.y},
                         {"length", &pr.length},
                         {"radius", &pr.radius},
                         {"end_arm", &pr.end_arm},
                         {"apex_height", &pr.apex_height},
                         {"gap", &pr.gap},
                         {"push", &pr.push},
                         {"speed", &pr.speed},
                         {"hold", &pr.hold}});
  r.string("push_rod", "material", pr.material);

  DriftParams& dp = c.drift;
  r.numbers("drift", {{"duration", &dp.duration},
                      {"rescan_period", &dp.rescan_period},
                      {"window", &dp.window},
                      {"line_rate", &dp.line_rate},
                      {"x", &dp.x},
                      {"y", &dp.y},
                      {"radius", &dp.radius},
                      {"clearance", &dp.clearance},
                      {"measurement_sigma_xy", &dp.measurement_sigma_xy},
                      {"measurement_sigma_z", &dp.measurement_sigma_z},
                      {"velocity_noise", &dp.velocity_noise},
                      {"trace_period", &dp.trace_period}});
  r.integer("drift", "px", dp.px);
  r.integer("drift", "max_shift_px", dp.max_shift_px);
  r.string("drift", "material", dp.material);
  r.boolean("drift", "kalman", dp.kalman);

  r.integer("render", "width", c.render.width);
  r.integer("render", "height", c.render.height);
  r.string("security", "dir", c.security.dir);
  r.string("security", "enclave", c.security.enclave);
  r.check_all_used();
  return c;
}

ExperimentConfig load_config(const std::filesystem::path& path) {
  return parse_config(read_text_file(path), path.string());
}

ExperimentConfig load_config(const std::filesystem::path& path, const ExperimentConfig& base) {
  return parse_config(read_text_file(path), path.string(), base);
}

}  // namespace telenano::experiment
