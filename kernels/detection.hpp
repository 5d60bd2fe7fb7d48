#pragma once
// Surface-particle detection (methods.md, step 1; the paper's section III.1). Each writes
// surface(i) = 1 for a free-surface particle, 0 otherwise. A candidate mask (1: test this
// particle) restricts the geometric tests to the candidates of the combined scheme; particles
// that are not candidates are not surface particles.
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"
#include "kernels/walls.hpp"

namespace tensio::detection {

// Kernel summation: surface if c_i < threshold (0.9 in the paper).
inline void kernel_summation(const ScalarField& c, double threshold, const IndexField& surface,
                             int n) {
  Kokkos::parallel_for(
      "tensio::detection::kernel_summation", each_particle(n),
      KOKKOS_LAMBDA(const int i) { surface(i) = c(i) < threshold ? 1 : 0; });
}

// Cover vector (Barecasco et al. 2013, the paper's eq. 6): b_i = sum_j r_ij / |r_ij| points out
// of the liquid; i is a surface particle if no neighbour j lies in the cone of half-angle
// half_angle about b_i. The cover vector is stored for the cover-vector normals.
template <int Dim>
void cover_vector(const NeighborList& neighbors, const VectorField<Dim>& x,
                  const walls::WallSet<Dim>& walls, double half_angle, const IndexField& candidate,
                  const IndexField& surface, const VectorField<Dim>& cover, int n) {
  const auto wall_neighbors = walls.wall_neighbors;
  const auto wall_x = walls.x;
  const bool with_walls = walls.n > 0;
  const double cos_half = compat::cos(half_angle);
  const bool all = candidate.data() == nullptr;
  Kokkos::parallel_for(
      "tensio::detection::cover_vector", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> xi = load<Dim>(x, i);
        Vec<Dim> b = Vec<Dim>::zero();
        const bool tested = all || candidate(i) != 0;
        int neighbours = 0;
        const auto add = [&](const int, const Vec<Dim>& rij, const double r) {
          b += (1.0 / r) * rij;
          ++neighbours;
        };
        if (tested) {
          for_each_neighbor(neighbors, x, i, xi, add);
          if (with_walls)
            for_each_neighbor(wall_neighbors, wall_x, i, xi, add);
        }
        store<Dim>(cover, i, b);
        const double b_norm = norm(b);
        // b = 0 with neighbours: a neighbourhood symmetric to round-off, so an interior particle
        int covered = neighbours > 0 && b_norm == 0.0 ? 1 : 0;
        // r_j - r_i = -r_ij: inside the cone when its angle to b is below half_angle
        const auto cone = [&](const int, const Vec<Dim>& rij, const double r) {
          if (-dot(rij, b) > cos_half * r * b_norm)
            covered = 1;
        };
        if (tested && b_norm > 0.0) {
          for_each_neighbor(neighbors, x, i, xi, cone);
          if (with_walls)
            for_each_neighbor(wall_neighbors, wall_x, i, xi, cone);
        }
        surface(i) = tested && !covered ? 1 : 0;
      });
}

// Disk sectors (Dilts 2000): the disk of radius `radius` (<= r_c) about i is cut into sectors;
// i is a surface particle if a sector holds no neighbour. 2D: `sectors` equal angular sectors.
// 3D: the 26 directions to the neighbours of a cube's centre (faces, edges, corners); each
// neighbour falls in the direction nearest to it, and an empty direction makes i a surface
// particle.
// The sector of direction u = r_j - r_i (length r): 2D, one of `count` equal angular sectors;
// 3D, the nearest of the 26 directions to the neighbours of a cube's centre.
template <int Dim>
KOKKOS_INLINE_FUNCTION int sector_of(const Vec<Dim>& u, double r, int count) {
  if constexpr (Dim == 2) {
    double angle = compat::atan2(u[1], u[0]);
    if (angle < 0.0)
      angle += 2.0 * tensio::pi;
    const int sector = static_cast<int>(angle / (2.0 * tensio::pi) * count);
    return sector < count ? sector : count - 1;
  } else {
    double best = -2.0;
    int sector = 0, k = 0;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) {
          if (a == 0 && b == 0 && c == 0)
            continue;
          const double length = compat::sqrt(1.0 * (a * a + b * b + c * c));
          const double cosine = (a * u[0] + b * u[1] + c * u[2]) / (length * r);
          if (cosine > best) {
            best = cosine;
            sector = k;
          }
          ++k;
        }
    return sector;
  }
}

template <int Dim>
void disk_sectors(const NeighborList& neighbors, const VectorField<Dim>& x,
                  const walls::WallSet<Dim>& walls, double radius, int sectors,
                  const IndexField& candidate, const IndexField& surface, int n) {
  const double radius_squared = radius * radius;
  const bool all = candidate.data() == nullptr;
  const int count = Dim == 2 ? sectors : 26;
  const auto wall_neighbors = walls.wall_neighbors;
  const auto wall_x = walls.x;
  const bool with_walls = walls.n > 0;
  Kokkos::parallel_for(
      "tensio::detection::disk_sectors", each_particle(n), KOKKOS_LAMBDA(const int i) {
        if (!(all || candidate(i) != 0)) {
          surface(i) = 0;
          return;
        }
        unsigned long long occupied = 0; // one bit per sector (at most 64)
        const auto occupy = [&](const int, const Vec<Dim>& rij, const double r) {
          if (r * r < radius_squared)
            occupied |= 1ull << sector_of<Dim>(-1.0 * rij, r, count);
        };
        const Vec<Dim> xi = load<Dim>(x, i);
        for_each_neighbor(neighbors, x, i, xi, occupy);
        if (with_walls)
          for_each_neighbor(wall_neighbors, wall_x, i, xi, occupy);
        const unsigned long long full = count == 64 ? ~0ull : (1ull << count) - 1ull;
        surface(i) = occupied == full ? 0 : 1;
      });
}

} // namespace tensio::detection
