// SimulatedAfm's objects: the tip-object contact solved in each substep
// beside the tip-surface one, and the push it gives the object
// (docs/slave.md, "Objects").
#include <cmath>
#include <limits>

#include "telenano/core/error.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/slave/simulated_afm.hpp"

namespace telenano::slave {

void SimulatedAfm::attach_objects(objects::ObjectWorld* world) {
  object_ = ObjectTipContact{};
  if (world == nullptr) {
    world_ = nullptr;
    object_models_.clear();
    return;
  }
  if (mode_) {
    throw InvalidParameter("cantilever_mode.enabled", "true", "objects need the quasi-static cantilever");
  }
  const physics::MaugisDugdaleParameters& tip = p_.interaction.contact;
  const double Rt = tip.radius;
  if (std::abs(world->parameters().tip_radius - Rt) > 1e-9 * Rt) {
    throw InvalidParameter("objects.tip_radius", world->parameters().tip_radius,
                           "must be the tip's contact radius, interaction.contact.radius [m]");
  }
  const auto all = physics::materials();
  const double tip_hamaker = physics::material(world->parameters().tip_material).hamaker;
  std::vector<ObjectContactModel> models;
  for (const objects::ObjectState& o : world->objects()) {
    bool known = false;
    for (const ObjectContactModel& m : models) known = known || (m.material == o.material && m.radius == o.radius);
    if (known) continue;
    const physics::Material& mat = all[o.material];
    AdhesiveContactParameters cp;
    cp.contact = tip;
    cp.contact.radius = Rt * o.radius / (Rt + o.radius);  // R* of the tip-object pair
    cp.contact.sample = mat.elastic();
    cp.contact.work_of_adhesion =
        physics::work_of_adhesion_from_hamaker(physics::combined_hamaker(tip_hamaker, mat.hamaker));
    cp.van_der_waals = false;
    cp.capillary = false;
    cp.friction_coefficient = world->parameters().tip_friction;
    models.push_back(ObjectContactModel{o.material, o.radius, AdhesiveContact(cp)});
  }
  object_models_ = std::move(models);
  world_ = world;
}

std::size_t SimulatedAfm::object_model(std::uint16_t material, double radius) const noexcept {
  // Rod pieces share their rod's pair; the nearest radius of the material otherwise.
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < object_models_.size(); ++i) {
    const ObjectContactModel& m = object_models_[i];
    const double d = std::abs(m.radius - radius) + (m.material == material ? 0.0 : 1.0);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

void SimulatedAfm::solve_object_contact(double h) noexcept {
  TipInteractionOutput& t = tip_.output;
  const Eigen::Matrix3d& C = interaction_.compliance();
  const Vec3 centre = t.p_ST + Vec3(0.0, 0.0, p_.interaction.contact.radius);
  const objects::ObjectContact c = world_->contact_near(centre);
  Vec3 f_new = Vec3::Zero();
  if (c.object != object_.geometry.object) {
    // Another object (or none): a fresh contact, its counters kept.
    object_.contact = ContactOutput{};
    object_.warm_start = ContactWarmStart{};
    if (c.object != objects::kNoObject) object_.model = object_model(c.material, c.radius);
  }
  object_.geometry = c;
  object_.load_stiffness = 0.0;
  if (c.object != objects::kNoObject) {
    // The gap along the contact normal, linear in the tip's deflection:
    // g = g0 + c_nn f_n, g0 without this object's normal force.
    const Vec3& n = c.normal_S;
    const double cnn = n.dot(C * n);
    const double g0 = c.gap - n.dot(C * object_.force_S);
    const ForceAt fa =
        object_models_[object_.model].contact.settle(g0, cnn, object_.contact, object_.warm_start, object_.counters);
    f_new = fa.f * n;
    // How fast the load falls as the object gives way: the contact's
    // stiffness -df/dg in series with the cantilever's 1 / c_nn.
    object_.load_stiffness = fa.slope < 0.0 ? 1.0 / (cnn + 1.0 / -fa.slope) : 1.0 / cnn;
  }
  const Vec3 df = f_new - object_.force_S;
  t.f_T_S += df;
  t.p_BT_S += C * df;
  t.p_ST += C * df;
  object_.force_S = f_new;
  if (c.object != objects::kNoObject) {
    world_->push(c.object, -f_new, t.p_ST + Vec3(0.0, 0.0, p_.interaction.contact.radius), h, object_.load_stiffness);
  }
}

}  // namespace telenano::slave
