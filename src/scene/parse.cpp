#include "scene/parse.hpp"

#include "kernels/kernel_table.hpp"

#include "scene/methods_table.hpp"
#include "scene/schema.hpp"

// CUDA's and HIP's headers define __noinline__ as a macro, which breaks toml++'s
// __has_attribute(__noinline__) test when this file is compiled by nvcc or hipcc.
#pragma push_macro("__noinline__")
#undef __noinline__
#include <toml++/toml.h>
#pragma pop_macro("__noinline__")

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace tensio {

namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines)
    s += (s.empty() ? "" : "\n") + l;
  return s;
}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// A number node's value: a float as it is, an integer only where a double holds it exactly
// (toml++ gives no value for one that it cannot convert exactly; empty then).
std::optional<double> exact_number(const toml::node& n) {
  if (const auto* f = n.as_floating_point())
    return f->get();
  if (const auto* i = n.as_integer()) {
    const int64_t v = i->get();
    const double d = static_cast<double>(v);
    if (d >= 0x1p63 || static_cast<int64_t>(d) != v)
      return std::nullopt;
    return d;
  }
  return std::nullopt;
}

// The value of a node that check_values has accepted; a node it did not accept is a bug here.
template <class T>
T checked(std::optional<T> value, const std::string& path) {
  if (!value)
    throw std::logic_error("scene key " + path + " was read before it was checked");
  return *value;
}

std::string choices_text(const KeySpec& k) {
  std::string s;
  for (const auto& c : k.choices)
    s += (s.empty() ? "" : ", ") + c;
  return s;
}

// The error for an integer that no double holds exactly (where: "" or " in the array").
std::string inexact_integer(const toml::node& n, const std::string& where = "") {
  const int64_t v = n.as_integer()->get();
  return "the integer " + std::to_string(v) + where +
         " has no exact double value (beyond 2^53): write it as a decimal number, such as " +
         format_number(static_cast<double>(v));
}

// One key's value as written, and where it was written.
struct Entry {
  const KeySpec* spec = nullptr;
  const toml::node* node = nullptr;
  std::string where; // "file:line:column" or "--set key=value"
};

class Reader {
public:
  Reader(std::string file, std::vector<std::string> overrides)
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  void parse() {
    std::error_code ignored;
    if (std::filesystem::is_directory(file_, ignored))
      throw SceneError({file_ + ": is a folder, not a scene file (give the path of a .toml file)"});
    if (std::filesystem::exists(file_, ignored) &&
        !std::filesystem::is_regular_file(file_, ignored))
      throw SceneError({file_ + ": is not a regular file (a device or a pipe), not a scene file"});
    constexpr std::uintmax_t largest = 16u << 20;
    if (std::filesystem::exists(file_, ignored) &&
        std::filesystem::file_size(file_, ignored) > largest)
      throw SceneError({file_ + ": is larger than 16 MB, not a scene file"});
    std::ifstream in(file_);
    if (!in)
      throw SceneError({file_ + ": cannot read the scene file"});
    std::stringstream buffer;
    buffer << in.rdbuf();
    text_ = buffer.str();
    try {
      root_ = toml::parse(text_, file_);
    } catch (const toml::parse_error& e) {
      throw SceneError(
          {where(e.source()) + ": TOML syntax error: " + std::string(e.description())});
    }
    collect_file_entries();
    collect_overrides();
    if (!errors_.empty())
      throw SceneError(errors_);
    dimension_ = integer_or("case.dimension", 2) == 3 ? 3 : 2;
    check_values();
    if (!errors_.empty())
      throw SceneError(errors_);
  }

  const std::string& text() const { return text_; }
  int dimension() const { return dimension_; }
  bool has(const std::string& path) const { return entries_.count(path) != 0; }
  const std::string& where(const std::string& path) const { return entries_.at(path).where; }
  // Where each key of the scene was written (file:line:column or --set key=value).
  std::map<std::string, std::string> locations() const {
    std::map<std::string, std::string> at;
    for (const auto& [path, e] : entries_)
      at[path] = e.where;
    return at;
  }

  double number_or(const std::string& path, double fallback) const {
    const auto* e = find(path);
    return e ? checked(exact_number(*e->node), path) : fallback;
  }
  long integer_or(const std::string& path, long fallback) const {
    const auto* e = find(path);
    if (!e || !e->node->is_integer())
      return fallback;
    return static_cast<long>(checked(e->node->value<int64_t>(), path));
  }
  bool boolean_or(const std::string& path, bool fallback) const {
    const auto* e = find(path);
    return e ? checked(e->node->value<bool>(), path) : fallback;
  }
  std::string string_or(const std::string& path, const std::string& fallback) const {
    const auto* e = find(path);
    return e ? checked(e->node->value<std::string>(), path) : fallback;
  }
  Vec3 vector_or(const std::string& path, const Vec3& fallback) const {
    const auto* e = find(path);
    if (!e)
      return fallback;
    Vec3 v{};
    const auto& array = *e->node->as_array();
    for (std::size_t d = 0; d < array.size() && d < 3; ++d)
      v[d] = checked(exact_number(array[d]), path);
    return v;
  }

