#include "telenano/master/device_specs.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "telenano/core/error.hpp"

namespace telenano::master {
namespace {
bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}
}  // namespace

const DeviceSpecEntry& find_device_spec(std::string_view name) {
  for (const auto& e : kDeviceSpecs)
    if (iequals(e.key, name) || iequals(e.spec.model, name)) return e;
  std::string known;
  for (const auto& e : kDeviceSpecs) {
    if (!known.empty()) known += ", ";
    known += e.key;
  }
  throw InvalidParameter("device", name, "unknown device; known: " + known);
}

}  // namespace telenano::master
