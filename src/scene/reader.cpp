#include "scene/reader.hpp"

#include "scene/parse.hpp"
#include "scene/schema.hpp"

// CUDA's and HIP's headers define __noinline__ as a macro, which breaks toml++'s
// __has_attribute(__noinline__) test when this file is compiled by nvcc or hipcc.
#pragma push_macro("__noinline__")
#undef __noinline__
#include <toml++/toml.h>
#pragma pop_macro("__noinline__")

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace tensio {

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

namespace {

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

} // namespace

class Reader::Impl {
public:
  Impl(std::string file, std::vector<std::string> overrides)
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
    dimension_ = integer_or("case.dimension", default_integer("case.dimension")) == 3 ? 3 : 2;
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

Reader::Reader(std::string file, std::vector<std::string> overrides)
    : impl_(std::make_unique<Impl>(std::move(file), std::move(overrides))) {}
Reader::~Reader() = default;

void Reader::parse() {
  impl_->parse();
}
const std::string& Reader::text() const {
  return impl_->text();
}
int Reader::dimension() const {
  return impl_->dimension();
}
bool Reader::has(const std::string& path) const {
  return impl_->has(path);
}
const std::string& Reader::where(const std::string& path) const {
  return impl_->where(path);
}
std::map<std::string, std::string> Reader::locations() const {
  return impl_->locations();
}
double Reader::number(const std::string& path) const {
  return number_or(path, default_number(path));
}
long Reader::integer(const std::string& path) const {
  return integer_or(path, default_integer(path));
}
bool Reader::boolean(const std::string& path) const {
  return boolean_or(path, default_boolean(path));
}
std::string Reader::string(const std::string& path) const {
  return string_or(path, default_string(path));
}
Vec3 Reader::vector(const std::string& path) const {
  return vector_or(path, default_vector(path));
}
double Reader::number_or(const std::string& path, double fallback) const {
  return impl_->number_or(path, fallback);
}
long Reader::integer_or(const std::string& path, long fallback) const {
  return impl_->integer_or(path, fallback);
}
bool Reader::boolean_or(const std::string& path, bool fallback) const {
  return impl_->boolean_or(path, fallback);
}
std::string Reader::string_or(const std::string& path, const std::string& fallback) const {
  return impl_->string_or(path, fallback);
}
Vec3 Reader::vector_or(const std::string& path, const Vec3& fallback) const {
  return impl_->vector_or(path, fallback);
}
void Reader::fail(const std::string& path, const std::string& message) {
  impl_->fail(path, message);
}
void Reader::fail_pair(const std::string& a, const std::string& b, const std::string& message) {
  impl_->fail_pair(a, b, message);
}
void Reader::throw_if_failed() const {
  impl_->throw_if_failed();
}

} // namespace tensio