  // An error about one key: "where: key: message".
  void fail(const std::string& path, const std::string& message) {
    errors_.push_back((has(path) ? where(path) : file_) + ": " + path + ": " + message);
  }
  // An error about two keys that cannot be used together.
  void fail_pair(const std::string& a, const std::string& b, const std::string& message) {
    const std::string at = has(a) ? where(a) : (has(b) ? where(b) : file_);
    std::string also = has(b) && has(a) ? " (" + b + " at " + where(b) + ")" : "";
    errors_.push_back(at + ": " + a + " and " + b + ": " + message + also);
  }
  void throw_if_failed() const {
    if (!errors_.empty())
      throw SceneError(errors_);
  }

private:
  std::string where(const toml::source_region& s) const {
    return file_ + ":" + std::to_string(s.begin.line) + ":" + std::to_string(s.begin.column);
  }
  const Entry* find(const std::string& path) const {
    const auto it = entries_.find(path);
    return it == entries_.end() ? nullptr : &it->second;
  }

  void unknown(const std::string& at, const std::string& path) {
    const std::string suggestion = closest_key(path);
    errors_.push_back(at + ": unknown key '" + path + "'" +
                      (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
  }

  void collect_file_entries() {
    for (auto&& [section, value] : root_) {
      const std::string name(section.str());
      const auto* table = value.as_table();
      if (!table) {
        unknown(where(section.source()), name);
        continue;
      }
      for (auto&& [k, v] : *table) {
        const std::string path = name + "." + std::string(k.str());
        const KeySpec* spec = find_key(path);
        if (!spec)
          unknown(where(k.source()), path);
        else
          entries_[path] = Entry{spec, &v, where(k.source())};
      }
    }
  }

  void collect_overrides() {
    for (const auto& o : overrides_) {
      const std::string at = "--set " + o;
      const auto eq = o.find('=');
      if (eq == std::string::npos || eq == 0) {
        errors_.push_back(at + ": expected section.key=value");
        continue;
      }
      const std::string path = o.substr(0, eq);
      const std::string value = o.substr(eq + 1);
      const KeySpec* spec = find_key(path);
      if (!spec) {
        unknown(at, path);
        continue;
      }
      // the value in TOML syntax; a bare word that is not TOML is taken as a string
      auto table = std::make_unique<toml::table>();
      try {
        *table = toml::parse("value = " + value);
      } catch (const toml::parse_error&) {
        table->insert_or_assign("value", value);
      }
      entries_[path] = Entry{spec, table->get("value"), at};
      override_tables_.push_back(std::move(table));
    }
  }

  bool within(const KeySpec& k, double v) const {
    if (k.lower.active && (k.lower.inclusive ? v < k.lower.value : v <= k.lower.value))
      return false;
    if (k.upper.active && (k.upper.inclusive ? v > k.upper.value : v >= k.upper.value))
      return false;
    return true;
  }
  std::string range_text(const KeySpec& k) const {
    std::string s;
    if (k.lower.active)
      s += std::string(k.lower.inclusive ? ">= " : "> ") + format_number(k.lower.value);
    if (k.upper.active)
      s += (s.empty() ? "" : " and ") + std::string(k.upper.inclusive ? "<= " : "< ") +
           format_number(k.upper.value);
    return s;
  }
  static std::string kind_of(const toml::node& n) {
    switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date or time";
    }
  }

  void check_values() {
    for (const auto& [path, e] : entries_) {
      const KeySpec& k = *e.spec;
      const toml::node& n = *e.node;
      const std::string unit = k.unit.empty() ? "" : " (" + k.unit + ")";
      const std::string expected = "expected " + type_name(k.type) + unit + ", got " + kind_of(n);
      switch (k.type) {
      case ValueType::number:
        if (!n.is_number())
          fail(path, expected);
        else if (!exact_number(n))
          fail(path, inexact_integer(n));
        else if (const double v = *exact_number(n); !std::isfinite(v) || !within(k, v))
          fail(path, "must be " + range_text(k) + unit + ", got " + format_number(v));
        break;
      case ValueType::integer:
        if (!n.is_integer())
          fail(path, expected);
        else if (const double v = static_cast<double>(n.as_integer()->get()); !within(k, v))
          fail(path, "must be " + range_text(k) + ", got " + format_number(v));
        else if (!k.choices.empty() &&
                 std::find(k.choices.begin(), k.choices.end(), format_number(v)) == k.choices.end())
          fail(path, "must be one of " + choices_text(k) + ", got " + format_number(v));
        break;
      case ValueType::boolean:
        if (!n.is_boolean())
          fail(path, expected);
        break;
      case ValueType::string:
        if (!n.is_string())
          fail(path, expected);
        else if (const auto& s = n.as_string()->get();
                 !k.choices.empty() &&
                 std::find(k.choices.begin(), k.choices.end(), s) == k.choices.end())
          fail(path, "must be one of " + choices_text(k) + ", got \"" + s + "\"");
        break;
      case ValueType::vector:
        check_vector(path, k, n, unit);
        break;
      }
    }
  }

  void check_vector(const std::string& path, const KeySpec& k, const toml::node& n,
                    const std::string& unit) {
    const auto* array = n.as_array();
    if (!array) {
      fail(path, "expected an array of " + std::to_string(dimension_) + " numbers" + unit +
                     ", got " + kind_of(n));
      return;
    }
    if (static_cast<int>(array->size()) != dimension_) {
      fail(path, "expected " + std::to_string(dimension_) + " components (case.dimension = " +
                     std::to_string(dimension_) + "), got " + std::to_string(array->size()));
      return;
    }
    for (const auto& c : *array) {
      if (!c.is_number()) {
        fail(path, "expected numbers" + unit + ", got " + kind_of(c) + " in the array");
        return;
      }
      if (!exact_number(c)) {
        fail(path, inexact_integer(c, " in the array"));
        return;
      }
      if (const double v = *exact_number(c); !std::isfinite(v) || !within(k, v)) {
        fail(path, "every component must be " + range_text(k) + unit + ", got " + format_number(v));
        return;
      }
    }
  }

  std::string file_;
  std::vector<std::string> overrides_;
  std::string text_;
  toml::table root_;
  std::vector<std::unique_ptr<toml::table>> override_tables_;
  std::map<std::string, Entry> entries_;
  std::vector<std::string> errors_;
  int dimension_ = 2;
};

double kernel_support(const std::string& kernel) {
  for (const auto& k : smoothing::kernel_table)
    if (kernel == k.name)
      return k.support;
  throw std::logic_error("no kernel " + kernel + " (the schema lists the choices)");
}

// A case name names its results folder (results/<name>): one path component of letters,
// digits, '.', '_' and '-', not "." or "..".
bool safe_name(const std::string& name) {
  const auto allowed = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  };
  return !name.empty() && name.size() <= 128 && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(), allowed);
}

