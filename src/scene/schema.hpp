#pragma once
// The scene keys: one table that the parser checks against and that the documentation
// (cases/README.md, `tensio keys`) is generated from, so the two cannot drift apart.
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace tensio {

enum class ValueType { number, integer, boolean, string, vector };

struct Bound {
  double value = 0.0;
  bool inclusive = true;
  bool active = false;
};

struct KeySpec {
  std::string path; // section.key
  ValueType type = ValueType::number;
  std::string unit;         // SI unit, empty when dimensionless
  std::string default_text; // as documented; "required" when the key has no default
  std::string doc;
  std::vector<std::string> choices; // allowed strings (or integers, as text)
  Bound lower, upper;               // for numbers, integers and each vector component
};

const std::vector<KeySpec>& scene_keys();
const KeySpec* find_key(const std::string& path);
// A key's default as the schema documents it, where that is a literal (a number, an integer,
// true or false, a quoted string, "zero" or "origin" for a vector): the value the reader fills
// in for a key the scene leaves out, so that the schema is the one place a default is written.
// Throws std::logic_error for an unknown key and for a default that is not a literal: one that
// follows from other keys (its section reader computes it) or a required key.
double default_number(const std::string& path);
long default_integer(const std::string& path);
bool default_boolean(const std::string& path);
std::string default_string(const std::string& path);
std::array<double, 3> default_vector(const std::string& path);
// The closest known key to a misspelt one, or "" when none is close.
std::string closest_key(const std::string& path);
std::string type_name(ValueType type);
// A key's allowed values, comma-separated.
std::string choices_text(const KeySpec& k);
// The Markdown table of all keys, as committed in cases/README.md.
std::string keys_markdown();

} // namespace tensio
