#include "telenano/runtime/recorder_export.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/physics/materials.hpp"
#include "temp_path.hpp"

#if TELENANO_HAVE_HDF5
#include <hdf5.h>
#endif

namespace telenano::runtime {
namespace {

Recording small_recording() {
  Recording r;
  r.version = 1;
  r.sample_rate = 1000.0;
  r.description = "export test";
  for (int i = 0; i < 3; ++i) {
    LoopSample s;
    s.t = 1e-3 * i;
    s.tick = static_cast<std::uint64_t>(i);
    s.p_DM = {0.1 * i, 0.2, 0.3};
    s.f_T_S = {0.0, 0.0, 1.5e-9 * i};
    s.f_fed_S = {0.0, 0.0, 1.25e-9 * i};
    s.contact = i == 2 ? 1 : 0;
    r.samples.push_back(s);
  }
  r.events.push_back(make_event(0.0, 0, EventCode::kNote, 2.5, "say \"hi\""));
  return r;
}

Recording with_objects() {
  Recording r = small_recording();
  r.version = 2;
  ObjectRecord o;
  o.t = 1e-3;
  o.tick = 1;
  o.id = 3;
  o.kind = 1;
  o.mode = 4;
  o.end0_S = {1e-6, 2e-6, 1e-9};
  o.end1_S = {1.5e-6, 2e-6, 1e-9};
  o.radius = 1e-9;
  o.peak_strain = 0.01;
  o.material = static_cast<std::uint16_t>(physics::materials().size() - 1);
  r.objects.push_back(o);
  return r;
}

TEST(RecorderExport, CsvHasAHeaderAndOneRowPerTickAtFullPrecision) {
  const auto out = test::temp_path("export.csv");
  const auto events = export_csv(small_recording(), out);
  std::ifstream in(out);
  std::string header, row0, row1, row2, extra;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header.rfind("t,tick,p_DM_x,p_DM_y,p_DM_z,v_DM_x", 0), 0u) << header;
  EXPECT_NE(header.find(",contact,device_status,control_status"), std::string::npos);
  // The sensed force, then the force fed back to the hand.
  EXPECT_NE(header.find(",f_T_S_z,f_fed_S_x,f_fed_S_y,f_fed_S_z,f_DM_x,"), std::string::npos) << header;
  const auto column = [](const std::string& line, std::size_t index) {
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t i = 0; i <= index; ++i) std::getline(ss, cell, ',');
    return std::stod(cell);
  };
  const auto index_of = [&](const std::string& name) {
    const std::string before = header.substr(0, header.find("," + name + ","));
    return static_cast<std::size_t>(std::count(before.begin(), before.end(), ',')) + 1;
  };
  EXPECT_EQ(column(row2, index_of("f_T_S_z")), small_recording().samples[2].f_T_S[2]);
  EXPECT_EQ(column(row2, index_of("f_fed_S_z")), small_recording().samples[2].f_fed_S[2]);
  EXPECT_EQ(row1.rfind("0.001,1,0.10000000000000001,0.20000000000000001,", 0), 0u) << row1;
  EXPECT_EQ(events.filename().string(), out.stem().string() + ".events.csv");
  std::ifstream ev(events);
  std::string eh, e0;
  std::getline(ev, eh);
  std::getline(ev, e0);
  EXPECT_EQ(eh, "t,tick,code,value,text");
  EXPECT_EQ(e0, "0,0,7,2.5,\"say \"\"hi\"\"\"");
  std::filesystem::remove(out);
  std::filesystem::remove(events);
}