// The file's stem as a case name: every other character becomes '_'.
std::string name_from_file(const std::string& file) {
  std::string name = std::filesystem::path(file).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-')
      c = '_';
  return safe_name(name) ? name : "case";
}

void read_case_and_geometry(Reader& r, Scene& s) {
  s.dimension = r.dimension();
  s.name = r.string_or("case.name", name_from_file(s.file));
  if (!safe_name(s.name))
    r.fail("case.name", "must be one path component of letters, digits, '.', '_' and '-' (at "
                        "most 128; it names the results folder), got \"" +
                            s.name + "\"");
  s.description = r.string_or("case.description", "");
  s.reference = r.string_or("case.reference", "none");

  if (!r.has("geometry.shape"))
    r.fail("geometry.shape", "is required (" + choices_text(*find_key("geometry.shape")) + ")");
  if (!r.has("geometry.dx"))
    r.fail("geometry.dx", "is required (the initial particle spacing, in m)");
  s.shape = r.string_or("geometry.shape", "");
  s.dx = r.number_or("geometry.dx", 0.0);
  s.lattice = r.string_or("geometry.lattice", "cartesian");
  s.initial_pressure = r.string_or("geometry.initial_pressure", "zero");
  s.center = r.vector_or("geometry.center", Vec3{});
  s.radius = r.number_or("geometry.radius", 0.0);
  s.size = r.vector_or("geometry.size", Vec3{});
  s.hole_radius = r.number_or("geometry.hole_radius", 0.0);
  s.corner_radius = r.number_or("geometry.corner_radius", 0.0);
  s.perturbation = r.number_or("geometry.perturbation", 0.0);
  s.wavelength = r.number_or("geometry.wavelength", 0.0);
  if (s.shape == "cylinder" && r.has("geometry.size") && s.size[1] != s.size[2])
    r.fail_pair("geometry.size", "geometry.shape",
                "a cylinder's size is [length, diameter, diameter]");
  for (const char* k : {"geometry.perturbation", "geometry.wavelength"})
    if (r.has(k) && s.shape != "cylinder")
      r.fail_pair(k, "geometry.shape", "a perturbation needs a cylinder");
  if (s.shape == "cylinder" && s.perturbation > 0.0 && !r.has("geometry.wavelength"))
    r.fail_pair("geometry.wavelength", "geometry.perturbation", "is required with a perturbation");

  const bool round = s.shape == "disk" || s.shape == "sphere";
  const bool flat_2d = s.shape == "disk" || s.shape == "rectangle";
  if (s.lattice == "concentric" && !round && !s.shape.empty())
    r.fail_pair("geometry.lattice", "geometry.shape",
                "the concentric lattice fills a disk or a sphere, not a " + s.shape);
  if (s.initial_pressure == "laplace" && !round && !s.shape.empty())
    r.fail_pair("geometry.initial_pressure", "geometry.shape",
                "the Laplace pressure is that of a disk or a sphere, not of a " + s.shape);
  else if (s.initial_pressure == "laplace" && r.has("geometry.hole_radius"))
    r.fail_pair("geometry.initial_pressure", "geometry.hole_radius",
                "a body with a hole has two surfaces: no single Laplace pressure");
  if (!s.shape.empty() && flat_2d != (s.dimension == 2))
    r.fail_pair("geometry.shape", "case.dimension",
                "a " + s.shape + " needs case.dimension = " + (flat_2d ? "2" : "3"));
  if (round && !r.has("geometry.radius"))
    r.fail("geometry.radius", "is required for a " + s.shape);
  if (round && r.has("geometry.size"))
    r.fail_pair("geometry.size", "geometry.shape", "a " + s.shape + " has a radius, not a size");
  if (!round && !s.shape.empty() && !r.has("geometry.size"))
    r.fail("geometry.size", "is required for a " + s.shape);
  if (!round && !s.shape.empty() && r.has("geometry.radius"))
    r.fail_pair("geometry.radius", "geometry.shape", "a " + s.shape + " has a size, not a radius");
  if (r.has("geometry.corner_radius") && (round || s.shape == "cylinder"))
    r.fail_pair("geometry.corner_radius", "geometry.shape",
                "rounded corners need a rectangle or a box, not a " + s.shape);
  else if (s.corner_radius > 0.0 && r.has("geometry.size") &&
           2.0 * s.corner_radius > *std::min_element(s.size.begin(), s.size.begin() + s.dimension))
    r.fail_pair("geometry.corner_radius", "geometry.size", "is more than half the smallest side");
  if (r.has("geometry.hole_radius") && !round)
    r.fail_pair("geometry.hole_radius", "geometry.shape", "a hole needs a disk or a sphere");
  if (round && s.hole_radius >= s.radius && s.radius > 0.0)
    r.fail_pair("geometry.hole_radius", "geometry.radius",
                "the hole must be smaller than the body");
  if (s.dx > 0.0) {
    const double extent =
        round ? 2.0 * s.radius : *std::min_element(s.size.begin(), s.size.begin() + s.dimension);
    if (extent > 0.0 && extent < s.dx)
      r.fail("geometry.dx", "is larger than the body (" + format_number(extent) + " m across)");
  }

  Vec3 half{};
  for (int d = 0; d < s.dimension; ++d)
    half[d] = s.half_extent(d);
  Vec3 lo{}, hi{};
  for (int d = 0; d < s.dimension; ++d) {
    lo[d] = s.center[d] - 10.0 * half[d];
    hi[d] = s.center[d] + 10.0 * half[d];
  }
  s.domain_min = r.vector_or("domain.min", lo);
  s.domain_max = r.vector_or("domain.max", hi);
  for (int d = 0; d < s.dimension; ++d) {
    if (s.domain_min[d] >= s.domain_max[d]) {
      r.fail_pair("domain.min", "domain.max", "min must be below max in every component");
      break;
    }
    if (s.center[d] - half[d] < s.domain_min[d] || s.center[d] + half[d] > s.domain_max[d]) {
      r.fail_pair("domain.min", "domain.max", "the domain must contain the initial " + s.shape);
      break;
    }
  }
}

