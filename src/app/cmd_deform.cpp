// `telenano deform --surface SPEC --at X,Y (--depth D | --load P) --out FILE`:
// one fuzzy deformation (paper Sec. 4.2.1) written as .gsf or .gwy for
// inspection in Gwyddion; `telenano deform --report [--json]`: the shape
// comparison against the Boussinesq half-space (docs/deformation.md).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "flag_names.hpp"
#include "parse_values.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/deformation/contact_dent.hpp"
#include "telenano/deformation/elastic_reference.hpp"
#include "telenano/deformation/surface_deformer.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/sampling.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/surface/write_gwy.hpp"

namespace telenano::app {
namespace {

struct DeformOptions {
  std::string surface;
  std::string at;
  std::optional<double> depth;
  std::optional<double> load;
  double radius = 30e-9;
  std::string material;
  std::optional<double> youngs_modulus;
  std::optional<double> poisson;
  std::string tip_material = "Si";
  std::string out;
  bool report = false;
  bool json = false;
};

// Errors name the flags (the library names its request's fields).
constexpr FlagName kDentFlags[] = {{"radius", "--radius"},     {"tip_material", "--tip-material"},
                                   {"material", "--material"}, {"youngs_modulus", "--youngs-modulus"},
                                   {"poisson", "--poisson"},   {"depth", "--depth"},
                                   {"load", "--load"}};

deformation::DentChoice choose_dent(const DeformOptions& o) {
  deformation::DentRequest r;
  r.radius = o.radius;
  r.tip_material = o.tip_material;
  r.material = o.material;
  r.youngs_modulus = o.youngs_modulus;
  r.poisson = o.poisson;
  r.depth = o.depth;
  r.load = o.load;
  return with_flag_names(kDentFlags, [&] { return deformation::choose_dent(r); });
}

void run_report(bool json) {
  const deformation::CalibrationReport rep = deformation::calibration_report();
  if (json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : rep.rows)
      rows.push_back({{"material", r.material},
                      {"load", r.load},
                      {"reduced_modulus", r.reduced_modulus},
                      {"contact_radius", r.contact_radius},
                      {"depth", r.depth},
                      {"spread", r.spread},
                      {"pixels", r.pixels},
                      {"rms_over_d0", r.rms},
                      {"max_abs_over_d0", r.max_abs}});
    print_json({{"k", rep.k},
                {"fitted_k", rep.fitted_k},
                {"continuum_rms_over_d0", rep.continuum_rms},
                {"curvature_match_rms_over_d0", rep.curvature_match_rms},
                {"bound", rep.bound},
                {"worst_rms_over_d0", rep.worst_rms},
                {"window_contact_radii", rep.window},
                {"pitch", rep.pitch},
                {"rows", rows}});
    return;
  }
  std::cout << fmt::format(
      "Fuzzy dent vs Boussinesq (Hertz pressure), Si tip R = 30 nm, RMS over r <= {} a, {:.2g} m pixels\n"
      "k = {:.4f} (fit {:.4f}); continuum RMS/d0 = {:.4f} (k = sqrt 2: {:.4f}); bound {:.3f}\n",
      rep.window, rep.pitch, rep.k, rep.fitted_k, rep.continuum_rms, rep.curvature_match_rms, rep.bound);
  std::cout << fmt::format("{:<12} {:>9} {:>10} {:>9} {:>9} {:>7} {:>9} {:>9}\n", "sample", "P [nN]", "E* [GPa]",
                           "a [nm]", "d0 [nm]", "px", "rms/d0", "max/d0");
  for (const auto& r : rep.rows)
    std::cout << fmt::format("{:<12} {:>9.3g} {:>10.3g} {:>9.3f} {:>9.4f} {:>7} {:>9.4f} {:>9.4f}\n", r.material,
                             r.load * 1e9, r.reduced_modulus * 1e-9, r.contact_radius * 1e9, r.depth * 1e9, r.pixels,
                             r.rms, r.max_abs);
  std::cout << fmt::format("worst RMS/d0 = {:.4f} (bound {:.3f})\n", rep.worst_rms, rep.bound);
}

void run_deform(const DeformOptions& o) {
  if (o.report) {
    run_report(o.json);
    return;
  }
  if (o.surface.empty()) throw InvalidParameter("--surface", "(missing)", "required (or use --report)");
  if (o.at.empty()) throw InvalidParameter("--at", "(missing)", "required: X,Y in metres (frame S)");
  if (o.depth.has_value() == o.load.has_value())
    throw InvalidParameter("--depth", o.depth ? "with --load" : "(missing)", "give exactly one of --depth and --load");
  const std::filesystem::path out = o.out;
  const std::string ext = out.extension().string();
  if (o.out.empty() || (ext != ".gsf" && ext != ".gwy"))
    throw InvalidParameter("--out", o.out, "must be a .gsf or .gwy file");
  const auto [x0, y0] = parse_numbers<2>("--at", o.at, ',', "must be X,Y in metres (frame S)");
  const deformation::DentChoice choice = choose_dent(o);

  surface::SurfaceFile file = surface::load_surface(o.surface);
  surface::HeightMap& scan = file.channels.front();
  if (!(x0 >= 0.0 && x0 <= scan.xreal && y0 >= 0.0 && y0 <= scan.yreal))
    throw InvalidParameter("--at", o.at,
                           fmt::format("outside the scan [0, {:g}] x [0, {:g}] m", scan.xreal, scan.yreal));
  if (choice.dent.depth <= 0.0)
    throw InvalidParameter(o.depth ? "--depth" : "--load", o.depth ? *o.depth : *o.load,
                           fmt::format("gives no dent (indentation {:g} m under adhesion)", choice.dent.depth));

  deformation::DeformerParams params;
  params.max_patch_half_width = 1024;  // offline: draw the whole dent, not the haptic loop's cap
  deformation::SurfaceDeformer deformer(std::move(scan), params);
  const deformation::TipContact contact{x0, y0, choice.dent.depth, choice.dent.contact_radius};
  const deformation::DeformationUpdate u = deformer.touch(contact);

  surface::HeightMap result = deformer.deformed();
  result.title += " (deformed)";
  // q = k a before the slope correction; the four sides after it.
  const double q = deformer.spread_per_contact_radius() * contact.contact_radius;
  const auto& rules = deformer.rules().rules;
  result.metadata.emplace_back("telenano:deform:at", fmt::format("{:.17g},{:.17g}", x0, y0));
  result.metadata.emplace_back("telenano:deform:depth", fmt::format("{:.17g}", contact.depth));
  result.metadata.emplace_back("telenano:deform:contact_radius", fmt::format("{:.17g}", contact.contact_radius));
  result.metadata.emplace_back("telenano:deform:model", choice.model);
  if (ext == ".gsf") {
    surface::write_gsf_file(out, result);
  } else {
    surface::write_gwy_file(out, std::span(&result, 1));
  }

  const double z_scan = surface::height_bilinear(deformer.scan(), x0, y0);
  if (o.json) {
    print_json(
        {{"surface", o.surface},
         {"out", out.string()},
         {"x0", x0},
         {"y0", y0},
         {"depth", contact.depth},
         {"contact_radius", contact.contact_radius},
         {"spread", q},
         {"side_spreads", {{"right", rules[0].qx}, {"left", rules[1].qx}, {"up", rules[0].qy}, {"down", rules[3].qy}}},
         {"model", choice.model},
         {"z_scan_at_contact", z_scan},
         {"z_at_contact", z_scan + deformation::rule_output(deformer.rules(), x0, y0)},
         {"patch",
          {{"row0", u.written.row0}, {"col0", u.written.col0}, {"rows", u.written.rows}, {"cols", u.written.cols}}},
         {"capped", u.capped}});
    return;
  }
  std::cout << fmt::format(
      "wrote {}: dent d0 = {:.4g} m, a = {:.4g} m, q = {:.4g} m ({}), patch {} x {} px at row {}, col {}{}\n",
      out.string(), contact.depth, contact.contact_radius, q, choice.model, u.written.rows, u.written.cols,
      u.written.row0, u.written.col0, u.capped ? " (capped)" : "");
}

const RegisterCommand kDeform("deform", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand(
      "deform",
      "Write one fuzzy surface deformation (paper Sec. 4.2.1) as .gsf/.gwy, or --report the shape "
      "comparison with the elastic half-space");
  auto o = std::make_shared<DeformOptions>();
  auto* where = cmd->add_option_group("Where", "The scan and the contact point");
  where->add_option("--surface", o->surface, "Scan: file path[,key=value...] or synthetic:NAME[,key=value...]");
  where->add_option("--at", o->at, "Contact point X,Y in frame S [m] (origin bottom-left of the scan)");
  auto* dent = cmd->add_option_group("Dent", "How deep, or under which load, and the tip");
  dent->add_option("--depth", o->depth, "Indentation d0 [m]");
  dent->add_option("--load", o->load, "Normal load P [N] instead of --depth (needs the sample's material)");
  dent->add_option("--radius", o->radius, "Tip radius R [m] (default 30e-9)");
  auto* materials =
      cmd->add_option_group("Materials", "The sample and the tip (physics table), or the sample's elastic constants");
  materials->add_option("--material", o->material, "Sample material from the physics table (Maugis-Dugdale dent)");
  materials->add_option("--youngs-modulus", o->youngs_modulus, "Sample Young's modulus E [Pa] (Hertz dent)");
  materials->add_option("--poisson", o->poisson, "Sample Poisson ratio nu [-] (with --youngs-modulus)");
  materials->add_option("--tip-material", o->tip_material, "Tip material from the physics table (default Si)");
  auto* output = cmd->add_option_group("Output", "The file written, or the report");
  output->add_option("--out", o->out, "Output file, .gsf or .gwy");
  output->add_flag("--report", o->report,
                   "Print the RMS shape difference to the Boussinesq reference over loads and materials");
  output->add_flag("--json", o->json, "Print JSON");
  cmd->callback([o] { run_deform(*o); });
});

}  // namespace
}  // namespace telenano::app
