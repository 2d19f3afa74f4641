// `telenano keys create-ca DIR | add DIR --role ROLE --name NAME | list DIR`:
// the lab's keystore for DDS Security (telenano/net/keystore.hpp): the CA
// and signed governance, one enclave per participant (an identity and the
// permissions of its role), and a listing that checks each enclave as a
// station would before it joins.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "telenano/net/keystore.hpp"

namespace telenano::app {
namespace {

struct KeysOptions {
  std::string dir;
  std::string role;
  std::string name;
  double days = 0.0;
  bool json = false;
};

void run_create_ca(const KeysOptions& o) {
  net::create_keystore(o.dir, o.days);
  std::cout << fmt::format(
      "keystore {}: CA public/ca.cert.pem (valid {} days), key private/ca.key.pem (0600), "
      "governance enclaves/governance.p7s\n",
      o.dir, o.days);
}

void run_add(const KeysOptions& o) {
  net::EnclaveSpec spec;
  spec.role = net::parse_role(o.role);
  spec.name = o.name.empty() ? o.role : o.name;
  spec.identity = net::valid_for_days(o.days);
  spec.permissions = spec.identity;
  const net::EnclaveFiles f = net::add_enclave(o.dir, spec);
  const net::EnclaveSummary s = net::check_enclave(f);
  std::cout << fmt::format("enclave {}: {} with the permissions of a {}, valid {} to {}\n", f.dir.string(), s.subject,
                           s.role, s.not_before, s.not_after);
}

void run_list(const KeysOptions& o) {
  const std::vector<net::EnclaveInfo> list = net::list_enclaves(o.dir);
  if (o.json) {
    nlohmann::json doc = nlohmann::json::array();
    for (const auto& e : list)
      doc.push_back({{"name", e.name},
                     {"role", e.role},
                     {"subject", e.subject},
                     {"not_before", e.not_before},
                     {"not_after", e.not_after},
                     {"usable", e.usable},
                     {"problem", e.problem}});
    print_json(doc);
    return;
  }
  if (list.empty()) std::cout << "no enclaves (add one with `telenano keys add`)\n";
  for (const auto& e : list)
    std::cout << fmt::format("{:<16} {:<6} {:<20} {} .. {}  {}\n", e.name, e.role, e.subject, e.not_before, e.not_after,
                             e.usable ? "ok" : "NOT USABLE: " + e.problem);
}

const RegisterCommand kKeys("keys", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("keys", "The lab's keystore for DDS Security (--security of the stations)");
  cmd->require_subcommand(1);

  auto ca = std::make_shared<KeysOptions>();
  ca->days = 3650.0;
  auto* create = cmd->add_subcommand("create-ca", "Make a keystore: the lab's CA and the signed governance");
  create->add_option("DIR", ca->dir, "Keystore folder (created)")->required();
  create->add_option("--days", ca->days, "CA validity [days]")->capture_default_str();
  create->callback([ca] { run_create_ca(*ca); });

  auto en = std::make_shared<KeysOptions>();
  en->days = 365.0;
  auto* add = cmd->add_subcommand("add", "Add (or renew) an enclave: a key, a certificate and the role's permissions");
  add->add_option("DIR", en->dir, "Keystore folder")->required();
  add->add_option("--role", en->role, "master (commands), slave (the station) or watch (reads only)")->required();
  add->add_option("--name", en->name, "Enclave name, the identity's CN (default: the role)");
  add->add_option("--days", en->days, "Certificate and permissions validity [days]")->capture_default_str();
  add->callback([en] { run_add(*en); });

  auto ls = std::make_shared<KeysOptions>();
  auto* list = cmd->add_subcommand("list", "List the enclaves, each checked as a station checks it");
  list->add_option("DIR", ls->dir, "Keystore folder")->required();
  list->add_flag("--json", ls->json, "Print JSON [{name, role, subject, not_before, not_after, usable, problem}]");
  list->callback([ls] { run_list(*ls); });
});

}  // namespace
}  // namespace telenano::app
