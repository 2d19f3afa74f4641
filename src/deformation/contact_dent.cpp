#include "telenano/deformation/contact_dent.hpp"

#include <cmath>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/physics/materials.hpp"

namespace telenano::deformation {

Dent hertz_dent_at_load(double load, double radius, double reduced_modulus) noexcept {
  if (!(load > 0.0)) return {};
  const double a = std::cbrt(3.0 * load * radius / (4.0 * reduced_modulus));
  return {a, a * a / radius};
}

Dent hertz_dent_at_depth(double depth, double radius) noexcept {
  if (!(depth > 0.0)) return {};
  return {std::sqrt(radius * depth), depth};
}

Dent md_dent_at_load(const physics::MaugisDugdaleContact& contact, double load) {
  const physics::AdhesiveUnits& u = contact.units();
  const physics::MdBranchPoint p = contact.model().solve_load(load / u.force);
  return {p.A * u.radius, p.delta * u.displacement};
}

Dent md_dent_at_depth(const physics::MaugisDugdaleContact& contact, double depth) noexcept {
  const physics::AdhesiveUnits& u = contact.units();
  const double delta_bar = depth / u.displacement;
  // Below the jump-off indentation the tip has left the attached branch;
  // attached_point would clamp it there instead of answering "no contact".
  if (!(delta_bar >= contact.model().points().delta_off)) return {};
  const double cap = contact.model().max_indentation_bar();
  const physics::MdDisplacementPoint p = contact.model().attached_point(delta_bar);
  return {p.A * u.radius, (delta_bar > cap ? cap : delta_bar) * u.displacement};
}

}  // namespace telenano::deformation

namespace telenano::deformation {
namespace {

// A table entry, the error naming the request's field.
const physics::Material& table_material(const char* field, const std::string& name) {
  try {
    return physics::material(name);
  } catch (const InvalidParameter& e) {
    throw InvalidParameter(field, name, e.what());
  }
}

}  // namespace

DentChoice choose_dent(const DentRequest& r) {
  require_positive("radius", r.radius);
  const physics::Material& tip = table_material("tip_material", r.tip_material);
  const bool custom = r.youngs_modulus.has_value() || r.poisson.has_value();
  if (custom && !r.material.empty())
    throw InvalidParameter("material", r.material, "give either a table material or E and nu");
  if (custom && !(r.youngs_modulus && r.poisson))
    throw InvalidParameter(r.youngs_modulus ? "poisson" : "youngs_modulus", "(missing)",
                           "the sample's E and nu go together");
  if (r.depth.has_value() == r.load.has_value())
    throw InvalidParameter("depth", r.depth ? "with a load" : "(missing)", "give exactly one of depth and load");
  if (r.depth) require_positive("depth", *r.depth);
  if (r.load) require_positive("load", *r.load);

  if (!r.material.empty()) {
    const physics::Material& s = table_material("material", r.material);
    physics::MaugisDugdaleParameters p;
    p.radius = r.radius;
    p.tip = tip.elastic();
    p.sample = s.elastic();
    p.work_of_adhesion = physics::work_of_adhesion_from_hamaker(physics::combined_hamaker(tip.hamaker, s.hamaker));
    p.z0 = kTableZ0;
    const physics::MaugisDugdaleContact md(p);
    if (r.depth) return {md_dent_at_depth(md, *r.depth), "maugis-dugdale"};
    try {
      return {md_dent_at_load(md, *r.load), "maugis-dugdale"};
    } catch (const InvalidParameter& e) {  // the model names its nondimensional load
      throw InvalidParameter("load", *r.load, e.what());
    }
  }
  if (custom) {
    const physics::ElasticBody sample{*r.youngs_modulus, *r.poisson};
    double e_star = 0.0;
    try {
      e_star = physics::reduced_modulus(tip.elastic(), sample, "tip", "sample");
    } catch (const InvalidParameter& e) {
      const bool nu = e.parameter() == "sample.nu";
      throw InvalidParameter(nu ? "poisson" : "youngs_modulus", nu ? *r.poisson : *r.youngs_modulus, e.what());
    }
    if (r.depth) return {hertz_dent_at_depth(*r.depth, r.radius), "hertz"};
    return {hertz_dent_at_load(*r.load, r.radius, e_star), "hertz"};
  }
  if (r.load) throw InvalidParameter("load", *r.load, "needs the sample: a table material, or E and nu");
  return {hertz_dent_at_depth(*r.depth, r.radius), "hertz"};
}

}  // namespace telenano::deformation
