#include "telenano/experiment/trace.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "temp_path.hpp"

namespace telenano::experiment {
namespace {

runtime::StackConfig small() {
  runtime::StackConfig c;
  c.surface = "synthetic:tips,xres=64,yres=64";
  return c;
}

// A row is the tick's snapshot and the instrument's truth: one period of
// loop time per tick, the tip apex 20 nm above the start point (the stack's
// start clearance), out of contact.
TEST(Trace, ARowIsTheTicksSnapshotAndTheInstrumentsTruth) {
  runtime::TeleopStack stack(small());
  const TraceRow a = step_and_trace(stack);
  const TraceRow b = step_and_trace(stack);
  const double period = stack.session().period();
  EXPECT_NEAR(b.t - a.t, period, 1e-12);
  const runtime::SessionSnapshot& s = stack.session().latest();
  EXPECT_EQ(b.t, s.t);
  EXPECT_EQ(b.p_DM, s.device.p_DM);
  EXPECT_EQ(b.p_ST, s.sensed.p_ST);
  EXPECT_EQ(b.f_T_S, s.sensed.f_T_S);
  EXPECT_EQ(b.f_DM, s.out.f_DM);
  EXPECT_EQ(b.f_fed_S, s.out.f_fed_S);
  EXPECT_FALSE(b.contact);
  EXPECT_NEAR(b.base_height, stack.config().start_clearance, 1e-9);
  EXPECT_GT(b.gap, 0.0);
}

// trace.csv: the header names each column with its unit, and every value
// reads back exactly (17 significant digits).
TEST(Trace, TheCsvNamesItsColumnsAndKeepsEveryDigit) {
  TraceRow r;
  r.t = 0.123456789012345678;
  r.p_DM = Vec3(1e-3 / 3.0, -2e-3, 3e-3);
  r.p_ST = Vec3(5e-6, 6e-6, 7e-9 / 7.0);
  r.deflection = 1.0 / 3.0 * 1e-9;
  r.f_T_S = Vec3(-1e-9, 2e-9, -80.7e-9);
  r.f_DM = Vec3(0.1, 0.2, 0.3);
  r.gap = 1e-10;
  r.base_height = -2e-10;
  r.contact = true;
  r.f_fed_S = Vec3(-0.5e-9, 1e-9, -79.9e-9);
  const auto path = test::temp_path("trace.csv");
  write_trace_csv({r, r}, path);
  std::ifstream f(path);
  std::string header, line;
  std::getline(f, header);
  EXPECT_EQ(header,
            "t_s,master_x_m,master_y_m,master_z_m,slave_x_m,slave_y_m,slave_z_m,deflection_m,"
            "fx_N,fy_N,fz_N,hand_fx_N,hand_fy_N,hand_fz_N,gap_m,base_height_m,contact,fed_fx_N,fed_fy_N,fed_fz_N");
  std::getline(f, line);
  std::vector<double> v;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
  ASSERT_EQ(v.size(), 20u);
  const std::vector<double> want{r.t,           r.p_DM.x(), r.p_DM.y(),    r.p_DM.z(),    r.p_ST.x(),
                                 r.p_ST.y(),    r.p_ST.z(), r.deflection,  r.f_T_S.x(),   r.f_T_S.y(),
                                 r.f_T_S.z(),   r.f_DM.x(), r.f_DM.y(),    r.f_DM.z(),    r.gap,
                                 r.base_height, 1.0,        r.f_fed_S.x(), r.f_fed_S.y(), r.f_fed_S.z()};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(v[i], want[i]) << "column " << i;
  std::filesystem::remove(path);
  EXPECT_THROW(write_trace_csv({r}, "/nonexistent-dir/trace.csv"), FileError);
}

// The columns trace.csv and the Python API share: the object columns after
// the plain ones, one value each.
TEST(Trace, ColumnsAndValuesMatch) {
  const auto& plain = trace_columns();
  const auto& object = trace_columns(true);
  ASSERT_EQ(plain.size(), 20u);
  ASSERT_EQ(object.size(), 25u);
  EXPECT_TRUE(std::equal(plain.begin(), plain.end(), object.begin()));
  EXPECT_EQ(object.back(), "tip_fz_N");
  TraceRow r;
  r.t = 1.5;
  r.contact = true;
  r.f_truth_S = Vec3(0.0, 0.0, -2.0);
  std::vector<double> v(object.size(), -99.0);
  trace_values(r, true, v);
  EXPECT_EQ(v[0], 1.5);
  EXPECT_EQ(v[16], 1.0);  // contact
  EXPECT_EQ(v.back(), -2.0);
}

}  // namespace
}  // namespace telenano::experiment