void read_fluid_and_kernel(Reader& r, Scene& s) {
  s.rho0 = r.number_or("fluid.rho0", 1000.0);
  s.mu = r.number_or("fluid.mu", 0.001);
  s.sigma = r.number_or("fluid.sigma", 0.0);
  s.c0_from_rule = !r.has("fluid.c0");
  s.c0 = r.number_or("fluid.c0", 0.0);
  s.gamma = r.number_or("fluid.gamma", 7.0);
  s.negative_pressure = r.boolean_or("fluid.negative_pressure", true);
  s.density_diffusion = r.number_or("fluid.density_diffusion", 0.0);
  s.u_ref = r.number_or("fluid.u_ref", 0.0);
  s.l_ref = r.number_or("fluid.l_ref", 0.0);
  if (!s.c0_from_rule && (r.has("fluid.u_ref") || r.has("fluid.l_ref")))
    r.fail_pair(r.has("fluid.u_ref") ? "fluid.u_ref" : "fluid.l_ref", "fluid.c0",
                "the reference speed and length only enter the c0 rule; c0 is given");

  s.kernel = r.string_or("kernel.name", "spiky3");
  const double support = kernel_support(s.kernel);
  if (r.has("kernel.support_over_dx") && r.has("kernel.h_over_dx"))
    r.fail_pair("kernel.support_over_dx", "kernel.h_over_dx", "give one of the two, not both");
  if (r.has("kernel.h_over_dx") && !r.has("kernel.support_over_dx")) {
    s.h = r.number_or("kernel.h_over_dx", 1.0) * s.dx;
    s.support_over_dx = support * r.number_or("kernel.h_over_dx", 1.0);
  } else {
    s.support_over_dx = r.number_or("kernel.support_over_dx", 3.0);
    s.h = s.support_over_dx * s.dx / support;
  }
  s.support_radius = s.support_over_dx * s.dx;
  s.normalise_gradient = r.boolean_or("kernel.normalise_gradient", false);
  if (r.has("kernel.h_over_dx") && s.support_over_dx > max_support_over_dx)
    r.fail("kernel.h_over_dx", "gives r_c = " + format_number(s.support_over_dx) + " dx for " +
                                   s.kernel + ": at most " + format_number(max_support_over_dx) +
                                   " dx");
  if (s.dx > 0.0 && s.h < s.dx * (1.0 - 1e-12)) {
    const std::string used =
        r.has("kernel.h_over_dx") ? "kernel.h_over_dx" : "kernel.support_over_dx";
    r.fail(used, "gives h = " + format_number(s.h / s.dx) + " dx for " + s.kernel + " (support " +
                     format_number(support) + " h): h must be at least dx");
  }
}

