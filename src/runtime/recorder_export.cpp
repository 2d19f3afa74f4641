#include "telenano/runtime/recorder_export.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/physics/materials.hpp"

#if TELENANO_HAVE_HDF5
#include <hdf5.h>
#endif

namespace telenano::runtime {

namespace {
// The fields of LoopSample as exported: name, unit, accessor.
struct ScalarField {
  const char* name;
  const char* unit;
  double (*get)(const LoopSample&);
};
struct VectorField {
  const char* name;
  const char* unit;
  const Triple& (*get)(const LoopSample&);
};

const VectorField kVectors[] = {
    {"p_DM", "m", [](const LoopSample& s) -> const Triple& { return s.p_DM; }},
    {"v_DM", "m/s", [](const LoopSample& s) -> const Triple& { return s.v_DM; }},
    {"p_ST_cmd", "m", [](const LoopSample& s) -> const Triple& { return s.p_ST_cmd; }},
    {"p_ST", "m", [](const LoopSample& s) -> const Triple& { return s.p_ST; }},
    {"f_T_S", "N", [](const LoopSample& s) -> const Triple& { return s.f_T_S; }},
    {"f_fed_S", "N", [](const LoopSample& s) -> const Triple& { return s.f_fed_S; }},
    {"f_DM", "N", [](const LoopSample& s) -> const Triple& { return s.f_DM; }},
};
const ScalarField kScalars[] = {
    {"deflection", "m", [](const LoopSample& s) { return s.deflection; }},
    {"passivity_energy", "J", [](const LoopSample& s) { return s.passivity_energy; }},
};
// Unsigned integer fields, unitless; `bytes` is their width in the record.
struct IntegerField {
  const char* name;
  std::size_t bytes;
  std::uint64_t (*get)(const LoopSample&);
};
const IntegerField kIntegers[] = {
    {"buttons", 4, [](const LoopSample& s) -> std::uint64_t { return s.buttons; }},
    {"flags", 4, [](const LoopSample& s) -> std::uint64_t { return s.flags; }},
    {"contact", 1, [](const LoopSample& s) -> std::uint64_t { return s.contact; }},
    {"device_status", 1, [](const LoopSample& s) -> std::uint64_t { return s.device_status; }},
    {"control_status", 1, [](const LoopSample& s) -> std::uint64_t { return s.control_status; }},
};

std::string csv_text(const char* text) {
  std::string s(text, strnlen(text, sizeof(EventRecord::text)));
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}
// A CSV file at `out`: the header line, then row(record) for each record
// (each row ends with its newline). Throws FileError.
template <class R, class Row>
void write_rows(const std::filesystem::path& out, const char* header, const std::vector<R>& records, Row&& row) {
  std::ofstream f(out);
  if (!f) throw FileError(out.string(), "cannot create CSV file");
  f << header << '\n';
  for (const R& r : records) f << row(r);
  f.close();
  if (!f) throw FileError(out.string(), "write failed");
}

// The materials table's name of index `i` ("?" outside it: a damaged record).
std::string material_name(std::uint16_t i) {
  const auto table = physics::materials();
  return i < table.size() ? std::string(table[i].name) : std::string("?");
}

}  // namespace

const std::vector<SampleColumn>& sample_columns() {
  static const std::vector<SampleColumn> columns = [] {
    std::vector<SampleColumn> c{{"t", "s", false}, {"tick", "", true}};
    for (const auto& v : kVectors)
      for (const char* axis : {"_x", "_y", "_z"}) c.push_back({std::string(v.name) + axis, v.unit, false});
    for (const auto& sc : kScalars) c.push_back({sc.name, sc.unit, false});
    for (const auto& i : kIntegers) c.push_back({i.name, "", true});
    return c;
  }();
  return columns;
}

void sample_values(const LoopSample& s, std::span<double> row) noexcept {
  std::size_t k = 0;
  row[k++] = s.t;
  row[k++] = static_cast<double>(s.tick);
  for (const auto& v : kVectors)
    for (double x : v.get(s)) row[k++] = x;
  for (const auto& sc : kScalars) row[k++] = sc.get(s);
  for (const auto& i : kIntegers) row[k++] = static_cast<double>(i.get(s));
}

std::filesystem::path export_csv(const Recording& rec, const std::filesystem::path& out) {
  std::ofstream f(out);
  if (!f) throw FileError(out.string(), "cannot create CSV file");
  const std::vector<SampleColumn>& columns = sample_columns();
  for (std::size_t k = 0; k < columns.size(); ++k) f << (k == 0 ? "" : ",") << columns[k].name;
  f << '\n';
  std::string line;
  std::vector<double> row(columns.size());
  for (const LoopSample& s : rec.samples) {
    sample_values(s, row);
    line.clear();
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (k > 0) line += ',';
      // tick counts beyond 2^53 ticks (285 years at 1 kHz) are not exact.
      if (columns[k].integer)
        line += fmt::format("{}", static_cast<std::uint64_t>(row[k]));
      else
        line += fmt::format("{:.17g}", row[k]);
    }
    line += '\n';
    f << line;
  }
  f.close();
  if (!f) throw FileError(out.string(), "write failed");

