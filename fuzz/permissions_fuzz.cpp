// libFuzzer target: the governance and permissions documents' XML
// (net/security.hpp) on arbitrary text: each call returns a verdict, a role
// and a subject, throws nothing, and the one read of a permissions document
// agrees with the well-formedness check (a document that is not XML grants
// nothing).
#include <cstddef>
#include <cstdint>
#include <string>

#include "telenano/net/security.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string why;
  const bool well_formed = telenano::net::xml_well_formed(text, why);
  const telenano::net::PermissionsDocument d = telenano::net::read_permissions(text);
  if (d.well_formed != well_formed) __builtin_trap();
  if (!d.well_formed && (!d.role.empty() || !d.subject.empty() || d.why.empty())) __builtin_trap();
  if (!d.role.empty() && d.role != "master" && d.role != "slave" && d.role != "watch") __builtin_trap();
  return 0;
}
