#include "telenano/objects/scene_file.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "telenano/core/error.hpp"
#include "telenano/core/text_file.hpp"

namespace telenano::objects {
namespace {

constexpr const char* kFormat = "scene";

// One [[sphere]] or [[rod]] table: typed values by key, every key checked
// against those the kind has.
class ObjectReader {
 public:
  ObjectReader(const toml::table& t, const std::string& file, std::string object)
      : table_(t), file_(file), object_(std::move(object)) {}

  void only(std::initializer_list<std::string_view> keys) const {
    for (const auto& [k, v] : table_) {
      bool known = false;
      for (std::string_view key : keys) known = known || k.str() == key;
      if (!known) {
        std::string list;
        for (std::string_view key : keys) list += fmt::format("{}{}", list.empty() ? "" : ", ", key);
        throw FormatError(file_, kFormat,
                          fmt::format("{}: unknown key '{}' (line {}); a {} has {}", object_, k.str(),
                                      v.source().begin.line, kind(), list));
      }
    }
  }
  double number(std::string_view key) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) throw FormatError(file_, kFormat, fmt::format("{}: {} is missing", object_, key));
    // An integer is a number too, also one past 2^53 that a double cannot hold exactly.
    if (const auto i = n->value_exact<std::int64_t>(); i && n->is_integer()) return static_cast<double>(*i);
    const auto v = n->value<double>();
    if (!v || !n->is_floating_point())
      throw FormatError(file_, kFormat,
                        fmt::format("{}: {} must be a number (line {})", object_, key, n->source().begin.line));
    return *v;
  }
  std::string string(std::string_view key) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) throw FormatError(file_, kFormat, fmt::format("{}: {} is missing", object_, key));
    const auto v = n->value_exact<std::string>();
    if (!v)
      throw FormatError(file_, kFormat,
                        fmt::format("{}: {} must be a string (line {})", object_, key, n->source().begin.line));
    return *v;
  }

  bool flag(std::string_view key, bool fallback) const {
    const toml::node* n = table_.get(key);
    if (n == nullptr) return fallback;
    const auto v = n->value_exact<bool>();
    if (!v)
      throw FormatError(file_, kFormat,
                        fmt::format("{}: {} must be true or false (line {})", object_, key, n->source().begin.line));
    return *v;
  }

 private:
  std::string_view kind() const { return std::string_view(object_).substr(0, object_.find(' ')); }

  const toml::table& table_;
  const std::string& file_;
  std::string object_;
};

// The [[kind]] array's tables, or none.
const toml::array* array_of(const toml::table& root, std::string_view kind, const std::string& file) {
  const toml::node* n = root.get(kind);
  if (n == nullptr) return nullptr;
  const toml::array* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables())
    throw FormatError(
        file, kFormat,
        fmt::format("'{}' must be an array of tables, [[{}]] (line {})", kind, kind, n->source().begin.line));
  return a;
}

// The i-th table of an array checked by array_of().
const toml::table& table_at(const toml::array& a, std::size_t i, const std::string& file) {
  const toml::table* t = a.get_as<toml::table>(i);
  if (t == nullptr) throw FormatError(file, kFormat, fmt::format("entry {} is not a table", i + 1));
  return *t;
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw FormatError(name, kFormat, fmt::format("line {}: {}", e.source().begin.line, e.description()));
  }
  for (const auto& [k, v] : root) {
    if (k.str() != "sphere" && k.str() != "rod")
      throw FormatError(name, kFormat,
                        fmt::format("unknown table or key '{}' (line {}); a scene has [[sphere]] and [[rod]]", k.str(),
                                    v.source().begin.line));
  }
  Scene s;
  if (const toml::array* spheres = array_of(root, "sphere", name)) {
    for (std::size_t i = 0; i < spheres->size(); ++i) {
      const ObjectReader r(table_at(*spheres, i, name), name, object_name("sphere", i, spheres->size()));
      r.only({"x", "y", "radius", "material"});
      Sphere o;
      o.centre_S = Vec3(r.number("x"), r.number("y"), 0.0);
      o.radius = r.number("radius");
      o.material = r.string("material");
      s.spheres.push_back(std::move(o));
    }
  }
  if (const toml::array* rods = array_of(root, "rod", name)) {
    for (std::size_t i = 0; i < rods->size(); ++i) {
      const ObjectReader r(table_at(*rods, i, name), name, object_name("rod", i, rods->size()));
      r.only({"x0", "y0", "x1", "y1", "radius", "material", "joined"});
      Rod o;
      o.end0_S = Vec3(r.number("x0"), r.number("y0"), 0.0);
      o.end1_S = Vec3(r.number("x1"), r.number("y1"), 0.0);
      o.radius = r.number("radius");
      o.material = r.string("material");
      o.joined = r.flag("joined", false);
      s.rods.push_back(std::move(o));
    }
  }
  // Sizes and materials here; the area and the overlaps once the substrate is known.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  validate(s, {-kInf, kInf, -kInf, kInf}, name);
  return s;
}

Scene load_scene(const std::filesystem::path& path) { return parse_scene(read_text_file(path), path.string()); }

Scene load_scene_on(const std::filesystem::path& path, const surface::HeightMap& substrate) {
  Scene s = load_scene(path);
  validate(s, area_of(substrate), path.string());
  rest_on(s, substrate, path.string());
  return s;
}

std::string format_scene(const Scene& scene) {
  // A material as a TOML string, escaped as toml++ writes it.
  const auto quoted = [](const std::string& text) {
    std::ostringstream out;
    out << toml::value<std::string>(text);
    return out.str();
  };
  // A TOML float with every digit: 3.2e16 written as %.17g is "32000000000000000",
  // an integer literal, so a float without '.' or an exponent gets ".0".
  const auto number = [](double v) {
    std::string t = fmt::format("{:.17g}", v);
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
    return t;
  };
  std::string out = "# telenano scene: objects on the substrate, frame S, SI units (docs/objects.md)\n";
  for (const Sphere& o : scene.spheres) {
    out += fmt::format("\n[[sphere]]\nx = {}  # centre [m]\ny = {}\nradius = {}  # [m]\nmaterial = {}\n",
                       number(o.centre_S.x()), number(o.centre_S.y()), number(o.radius), quoted(o.material));
  }
  for (const Rod& o : scene.rods) {
    out += fmt::format(
        "\n[[rod]]\nx0 = {}  # end points [m]\ny0 = {}\nx1 = {}\ny1 = {}\nradius = {}  # [m]\n"
        "material = {}\n{}",
        number(o.end0_S.x()), number(o.end0_S.y()), number(o.end1_S.x()), number(o.end1_S.y()), number(o.radius),
        quoted(o.material), o.joined ? "joined = true  # to the rod before: one bent tube\n" : "");
  }
  return out;
}

void write_scene(const std::filesystem::path& path, const Scene& scene) {
  const std::string text = format_scene(scene);
  const std::filesystem::path tmp = path.string() + fmt::format(".tmp{}", ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw FileError(path.string(), "cannot create the scene file");
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw FileError(path.string(), "cannot write the scene file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw FileError(path.string(), "cannot replace the scene file: " + ec.message());
  }
}

}  // namespace telenano::objects
