#include "telenano/objects/detect_report.hpp"

#include <nlohmann/json.hpp>

namespace telenano::objects {

nlohmann::json detection_report(const Detection& d) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < d.particles.size(); ++i) {
    const DetectedParticle& p = d.particles[i];
    list.push_back({{"id", i + 1},
                    {"type", "sphere"},
                    {"x", p.x},
                    {"y", p.y},
                    {"radius", p.radius},
                    {"height", p.height},
                    {"base_z", p.base_z},
                    {"width", p.width}});
  }
  return {{"count", d.particles.size()}, {"objects", list}};
}

}  // namespace telenano::objects