  std::filesystem::path events = out;
  events.replace_extension(".events.csv");
  write_rows(events, "t,tick,code,value,text", rec.events, [](const EventRecord& ev) {
    return fmt::format("{:.17g},{},{},{:.17g},{}\n", ev.t, ev.tick, ev.code, ev.value, csv_text(ev.text));
  });
  if (!rec.objects.empty()) export_objects_csv(rec, objects_csv_path(out));
  if (!rec.fixtures.empty()) export_fixtures_csv(rec, fixtures_csv_path(out));
  return events;
}

std::filesystem::path fixtures_csv_path(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  return p.replace_extension(".fixtures.csv");
}

void export_fixtures_csv(const Recording& rec, const std::filesystem::path& out) {
  write_rows(out, "t,tick,f_DM_x,f_DM_y,f_DM_z,dp_ST_x,dp_ST_y,dp_ST_z,hold_z,force_limit,active,acting", rec.fixtures,
             [](const FixtureRecord& r) {
               return fmt::format("{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{}\n",
                                  r.t, r.tick, r.f_DM[0], r.f_DM[1], r.f_DM[2], r.dp_ST[0], r.dp_ST[1], r.dp_ST[2],
                                  r.hold_z, r.force_limit, r.active, r.acting);
             });
}

std::filesystem::path objects_csv_path(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  return p.replace_extension(".objects.csv");
}

void export_objects_csv(const Recording& rec, const std::filesystem::path& out) {
  write_rows(out, "t,tick,id,kind,mode,present,x0,y0,z0,x1,y1,z1,radius,peak_strain,material", rec.objects,
             [](const ObjectRecord& o) {
               return fmt::format(
                   "{:.17g},{},{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", o.t,
                   o.tick, o.id, o.kind == 0 ? "sphere" : "rod", o.mode, o.present, o.end0_S[0], o.end0_S[1],
                   o.end0_S[2], o.end1_S[0], o.end1_S[1], o.end1_S[2], o.radius, o.peak_strain,
                   material_name(o.material));
             });
}

#if TELENANO_HAVE_HDF5

bool has_hdf5() noexcept { return true; }

namespace {
// Closes an HDF5 id when it goes out of scope.
class H5Id {
 public:
  H5Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~H5Id() {
    if (id_ >= 0) close_(id_);
  }
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

class Writer {
 public:
  explicit Writer(const std::filesystem::path& path)
      : path_(path.string()), file_(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose) {
    check(file_.get(), "cannot create HDF5 file");
  }

  hid_t file() const { return file_.get(); }

  void check(hid_t id, const std::string& what) const {
    if (id < 0) throw FileError(path_, "HDF5: " + what);
  }
  void check_status(herr_t status, const std::string& what) const {
    if (status < 0) throw FileError(path_, "HDF5: " + what);
  }

