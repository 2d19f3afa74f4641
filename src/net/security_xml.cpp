// The governance and permissions documents' XML, read with libxml2: no
// network, no DTD loaded, no entity substituted (a document cannot pull in
// files or expand itself), and libxml2's own nesting limit (256 levels).
#include <climits>
#include <memory>
#include <mutex>

#include <fmt/format.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include "telenano/net/security.hpp"

namespace telenano::net {
namespace {

struct DocFree {
  void operator()(xmlDoc* d) const noexcept { xmlFreeDoc(d); }
};
using Doc = std::unique_ptr<xmlDoc, DocFree>;

// The first error of a parse (libxml2 goes on and reports the ones it
// causes after it): line and message.
struct FirstError {
  bool seen = false;
  int line = 0;
  std::string message;
};

void keep_first(void* ctx, xmlErrorPtr e) {
  auto* first = static_cast<FirstError*>(ctx);
  if (first->seen || e == nullptr) return;
  first->seen = true;
  first->line = e->line;
  first->message = e->message != nullptr ? e->message : "not XML";
  while (!first->message.empty() && (first->message.back() == '\n' || first->message.back() == ' '))
    first->message.pop_back();
}

Doc parse(const std::string& text, std::string& why) {
  static std::once_flag init;
  std::call_once(init, [] { xmlInitParser(); });
  if (text.empty()) {
    why = "an empty document";
    return nullptr;
  }
  if (text.size() > static_cast<std::size_t>(INT_MAX)) {
    why = "larger than 2 GiB";
    return nullptr;
  }
  // The handler is the calling thread's (libxml2 keeps it per thread).
  FirstError first;
  xmlSetStructuredErrorFunc(&first, keep_first);
  Doc d(xmlReadMemory(text.data(), static_cast<int>(text.size()), "document.xml", nullptr,
                      XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  if (!d) why = first.seen ? fmt::format("line {}: {}", first.line, first.message) : "not XML";
  return d;
}

// Calls f on every element below (and including) the siblings from n, in
// document order, until f returns true; the depth is libxml2's to bound.
template <class F>
bool visit(const xmlNode* n, F&& f) {
  for (; n != nullptr; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    if (f(n) || visit(n->children, f)) return true;
  }
  return false;
}

bool named(const xmlNode* n, const char* name) {
  return xmlStrEqual(n->name, reinterpret_cast<const xmlChar*>(name)) != 0;
}

std::string attribute(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (v == nullptr) return "";
  std::string out(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return out;
}

std::string content(const xmlNode* n) {
  xmlChar* v = xmlNodeGetContent(n);
  if (v == nullptr) return "";
  std::string out(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return out;
}

}  // namespace

bool xml_well_formed(const std::string& text, std::string& why) { return parse(text, why) != nullptr; }

PermissionsDocument read_permissions(const std::string& xml) {
  PermissionsDocument out;
  const Doc d = parse(xml, out.why);
  if (!d) return out;
  out.well_formed = true;
  bool have_subject = false;
  // One walk for both: the first telenano grant's role, the first subject_name.
  visit(xmlDocGetRootElement(d.get()), [&](const xmlNode* n) {
    if (out.role.empty() && named(n, "grant")) {
      const std::string g = attribute(n, "name");
      for (const char* r : {"master", "slave", "watch"})
        if (g == fmt::format("telenano_{}", r)) out.role = r;
    } else if (!have_subject && named(n, "subject_name")) {
      out.subject = content(n);
      have_subject = true;
    }
    return !out.role.empty() && have_subject;
  });
  return out;
}

}  // namespace telenano::net
