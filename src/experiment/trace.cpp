#include "telenano/experiment/trace.hpp"

#include <cstdio>
#include <memory>

#include "telenano/core/error.hpp"

namespace telenano::experiment {

TraceRow step_and_trace(runtime::TeleopStack& stack) {
  runtime::Session& s = stack.session();
  s.tick();
  const runtime::SessionSnapshot& snap = s.latest();
  TraceRow r;
  r.t = snap.t;
  r.p_DM = snap.device.p_DM;
  r.p_ST = snap.sensed.p_ST;
  r.deflection = snap.sensed.deflection;
  r.f_T_S = snap.sensed.f_T_S;
  r.f_DM = snap.out.f_DM;
  r.f_fed_S = snap.out.f_fed_S;
  const slave::SimulatedAfmTruth truth = stack.afm().truth();
  r.gap = truth.tip->gap_undeflected;
  r.base_height = truth.p_base_S.z() - stack.start().z();
  r.contact = snap.sensed.in_contact;
  if (const objects::ObjectWorld* w = stack.object_world(); w != nullptr && w->size() > 0) {
    r.object_S = w->object(0).centre_S();  // the session is stepped here, not on its thread
    r.object_mode = static_cast<std::uint8_t>(w->object(0).moving_mode);
    r.f_truth_S = truth.tip->f_T_S;
  }
  return r;
}

const std::vector<std::string>& trace_columns(bool with_object) {
  static const std::vector<std::string> plain{"t_s",           "master_x_m", "master_y_m",   "master_z_m", "slave_x_m",
                                              "slave_y_m",     "slave_z_m",  "deflection_m", "fx_N",       "fy_N",
                                              "fz_N",          "hand_fx_N",  "hand_fy_N",    "hand_fz_N",  "gap_m",
                                              "base_height_m", "contact",    "fed_fx_N",     "fed_fy_N",   "fed_fz_N"};
  static const std::vector<std::string> object = [] {
    std::vector<std::string> c = plain;
    for (const char* n : {"object_x_m", "object_y_m", "tip_fx_N", "tip_fy_N", "tip_fz_N"}) c.emplace_back(n);
    return c;
  }();
  return with_object ? object : plain;
}

void trace_values(const TraceRow& r, bool with_object, std::span<double> row) noexcept {
  const double v[] = {r.t,
                      r.p_DM.x(),
                      r.p_DM.y(),
                      r.p_DM.z(),
                      r.p_ST.x(),
                      r.p_ST.y(),
                      r.p_ST.z(),
                      r.deflection,
                      r.f_T_S.x(),
                      r.f_T_S.y(),
                      r.f_T_S.z(),
                      r.f_DM.x(),
                      r.f_DM.y(),
                      r.f_DM.z(),
                      r.gap,
                      r.base_height,
                      r.contact ? 1.0 : 0.0,
                      r.f_fed_S.x(),
                      r.f_fed_S.y(),
                      r.f_fed_S.z()};
  std::size_t k = 0;
  for (double x : v) row[k++] = x;
  if (!with_object) return;
  for (double x : {r.object_S.x(), r.object_S.y(), r.f_truth_S.x(), r.f_truth_S.y(), r.f_truth_S.z()}) row[k++] = x;
}

void write_trace_csv(const std::vector<TraceRow>& rows, const std::filesystem::path& path, bool with_object) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw FileError(path.string(), "cannot be written");
  const std::vector<std::string>& columns = trace_columns(with_object);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (k > 0) std::fputc(',', f.get());
    std::fputs(columns[k].c_str(), f.get());
  }
  std::fputc('\n', f.get());
  std::vector<double> row(columns.size());
  for (const TraceRow& r : rows) {
    trace_values(r, with_object, row);
    for (std::size_t k = 0; k < row.size(); ++k) std::fprintf(f.get(), k == 0 ? "%.17g" : ",%.17g", row[k]);
    std::fputc('\n', f.get());
  }
  if (std::ferror(f.get()) != 0 || std::fflush(f.get()) != 0) throw FileError(path.string(), "write failed");
}

}  // namespace telenano::experiment
