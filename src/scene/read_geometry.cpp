// The [case], [geometry] and [domain] sections: the body, its lattice and its box.
#include "scene/sections.hpp"

#include "scene/schema.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace tensio {

namespace {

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

} // namespace

void read_case_and_geometry(Reader& r, Scene& s) {
  s.dimension = r.dimension();
  s.name = r.string_or("case.name", name_from_file(s.file));
  if (!safe_name(s.name))
    r.fail("case.name", "must be one path component of letters, digits, '.', '_' and '-' (at "
                        "most 128; it names the results folder), got \"" +
                            s.name + "\"");
  s.description = r.string("case.description");
  s.reference = r.string("case.reference");

  if (!r.has("geometry.shape"))
    r.fail("geometry.shape", "is required (" + choices_text(*find_key("geometry.shape")) + ")");
  if (!r.has("geometry.dx"))
    r.fail("geometry.dx", "is required (the initial particle spacing, in m)");
  s.shape = r.string_or("geometry.shape", "");
  s.dx = r.number_or("geometry.dx", 0.0);
  s.lattice = r.string("geometry.lattice");
  s.initial_pressure = r.string("geometry.initial_pressure");
  s.center = r.vector("geometry.center");
  s.radius = r.number_or("geometry.radius", 0.0);
  s.size = r.vector_or("geometry.size", Vec3{});
  s.hole_radius = r.number("geometry.hole_radius");
  s.corner_radius = r.number("geometry.corner_radius");
  s.perturbation = r.number("geometry.perturbation");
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

} // namespace tensio
