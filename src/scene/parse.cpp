#include "scene/parse.hpp"

#include "scene/reader.hpp"
#include "scene/sections.hpp"

namespace tensio {

namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines)
    s += (s.empty() ? "" : "\n") + l;
  return s;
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
  check_drop_on_floor(reader, s);
  read_shifting(reader, s);
  read_neighbours(reader, s);
  read_viscosity(reader, s);
  reader.throw_if_failed();
  return s;
}

} // namespace tensio