// Walls on the lattice: their particles continue the liquid's cell-centred lattice, so the
// liquid's lower corner must lie a whole number of dx from the walls' inner corner.
void read_walls(Reader& r, Scene& s) {
  s.walls = r.string_or("walls.type", "none");
  if (!s.has_walls()) {
    for (const char* k : {"walls.min", "walls.max", "walls.layers"})
      if (r.has(k))
        r.fail_pair(k, "walls.type", "has no effect without walls");
    return;
  }
  for (const char* k : {"walls.min", "walls.max"})
    if (!r.has(k))
      r.fail(k, "is required with walls.type = \"" + s.walls + "\"");
  s.walls_min = r.vector_or("walls.min", Vec3{});
  s.walls_max = r.vector_or("walls.max", Vec3{});
  const int needed = static_cast<int>(std::ceil(s.support_over_dx - 1e-9));
  s.wall_layers = static_cast<int>(r.integer_or("walls.layers", needed));
  if (s.wall_layers < needed)
    r.fail("walls.layers", std::to_string(s.wall_layers) +
                               " layers do not fill r_c = " + format_number(s.support_over_dx) +
                               " dx (at least " + std::to_string(needed) + ")");
  if (s.dx <= 0.0 || !r.has("walls.min") || !r.has("walls.max"))
    return;
  const bool round = s.shape == "disk" || s.shape == "sphere";
  for (int d = 0; d < s.dimension; ++d) {
    const double half = s.half_extent(d);
    const double cells = (s.walls_max[d] - s.walls_min[d]) / s.dx;
    const double offset = (s.center[d] - half - s.walls_min[d]) / s.dx;
    if (s.walls_max[d] <= s.walls_min[d] || std::fabs(cells - std::round(cells)) > 1e-6) {
      r.fail_pair("walls.max", "geometry.dx", "the walls must be a whole number of dx apart");
      break;
    }
    if (s.center[d] - half < s.walls_min[d] - 1e-9 * s.dx ||
        s.center[d] + half > s.walls_max[d] + 1e-9 * s.dx) {
      r.fail_pair("geometry.center", "walls.min", "the liquid must start inside the walls");
      break;
    }
    if (!round && std::fabs(offset - std::round(offset)) > 1e-6) {
      r.fail_pair("geometry.center", "walls.min",
                  "the liquid's lower corner must lie a whole number of dx from walls.min, so "
                  "that its lattice continues the walls'");
      break;
    }
  }
  // the default domain: the walls and their layers, and above an open tank as much again
  Vec3 lo{}, hi{};
  for (int d = 0; d < s.dimension; ++d) {
    lo[d] = s.walls_min[d] - (s.wall_layers + 1) * s.dx;
    hi[d] = s.walls_max[d] + (s.wall_layers + 1) * s.dx;
  }
  if (s.walls == "tank")
    hi[s.dimension - 1] += s.walls_max[s.dimension - 1] - s.walls_min[s.dimension - 1];
  s.domain_min = r.vector_or("domain.min", lo);
  s.domain_max = r.vector_or("domain.max", hi);
  for (int d = 0; d < s.dimension; ++d)
    if (s.domain_min[d] > s.walls_min[d] - s.wall_layers * s.dx ||
        s.domain_max[d] <
            s.walls_max[d] +
                (s.walls == "tank" && d == s.dimension - 1 ? 0.0 : s.wall_layers * s.dx)) {
      r.fail_pair("domain.min", "walls.min", "the domain must contain the walls and their layers");
      break;
    }
  if (s.surface_tension.active())
    r.fail_pair("walls.type", "surface_tension.method",
                "surface tension at walls (contact lines) is not modelled");
}

