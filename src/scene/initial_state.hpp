#pragma once
// The particles a scene starts from, on the host: the cell-centred lattice of methods.md
// (positions (i + 1/2) dx about the shape's centre, kept where inside the shape), or the
// concentric rings or shells of a round body (geometry.lattice), each particle's volume (its
// mass is rho0 times it) and the initial velocity field.
#include "scene/scene.hpp"

#include <vector>

namespace tensio {

struct InitialState {
  int dimension = 2;
  int count = 0;
  std::vector<double> x; // count * dimension, particle-major
  std::vector<double> v;
  std::vector<double> volume; // count: dx^d on the Cartesian lattice, its ring's share otherwise
  double max_speed = 0.0;
  int wall_count = 0;
  std::vector<double> wall_x;      // wall_count * dimension
  std::vector<double> wall_normal; // unit normals into the liquid, wall_count * dimension
};

InitialState make_initial_state(const Scene& scene);

// The Cartesian lattice's points along d are c + (i + offset) dx: offset 1/2, except where a
// rectangle, box or cylinder is an odd whole number of dx across, whose cells are centred on
// c + i dx (with c + (i + 1/2) dx its edge rows would fall on the boundary and be left out, the
// body a row short and half a spacing off the lattice of walls at its corner).
double lattice_offset(const Scene& scene, int d);

// The liquid's particle count and largest initial speed, from the same lattice, without storing
// it (for `check`, which allocates no lattice; run it only on a scene within its budget).
struct LatticeCount {
  long count = 0;
  double max_speed = 0.0;
};
LatticeCount count_lattice(const Scene& scene);

// c0 from the scene, or from the rule c0 = 10 max(u_ref, sqrt(sigma / (rho0 l_ref)),
// sqrt(|g| l_ref)). Throws SceneError naming fluid.c0 when the rule gives no speed.
double sound_speed(const Scene& scene, double max_initial_speed);

} // namespace tensio