// The samples CSV's columns, which the Python API's Recording.samples() keys
// too: one value each, integers exact.
TEST(RecorderExport, SampleColumnsGiveOneValueEach) {
  const auto& c = sample_columns();
  ASSERT_EQ(c.size(), 2u + 7u * 3u + 2u + 5u);
  EXPECT_EQ(c[0].name, "t");
  EXPECT_EQ(c[1].name, "tick");
  EXPECT_TRUE(c[1].integer);
  EXPECT_EQ(c.back().name, "control_status");
  LoopSample s;
  s.t = 0.25;
  s.tick = 123456789;
  s.f_T_S = {1.0, 2.0, 3.0};
  s.control_status = 2;
  std::vector<double> v(c.size());
  sample_values(s, v);
  EXPECT_EQ(v[0], 0.25);
  EXPECT_EQ(v[1], 123456789.0);
  const auto at = [&](const char* name) {
    for (std::size_t k = 0; k < c.size(); ++k)
      if (c[k].name == name) return v[k];
    ADD_FAILURE() << name;
    return 0.0;
  };
  EXPECT_EQ(at("f_T_S_y"), 2.0);
  EXPECT_EQ(at("control_status"), 2.0);
}

TEST(RecorderExport, ObjectStatesGoToTheirOwnCsvWithTheMaterialsName) {
  const auto out = test::temp_path("export-objects.csv");
  const auto events = export_csv(with_objects(), out);
  const auto objects = objects_csv_path(out);
  EXPECT_EQ(objects.filename().string(), out.stem().string() + ".objects.csv");
  std::ifstream in(objects);
  std::string header, row, extra;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header, "t,tick,id,kind,mode,present,x0,y0,z0,x1,y1,z1,radius,peak_strain,material");
  const std::string last(physics::materials().back().name);
  EXPECT_EQ(row,
            "0.001,1,3,rod,4,1,9.9999999999999995e-07,1.9999999999999999e-06,1.0000000000000001e-09,"
            "1.5e-06,1.9999999999999999e-06,1.0000000000000001e-09,1.0000000000000001e-09,0.01," +
                last)
      << row;
  // Without objects there is no objects file.
  std::filesystem::remove(objects);
  export_csv(small_recording(), out);
  EXPECT_FALSE(std::filesystem::exists(objects));
  std::filesystem::remove(out);
  std::filesystem::remove(events);
}

#if TELENANO_HAVE_HDF5
TEST(RecorderExport, Hdf5HoldsTheObjectStates) {
  const auto out = test::temp_path("export-objects.h5");
  export_hdf5(with_objects(), out);
  const hid_t f = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "/objects/end1", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  double e[3] = {};
  ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, e), 0);
  EXPECT_EQ(e[0], 1.5e-6);
  H5Dclose(d);
  const hid_t id = H5Dopen2(f, "/objects/id", H5P_DEFAULT);
  std::uint32_t ids[1] = {0};
  ASSERT_GE(H5Dread(id, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids), 0);
  EXPECT_EQ(ids[0], 3u);
  H5Dclose(id);
  H5Fclose(f);
  std::filesystem::remove(out);
}

TEST(RecorderExport, Hdf5ReadsBackWithTheHdf5Library) {
  ASSERT_TRUE(has_hdf5());
  const auto out = test::temp_path("export.h5");
  export_hdf5(small_recording(), out);
  const hid_t f = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "/samples/p_DM", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t space = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  EXPECT_EQ(H5Sget_simple_extent_ndims(space), 2);
  H5Sget_simple_extent_dims(space, dims, nullptr);
  EXPECT_EQ(dims[0], 3u);
  EXPECT_EQ(dims[1], 3u);
  double p[9] = {};
  ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, p), 0);
  EXPECT_DOUBLE_EQ(p[3], 0.1);  // row 1, x
  EXPECT_DOUBLE_EQ(p[8], 0.3);
  H5Sclose(space);
  H5Dclose(d);
  const hid_t c = H5Dopen2(f, "/samples/contact", H5P_DEFAULT);
  unsigned char contact[3] = {9, 9, 9};
  ASSERT_GE(H5Dread(c, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, contact), 0);
  EXPECT_EQ(contact[2], 1);
  EXPECT_EQ(contact[0], 0);
  H5Dclose(c);
  const hid_t a = H5Aopen(f, "sample_rate", H5P_DEFAULT);
  double rate = 0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &rate);
  EXPECT_DOUBLE_EQ(rate, 1000.0);
  H5Aclose(a);
  H5Fclose(f);
  std::filesystem::remove(out);
}
#endif

}  // namespace
}  // namespace telenano::runtime
