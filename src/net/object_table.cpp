#include "telenano/net/object_table.hpp"

#include <cmath>

namespace telenano::net {

std::vector<ObjectStateMessage> object_states(const objects::Scene& scene, std::uint64_t session) {
  std::vector<ObjectStateMessage> out;
  out.reserve(scene.size());
  auto add = [&](ObjectKind kind, const Vec3& a, const Vec3& b, double radius, const std::string& material) {
    ObjectStateMessage m;
    m.header = make_header(kSampleFrame);
    m.session = session;
    m.id = static_cast<std::uint32_t>(out.size());
    m.kind = kind;
    m.end0_S = a;
    m.end1_S = b;
    m.radius = radius;
    m.material = material;
    m.version = 1;
    out.push_back(m);
  };
  for (const objects::Sphere& s : scene.spheres) add(ObjectKind::kSphere, s.centre_S, s.centre_S, s.radius, s.material);
  for (const objects::Rod& r : scene.rods) add(ObjectKind::kRod, r.end0_S, r.end1_S, r.radius, r.material);
  return out;
}

bool ObjectTable::apply(const ObjectStateMessage& m) {
  const bool known_kind = m.kind == ObjectKind::kSphere || m.kind == ObjectKind::kRod;
  if (m.present && (!known_kind || !m.end0_S.allFinite() || !m.end1_S.allFinite() || !std::isfinite(m.radius) ||
                    !(m.radius > 0.0))) {
    ++malformed_;
    return false;
  }
  if (m.session != session_) {
    objects_.clear();
    session_ = m.session;
  }
  ++changes_;
  if (!m.present) return objects_.erase(m.id) > 0;
  objects_[m.id] = m;
  return true;
}

objects::Scene ObjectTable::scene() const {
  objects::Scene s;
  for (const auto& [id, m] : objects_) {
    objects::add_object(s, m.kind == ObjectKind::kSphere ? objects::ObjectKind::kSphere : objects::ObjectKind::kRod,
                        m.end0_S, m.end1_S, m.radius, m.material);
  }
  return s;
}

}  // namespace telenano::net