void read_motion_and_run(Reader& r, Scene& s) {
  s.velocity = r.string_or("initial_velocity.type", "rest");
  s.velocity_value = r.vector_or("initial_velocity.value", Vec3{});
  s.u0 = r.number_or("initial_velocity.u0", 2.0);
  s.r0 = r.number_or("initial_velocity.r0", 0.05);
  if (r.has("initial_velocity.value") && s.velocity != "uniform")
    r.fail_pair("initial_velocity.value", "initial_velocity.type",
                "a value is only used by type = \"uniform\"");
  for (const char* k : {"initial_velocity.u0", "initial_velocity.r0"})
    if (r.has(k) && s.velocity != "oscillating_drop")
      r.fail_pair(k, "initial_velocity.type", "only used by type = \"oscillating_drop\"");
  if (s.velocity == "oscillating_drop" && s.dimension != 2)
    r.fail_pair("initial_velocity.type", "case.dimension",
                "the oscillating-drop field of eqs. 22-23 is two-dimensional");
  s.gravity = r.vector_or("body_force.gravity", Vec3{});

  s.integrate = r.boolean_or("run.integrate", true);
  if (s.integrate && !r.has("run.t_end"))
    r.fail("run.t_end", "is required (the end time, in s, > 0)");
  if (!s.integrate) {
    for (const char* k :
         {"run.t_end", "run.output_interval", "run.diagnostics_interval", "run.checkpoint_interval",
          "run.dt", "run.cfl", "run.max_steps", "run.max_density_ratio", "run.energy_check"})
      if (r.has(k))
        r.fail_pair(k, "run.integrate", "has no effect in a scene without time integration");
  }
  s.t_end = r.number_or("run.t_end", 0.0);
  s.output_interval = r.number_or("run.output_interval", s.t_end / 20.0);
  s.diagnostics_interval = r.number_or("run.diagnostics_interval", s.t_end / 1000.0);
  s.checkpoint_interval = r.number_or("run.checkpoint_interval", s.output_interval);
  s.dt = r.number_or("run.dt", 0.0);
  s.cfl = r.number_or("run.cfl", 0.25);
  s.max_steps = r.integer_or("run.max_steps", 0);
  s.max_particles = r.integer_or("run.max_particles", 0);
  // Every schedule advances (one output at most per step, the next time computed by index), and
  // no interval asks for more outputs over t_end than a run can sensibly write.
  const struct {
    const char* key;
    double interval;
    double most;
  } schedules[] = {{"run.output_interval", s.output_interval, max_snapshots},
                   {"run.diagnostics_interval", s.diagnostics_interval, max_diagnostics_rows},
                   {"run.checkpoint_interval", s.checkpoint_interval, max_snapshots}};
  // (a checkpoint interval left at its default is the output interval, checked already)
  for (const auto& schedule : schedules)
    if (s.integrate && s.t_end > 0.0 &&
        s.t_end / schedule.interval > schedule.most * (1.0 + 1e-9) &&
        (r.has(schedule.key) || std::string(schedule.key) != "run.checkpoint_interval"))
      r.fail(schedule.key, "asks for " + format_number(s.t_end / schedule.interval) +
                               " outputs over run.t_end = " + format_number(s.t_end) +
                               " s: at most " + format_number(schedule.most) + " (an interval >= " +
                               format_number(s.t_end / schedule.most) + " s)");
  s.max_density_ratio = r.number_or("run.max_density_ratio", 1.2);
  s.energy_check = r.boolean_or("run.energy_check", true);
  if (r.has("run.dt") && r.has("run.cfl"))
    r.fail_pair("run.cfl", "run.dt", "a fixed time step leaves the acoustic factor unused");
  s.snapshots = r.boolean_or("output.snapshots", true);
  // every checkpoint writes the diagnostics series so far: rows x checkpoints bounds that output
  const double rows = s.t_end / s.diagnostics_interval, saves = s.t_end / s.checkpoint_interval;
  if (s.integrate && s.t_end > 0.0 && rows * saves > max_series_writes * (1.0 + 1e-9))
    r.fail(r.has("run.checkpoint_interval") ? "run.checkpoint_interval"
                                            : "run.diagnostics_interval",
           "with " + format_number(rows) + " diagnostics rows and " + format_number(saves) +
               " checkpoints over run.t_end, the checkpoints would write up to " +
               format_number(rows * saves) + " rows (at most " + format_number(max_series_writes) +
               "): lengthen run.checkpoint_interval or run.diagnostics_interval");

  if (s.reference == "free_fall" && !r.has("body_force.gravity"))
    r.fail_pair("case.reference", "body_force.gravity", "free fall needs a gravity");
  if (s.reference == "rayleigh_plateau" && (s.shape != "cylinder" || s.perturbation <= 0.0))
    r.fail_pair("case.reference", "geometry.perturbation",
                "the Rayleigh-Plateau reference needs a perturbed cylinder");
  if (s.reference == "static_disk") {
    if (s.integrate)
      r.fail_pair("case.reference", "run.integrate",
                  "the static disk is geometry only: set run.integrate = false");
    if (s.shape != "disk" && s.shape != "sphere")
      r.fail_pair("case.reference", "geometry.shape", "the static disk needs a disk or a sphere");
  }
}

