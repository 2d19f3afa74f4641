// libFuzzer target: the governance and permissions documents' XML
// (net/security.hpp) on arbitrary text: each call returns (a verdict, a
// role, a subject) and throws nothing.
#include <cstddef>
#include <cstdint>
#include <string>

#include "telenano/net/security.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string why;
  (void)telenano::net::xml_well_formed(text, why);
  (void)telenano::net::permissions_role(text);
  (void)telenano::net::permissions_subject(text);
  return 0;
}
