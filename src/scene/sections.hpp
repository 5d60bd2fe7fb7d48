#pragma once
// The section readers: each fills its part of the Scene from the Reader's checked keys and adds
// the errors of the rules between keys (incompatible choices, missing or unused keys) to it.
// load_scene (src/scene/parse.cpp) calls them in this order: a later section reads what an
// earlier one filled in.
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace tensio {

// [case], [geometry], [domain] (read_geometry.cpp)
void read_case_and_geometry(Reader& r, Scene& s);
// [fluid], [kernel] (read_fluid.cpp)
void read_fluid_and_kernel(Reader& r, Scene& s);
// [initial_velocity], [body_force], [run], [output] (read_run.cpp)
void read_motion_and_run(Reader& r, Scene& s);
// [surface_tension], [detection], [normals] (read_surface_tension.cpp)
void read_surface_tension(Reader& r, Scene& s);
// [walls], after the surface tension (read_fluid.cpp)
void read_walls(Reader& r, Scene& s);
// case.reference = "sessile_drop" or "puddle": a disk or sphere cut by the floor of walls, with
// surface tension, without gravity (sessile_drop) or with it toward the floor (puddle), whose
// equilibrium fits inside the walls.
void check_drop_on_floor(Reader& r, const Scene& s);
// [shifting], [neighbours], [viscosity] (read_run.cpp)
void read_shifting(Reader& r, Scene& s);
void read_neighbours(Reader& r, Scene& s);
void read_viscosity(Reader& r, Scene& s);

} // namespace tensio