// A preset's ingredients (src/scene/methods_table.hpp); custom and none keep the scene's.
void apply_preset(SurfaceTension& t) {
  for (const Preset& p : presets)
    if (t.method == p.name)
      t = {t.method, p.detection, p.normals, p.curvature, p.delta, p.band, p.coefficient, p.force};
}

void read_shifting(Reader& r, Scene& s) {
  s.shifting = r.string_or("shifting.method", "none");
  s.shifting_max_over_dx = r.number_or("shifting.max_over_dx", 0.1);
  s.shifting_coefficient = r.number_or("shifting.coefficient", 0.5);
  if (s.shifting == "none") {
    for (const char* k : {"shifting.max_over_dx", "shifting.coefficient"})
      if (r.has(k))
        r.fail_pair(k, "shifting.method", "has no effect without shifting");
    return;
  }
  if (!s.integrate)
    r.fail_pair("shifting.method", "run.integrate", "shifting needs time integration");
  else if (!s.surface_tension.active() || s.surface_tension.detection == "none")
    r.fail_pair("shifting.method", "surface_tension.method",
                "shifting needs the surface flags and normals of a surface-tension method with "
                "a detection");
}

void read_viscosity(Reader& r, Scene& s) {
  s.viscosity_integration = r.string_or("viscosity.integration", "explicit");
  s.viscosity_tolerance = r.number_or("viscosity.tolerance", 1e-8);
  s.viscosity_max_iterations = r.integer_or("viscosity.max_iterations", 500);
  if (!s.implicit_viscosity()) {
    for (const char* k : {"viscosity.tolerance", "viscosity.max_iterations"})
      if (r.has(k))
        r.fail_pair(k, "viscosity.integration", "has no effect with explicit viscosity");
    return;
  }
  if (!s.integrate)
    r.fail_pair("viscosity.integration", "run.integrate",
                "implicit viscosity needs time integration");
  else if (s.mu <= 0.0)
    r.fail_pair("viscosity.integration", "fluid.mu", "implicit viscosity needs mu > 0");
  else if (s.has_walls())
    r.fail_pair("viscosity.integration", "walls.type",
                "implicit viscosity is not implemented with walls (their no-slip term is "
                "explicit)");
}