  void string_attribute(hid_t where, const char* name, const std::string& value) const {
    H5Id type(H5Tcopy(H5T_C_S1), H5Tclose);
    check(type.get(), "string type");
    check_status(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "string size");
    H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
    H5Id attr(H5Acreate2(where, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    check(attr.get(), std::string("attribute ") + name);
    const std::string padded = value.empty() ? std::string(1, '\0') : value;
    check_status(H5Awrite(attr.get(), type.get(), padded.data()), std::string("attribute ") + name);
  }

  template <class T>
  void scalar_attribute(hid_t where, const char* name, hid_t type, T value) const {
    H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
    H5Id attr(H5Acreate2(where, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    check(attr.get(), std::string("attribute ") + name);
    check_status(H5Awrite(attr.get(), type, &value), std::string("attribute ") + name);
  }

  // Writes an N (cols = 1) or N x cols dataset of `type` from `data`.
  void dataset(hid_t group, const char* name, hid_t type, const void* data, std::size_t rows, std::size_t cols,
               const char* unit) const {
    const hsize_t dims[2] = {rows, cols};
    H5Id space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
    check(space.get(), std::string("dataspace ") + name);
    H5Id set(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    check(set.get(), std::string("dataset ") + name);
    if (rows > 0)
      check_status(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), std::string("write ") + name);
    if (unit != nullptr) string_attribute(set.get(), "unit", unit);
  }

  // A group at the file's root.
  H5Id group(const char* name) const {
    const hid_t id = H5Gcreate2(file(), name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    check(id, std::string("group /") + name);
    return H5Id(id, H5Gclose);
  }

  // The columns every group starts with: t [s] and the tick.
  template <class R>
  void time_columns(hid_t group, const std::vector<R>& records) const {
    column<double>(
        group, "t", H5T_NATIVE_DOUBLE, records, [](const R& r) { return r.t; }, "s");
    column<std::uint64_t>(group, "tick", H5T_NATIVE_UINT64, records, [](const R& r) { return r.tick; });
  }

  // One field of every record as an N dataset of `type` (T its C type).
  template <class T, class R, class Get>
  void column(hid_t group, const char* name, hid_t type, const std::vector<R>& records, Get&& get,
              const char* unit = nullptr) const {
    std::vector<T> col(records.size());
    for (std::size_t i = 0; i < records.size(); ++i) col[i] = static_cast<T>(get(records[i]));
    dataset(group, name, type, col.data(), records.size(), 1, unit);
  }

 private:
  std::string path_;
  H5Id file_;
};
}  // namespace

void export_hdf5(const Recording& rec, const std::filesystem::path& out) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported through FileError
  Writer w(out);
  w.scalar_attribute<std::uint32_t>(w.file(), "format_version", H5T_NATIVE_UINT32, rec.version);
  w.scalar_attribute<double>(w.file(), "sample_rate", H5T_NATIVE_DOUBLE, rec.sample_rate);
  w.scalar_attribute<std::int64_t>(w.file(), "created_unix_ns", H5T_NATIVE_INT64, rec.created_unix_ns);
  w.scalar_attribute<std::uint64_t>(w.file(), "tail_bytes_dropped", H5T_NATIVE_UINT64, rec.tail_bytes_dropped);
  w.string_attribute(w.file(), "description", rec.description);

  const std::size_t n = rec.samples.size();
  {
    const H5Id g = w.group("samples");
    w.time_columns(g.get(), rec.samples);
    std::vector<double> mat(3 * n);
    for (const auto& v : kVectors) {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 3; ++k) mat[3 * i + k] = v.get(rec.samples[i])[k];
      w.dataset(g.get(), v.name, H5T_NATIVE_DOUBLE, mat.data(), n, 3, v.unit);
    }
    for (const auto& s : kScalars) w.column<double>(g.get(), s.name, H5T_NATIVE_DOUBLE, rec.samples, s.get, s.unit);
    for (const auto& f : kIntegers) {
      if (f.bytes == 4) {
        w.column<std::uint32_t>(g.get(), f.name, H5T_NATIVE_UINT32, rec.samples, f.get);
      } else {
        w.column<std::uint8_t>(g.get(), f.name, H5T_NATIVE_UINT8, rec.samples, f.get);
      }
    }
  }
  {
    const std::size_t m = rec.events.size();
    const H5Id g = w.group("events");
    w.time_columns(g.get(), rec.events);
    w.column<std::uint32_t>(g.get(), "code", H5T_NATIVE_UINT32, rec.events,
                            [](const EventRecord& e) { return e.code; });
    w.column<double>(g.get(), "value", H5T_NATIVE_DOUBLE, rec.events, [](const EventRecord& e) { return e.value; });
    H5Id type(H5Tcopy(H5T_C_S1), H5Tclose);
    w.check_status(H5Tset_size(type.get(), sizeof(EventRecord::text)), "text type");
    std::vector<char> text(m * sizeof(EventRecord::text));
    for (std::size_t i = 0; i < m; ++i)
      std::memcpy(text.data() + i * sizeof(EventRecord::text), rec.events[i].text, sizeof(EventRecord::text));
    w.dataset(g.get(), "text", type.get(), text.data(), m, 1, nullptr);
  }
  {
    const H5Id g = w.group("objects");
    w.time_columns(g.get(), rec.objects);
    w.column<std::uint32_t>(g.get(), "id", H5T_NATIVE_UINT32, rec.objects, [](const ObjectRecord& o) { return o.id; });
    w.column<std::uint8_t>(g.get(), "kind", H5T_NATIVE_UINT8, rec.objects,
                           [](const ObjectRecord& o) { return o.kind; });
    w.column<std::uint8_t>(g.get(), "mode", H5T_NATIVE_UINT8, rec.objects,
                           [](const ObjectRecord& o) { return o.mode; });
    w.column<std::uint8_t>(g.get(), "present", H5T_NATIVE_UINT8, rec.objects,
                           [](const ObjectRecord& o) { return o.present; });
    const std::size_t k = rec.objects.size();
    std::vector<double> ends(3 * k);
    for (const auto end : {&ObjectRecord::end0_S, &ObjectRecord::end1_S}) {
      for (std::size_t i = 0; i < k; ++i)
        for (std::size_t c = 0; c < 3; ++c) ends[3 * i + c] = (rec.objects[i].*end)[c];
      w.dataset(g.get(), end == &ObjectRecord::end0_S ? "end0" : "end1", H5T_NATIVE_DOUBLE, ends.data(), k, 3, "m");
    }
    w.column<double>(
        g.get(), "radius", H5T_NATIVE_DOUBLE, rec.objects, [](const ObjectRecord& o) { return o.radius; }, "m");
    w.column<double>(g.get(), "peak_strain", H5T_NATIVE_DOUBLE, rec.objects,
                     [](const ObjectRecord& o) { return o.peak_strain; });
    w.column<std::uint16_t>(g.get(), "material", H5T_NATIVE_UINT16, rec.objects,
                            [](const ObjectRecord& o) { return o.material; });
  }
  {
    const H5Id g = w.group("fixtures");
    w.time_columns(g.get(), rec.fixtures);
    const std::size_t k = rec.fixtures.size();
    std::vector<double> v(3 * k);
    for (const auto& [name, field, unit] :
         {std::tuple{"f_DM", &FixtureRecord::f_DM, "N"}, std::tuple{"dp_ST", &FixtureRecord::dp_ST, "m"}}) {
      for (std::size_t i = 0; i < k; ++i)
        for (std::size_t c = 0; c < 3; ++c) v[3 * i + c] = (rec.fixtures[i].*field)[c];
      w.dataset(g.get(), name, H5T_NATIVE_DOUBLE, v.data(), k, 3, unit);
    }
    w.column<double>(
        g.get(), "hold_z", H5T_NATIVE_DOUBLE, rec.fixtures, [](const FixtureRecord& r) { return r.hold_z; }, "m");
    w.column<double>(
        g.get(), "force_limit", H5T_NATIVE_DOUBLE, rec.fixtures, [](const FixtureRecord& r) { return r.force_limit; },
        "N");
    w.column<std::uint32_t>(g.get(), "active", H5T_NATIVE_UINT32, rec.fixtures,
                            [](const FixtureRecord& r) { return r.active; });
    w.column<std::uint32_t>(g.get(), "acting", H5T_NATIVE_UINT32, rec.fixtures,
                            [](const FixtureRecord& r) { return r.acting; });
  }
  w.check_status(H5Fflush(w.file(), H5F_SCOPE_GLOBAL), "flush");
}

#else

bool has_hdf5() noexcept { return false; }

void export_hdf5(const Recording&, const std::filesystem::path& out) {
  throw Error(out.string() + ": this telenano was built without HDF5 (install libhdf5-dev and reconfigure)");
}

#endif

}  // namespace telenano::runtime
