// Contact mechanics: the exact Maugis-Dugdale pair in SI, its force curve
// and the fit of w and z0 to a measured pull-off and jump-in. Calls
// telenano::physics (contact_report.hpp: the same documents as
// `telenano contact md --json`).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "telenano/physics/contact_report.hpp"
#include "telenano/physics/force_curve.hpp"
#include "telenano/physics/maugis_dugdale.hpp"

namespace telenano::python {

namespace {

// The library's names of the pair's parameters, as the Python arguments call them.
constexpr ArgName kMdNames[] = {{"radius", "radius"},
                                {"tip.E", "youngs_modulus"},
                                {"tip.nu", "poisson"},
                                {"sample.E", "sample_youngs_modulus"},
                                {"sample.nu", "sample_poisson"},
                                {"work_of_adhesion", "work_of_adhesion"},
                                {"z0", "z0"},
                                {"sigma0", "sigma0"},
                                {"lambda", "radius (gives lambda)"},
                                {"start", "start"},
                                {"end", "end"},
                                {"points", "points"}};

physics::MaugisDugdaleParameters md_parameters(double radius, double youngs, double poisson, double work,
                                               std::optional<double> z0, std::optional<double> sigma0,
                                               std::optional<double> sample_youngs,
                                               std::optional<double> sample_poisson) {
  if (z0.has_value() == sigma0.has_value()) throw InvalidParameter("z0", "", "give exactly one of z0 and sigma0");
  physics::MaugisDugdaleParameters p;
  p.radius = radius;
  p.tip = {youngs, poisson};
  p.sample = {sample_youngs.value_or(youngs), sample_poisson.value_or(poisson)};
  p.work_of_adhesion = work;
  if (z0) p.z0 = *z0;
  if (sigma0) p.sigma0 = *sigma0;
  return p;
}

}  // namespace

void bind_contact(py::module_& m) {
  m.def(
      "contact_md",
      [](double radius, double youngs, double poisson, double work, std::optional<double> z0,
         std::optional<double> sigma0, std::optional<double> sample_youngs, std::optional<double> sample_poisson) {
        const auto p = md_parameters(radius, youngs, poisson, work, z0, sigma0, sample_youngs, sample_poisson);
        return to_python(
            with_arg_names(kMdNames, [&] { return physics::md_report(physics::MaugisDugdaleContact(p)); }));
      },
      py::arg("radius"), py::arg("youngs_modulus"), py::arg("poisson"), py::arg("work_of_adhesion"), py::kw_only(),
      py::arg("z0") = py::none(), py::arg("sigma0") = py::none(), py::arg("sample_youngs_modulus") = py::none(),
      py::arg("sample_poisson") = py::none(),
      "The exact Maugis-Dugdale pair in SI: the keys of `telenano contact md --json` (lambda, reduced_modulus, "
      "sigma0, h0, pull_off_force, jump_in_separation, jump_off_separation and the units).");
  py::module_ contact = m.def_submodule(
      "contact",
      "Contact mechanics: the nondimensional Maugis-Dugdale solution (as `telenano contact md --lambda`) "
      "and the SI tip-sample pair's force curve.");
  contact.def(
      "md",
      [](double lam, std::optional<double> load, std::optional<double> delta, std::optional<std::string> branch) {
        if (load.has_value() == delta.has_value())
          throw InvalidParameter("load", "", "give exactly one of load and delta (md_pull_off for the pull-off)");
        if (branch && !delta) throw InvalidParameter("branch", *branch, "applies to delta only");
        const std::string b = branch.value_or("retract");
        if (b != "retract" && b != "approach") throw InvalidParameter("branch", b, "must be 'retract' or 'approach'");
        std::optional<physics::MaugisDugdale> md;
        with_arg_names({{"lambda", "lam"}}, [&] { md.emplace(lam); });
        py::dict d;
        if (load) {
          const physics::MdBranchPoint p = with_arg_names({{"load", "load"}}, [&] { return md->solve_load(*load); });
          d["A"] = p.A;
          d["delta"] = p.delta;
          d["m"] = p.m;
          return d;
        }
        if (!std::isfinite(*delta)) throw InvalidParameter("delta", *delta, "must be a finite number");
        // Retract starts attached (coming from contact), approach starts free.
        physics::MdContactState state;
        state.attached = b == "retract";
        const auto p = md->force(*delta, state);
        if (state.clamped_inputs) throw InvalidParameter("delta", *delta, "is beyond the model's range");
        d["P"] = p.P;
        d["A"] = p.A;
        d["state"] = p.attached ? "attached" : "free";
        return d;
      },
      py::arg("lam"), py::arg("load") = py::none(), py::arg("delta") = py::none(), py::arg("branch") = py::none(),
      "The nondimensional Maugis-Dugdale contact of transition parameter `lam` (Johnson-Greenwood units): with "
      "`load` P/(pi w R), {A, delta, m} (load control); with `delta`, {P, A, state} on `branch` 'retract' (default, "
      "starts attached) or 'approach'. The keys of `telenano contact md --lambda L --load|--delta --json`.");
  contact.def(
      "md_pull_off",
      [](double lam) {
        return to_python(with_arg_names(
            {{"lambda", "lam"}}, [&] { return physics::md_points_report(physics::MaugisDugdale(lam).points()); }));
      },
      py::arg("lam"),
      "The characteristic points of one lambda, nondimensional: pull-off P_c, A_c under load control, jump-off "
      "delta_off, P_off under displacement control... (`telenano contact md --lambda L --pull-off --json`).");
  contact.def(
      "force_curve",
      [](double radius, double youngs, double poisson, double work, std::optional<double> z0,
         std::optional<double> sigma0, std::optional<double> sample_youngs, std::optional<double> sample_poisson,
         double start, double end, std::size_t points) {
        const auto p = md_parameters(radius, youngs, poisson, work, z0, sigma0, sample_youngs, sample_poisson);
        std::vector<physics::ForceCurveSample> curve;
        nlohmann::json summary;
        {
          py::gil_scoped_release release;
          with_arg_names(kMdNames, [&] {
            const physics::MaugisDugdaleContact model(p);
            curve = physics::approach_retract(model, start, end, points);
            summary = physics::curve_report(physics::summarize(curve), curve.size());
          });
        }
        const auto table = rows_array(curve.size(), 5, [&](std::size_t i, std::span<double> r) {
          const auto& s = curve[i];
          r[0] = s.separation;
          r[1] = s.force;
          r[2] = s.contact_radius;
          r[3] = s.attached ? 1.0 : 0.0;
          r[4] = s.approach ? 1.0 : 0.0;
        });
        py::dict d = columns_dict(table, {"separation_m", "force_N", "contact_radius_m", "attached", "approach"});
        d["summary"] = to_python(summary);
        return d;
      },
      py::arg("radius"), py::arg("youngs_modulus"), py::arg("poisson"), py::arg("work_of_adhesion"), py::kw_only(),
      py::arg("z0") = py::none(), py::arg("sigma0") = py::none(), py::arg("sample_youngs_modulus") = py::none(),
      py::arg("sample_poisson") = py::none(), py::arg("start") = 2e-9, py::arg("end") = -1e-9, py::arg("points") = 2001,
      "The rigid approach-retract curve (contact md --sweep): arrays separation_m, force_N, contact_radius_m, "
      "attached, approach (1 on the approach leg), and its summary (the --sweep JSON's curve keys).");
  m.def(
      "fit_adhesion",
      [](double pull_off_force, double jump_in_separation, double radius, double youngs, double poisson,
         std::optional<double> sample_youngs, std::optional<double> sample_poisson) {
        const physics::ElasticBody tip{youngs, poisson};
        const physics::ElasticBody sample{sample_youngs.value_or(youngs), sample_poisson.value_or(poisson)};
        physics::AdhesionFit f;
        {
          py::gil_scoped_release release;
          f = with_arg_names(
              kMdNames, [&] { return physics::fit_adhesion(radius, tip, sample, pull_off_force, jump_in_separation); });
        }
        py::dict d;
        d["work_of_adhesion"] = f.work_of_adhesion;
        d["z0"] = f.z0;
        d["lambda"] = f.lambda;
        d["pull_off_force"] = f.pull_off_force;
        d["jump_in_separation"] = f.jump_in_separation;
        d["iterations"] = f.iterations;
        return d;
      },
      py::arg("pull_off_force"), py::arg("jump_in_separation"), py::kw_only(), py::arg("radius"),
      py::arg("youngs_modulus"), py::arg("poisson"), py::arg("sample_youngs_modulus") = py::none(),
      py::arg("sample_poisson") = py::none(),
      "w [J/m^2] and z0 [m] of the MD pair whose pull-off force [N] and jump-in separation [m] these are "
      "(physics::fit_adhesion).");
}

}  // namespace telenano::python