void read_surface_tension(Reader& r, Scene& s) {
  SurfaceTension& t = s.surface_tension;
  t.method = r.string_or("surface_tension.method", "none");
  const char* ingredients[] = {"surface_tension.normals", "surface_tension.curvature",
                               "surface_tension.delta", "surface_tension.band"};
  if (t.method == "none") {
    if (s.sigma > 0.0 && s.reference != "static_disk")
      r.fail_pair("fluid.sigma", "surface_tension.method",
                  "sigma > 0 has no effect without a surface-tension method");
    for (const char* section : {"surface_tension.", "detection.", "normals."})
      for (const auto& k : scene_keys())
        if (k.path.rfind(section, 0) == 0 && k.path != "surface_tension.method" && r.has(k.path) &&
            s.reference != "static_disk")
          r.fail_pair(k.path, "surface_tension.method", "has no effect with method = \"none\"");
  } else {
    if (!(s.sigma > 0.0))
      r.fail_pair("fluid.sigma", "surface_tension.method",
                  "a surface-tension method needs sigma > 0");
    if (!s.integrate)
      r.fail_pair("surface_tension.method", "run.integrate",
                  "a surface-tension force needs time integration");
  }
  apply_preset(t);
  if (t.method == "custom") {
    t.force = r.string_or("surface_tension.force", "csf");
    for (const char* k : ingredients)
      if (!r.has(k) && (t.needs_curvature() || std::string(k) != "surface_tension.curvature"))
        r.fail_pair(k, "surface_tension.method", "is required with method = \"custom\"");
    t.detection = "kernel_summation";
    t.coefficient = 1.0;
  } else if (t.method != "none") {
    for (const char* k : ingredients)
      if (r.has(k))
        r.fail_pair(k, "surface_tension.method",
                    "is set by method = \"" + t.method +
                        "\"; choose the ingredients with method = \"custom\"");
    if (r.has("surface_tension.force"))
      r.fail_pair("surface_tension.force", "surface_tension.method",
                  "is set by method = \"" + t.method +
                      "\"; choose the force with method = \"custom\"");
  }
  t.artificial_stress = r.number_or("surface_tension.artificial_stress", 0.3);
  if (t.force != "css" && r.has("surface_tension.artificial_stress"))
    r.fail_pair("surface_tension.artificial_stress", "surface_tension.force",
                "only the css force has an artificial stress");
  if (t.force == "css" && t.artificial_stress > 0.0 && !(s.support_over_dx > 1.0))
    r.fail_pair("surface_tension.artificial_stress", "kernel.support_over_dx",
                "the artificial stress is scaled by W(dx), which vanishes at r_c <= dx: give r_c > "
                "dx or artificial_stress = 0");
  if (t.force == "css")
    for (const char* k : {"surface_tension.curvature", "surface_tension.curvature_at"})
      if (r.has(k))
        r.fail_pair(k, "surface_tension.force",
                    "has no effect with the css force, the divergence of a stress, which needs "
                    "no curvature");
  t.detection = r.string_or("surface_tension.detection", t.detection);
  t.normals = r.string_or("surface_tension.normals", t.normals);
  t.curvature = r.string_or("surface_tension.curvature", t.curvature);
  t.delta = r.string_or("surface_tension.delta", t.delta);
  t.band = r.string_or("surface_tension.band", t.band);
  t.curvature_at = r.string_or("surface_tension.curvature_at", "particle");
  t.coefficient = r.number_or("surface_tension.coefficient", t.coefficient);
  t.normalise_delta = r.boolean_or("surface_tension.normalise_delta", t.force == "css");
  if (t.normalise_delta && r.has("surface_tension.coefficient"))
    r.fail_pair("surface_tension.coefficient", "surface_tension.normalise_delta",
                std::string("lambda is computed when the delta is normalised") +
                    (r.has("surface_tension.normalise_delta")
                         ? ""
                         : " (the css force normalises it unless normalise_delta = false)") +
                    ": give one or the other");
  t.allow_correction_matrix = r.boolean_or("surface_tension.allow_correction_matrix", true);
  t.threshold = r.number_or("detection.threshold", 0.9);
  t.candidate_threshold = r.number_or("detection.candidate_threshold", 0.97);
  t.cone_angle = r.number_or("detection.cone_angle", 60.0);
  t.sector_radius_over_rc = r.number_or("detection.sector_radius_over_rc", 1.0);
  t.sectors = static_cast<int>(r.integer_or("detection.sectors", 8));
  t.combined_with = r.string_or("detection.combined_with", "cover_vector");
  t.epsilon_dx = r.number_or("normals.epsilon_dx", 0.01);
  if ((s.reference == "laplace" || s.reference == "oscillating_drop") && !t.active())
    r.fail_pair("case.reference", "surface_tension.method",
                "the " + s.reference + " reference measures a surface-tension method");
  if (!t.active())
    return;

  if (r.has("detection.combined_with") && t.detection != "combined")
    r.fail_pair("detection.combined_with", "surface_tension.detection",
                "only used by detection = \"combined\"");
  if (r.has("detection.sectors") && s.dimension == 3)
    r.fail_pair("detection.sectors", "case.dimension",
                "3D disk sectors use the 26 directions of a cube");
  const bool no_surface_set = t.detection == "none";
  if (no_surface_set && t.normals == "cover_vector")
    r.fail_pair("surface_tension.normals", "surface_tension.detection",
                "cover_vector normals need a surface set");
  if (no_surface_set && t.normals == "ordoubadi")
    r.fail_pair("surface_tension.normals", "surface_tension.detection",
                "ordoubadi images are made from the surface set");
  if (no_surface_set && t.band != "filter")
    r.fail_pair("surface_tension.band", "surface_tension.detection",
                "a " + t.band + " band is made from the surface set");
  if (no_surface_set && t.curvature_at == "interface")
    r.fail_pair("surface_tension.curvature_at", "surface_tension.detection",
                "the depth below the interface is measured from the surface set");
  if (no_surface_set && t.delta != "gradient")
    r.fail_pair("surface_tension.delta", "surface_tension.detection",
                "the " + t.delta + " delta is made from the surface set");
  if (t.delta == "gradient" && t.normals == "cover_vector")
    r.fail_pair("surface_tension.delta", "surface_tension.normals",
                "the gradient delta needs |n| of a colour-gradient scheme, not a cover vector");
  if (!t.allow_correction_matrix) {
    if (t.curvature == "sirotkin")
      r.fail_pair("surface_tension.curvature", "surface_tension.allow_correction_matrix",
                  "sirotkin curvature needs the correction matrix");
    if (t.normals == "color_gradient_corrected")
      r.fail_pair("surface_tension.normals", "surface_tension.allow_correction_matrix",
                  "corrected normals need the correction matrix");
  }
}

} // namespace

SceneError::SceneError(std::vector<std::string> messages)
    : std::runtime_error(join_lines(messages)), messages_(std::move(messages)) {}

Scene load_scene(const std::string& file, const std::vector<std::string>& overrides) {
  Reader reader(file, overrides);
  reader.parse();
  Scene s;
  s.file = file;
  s.overrides = overrides;
  s.text = reader.text();
  s.locations = reader.locations();
  read_case_and_geometry(reader, s);
  read_fluid_and_kernel(reader, s);
  read_motion_and_run(reader, s);
  read_surface_tension(reader, s);
  if (s.initial_pressure == "laplace" && (!s.integrate || !s.surface_tension.active()))
    reader.fail_pair("geometry.initial_pressure", "surface_tension.method",
                     "the Laplace pressure is held by a surface-tension force in a run that "
                     "integrates");
  read_walls(reader, s);
  read_shifting(reader, s);
  read_viscosity(reader, s);
  reader.throw_if_failed();
  return s;
}

} // namespace tensio
