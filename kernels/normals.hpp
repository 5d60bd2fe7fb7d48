#pragma once
// Interface normals (methods.md, step 3; the paper's section III.2). Convention: n_i is the
// colour gradient, pointing INTO the liquid; the outward unit normal is nhat_i = -n_i / |n_i|.
// The filter of eq. 13 keeps n_i where |n_i| > epsilon (0.01 / dx in the paper) and sets both
// n_i and nhat_i to zero elsewhere: a zero nhat means "no reliable normal".
#include "kernels/band_table.hpp"
#include "kernels/matrix.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/normals_table.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::normals {

template <int Dim>
struct Inputs {
  VectorField<Dim> x;
  ScalarField volume;       // V = m / rho
  ScalarField colour;       // all but cover_vector
  MatrixField<Dim> inverse; // color_gradient_corrected
  IndexField surface;       // ordoubadi, cover_vector
  VectorField<Dim> cover;   // cover_vector
  IndexField where;         // the particles to compute on (above); every one where empty
};

template <int Dim>
struct Outputs {
  VectorField<Dim> normal; // n_i, into the liquid
  VectorField<Dim> nhat;   // outward unit normal, or zero
};

// n_i by the chosen scheme:
//   color_gradient           n_i = sum_j V_j (c_j - c_i) grad W_ij                      (eq. 8)
//   color_gradient_corrected n_i = sum_j V_j (c_j - c_i) L_i^-1 grad W_ij               (eq. 11)
//   russell                  n_i = sum_j V_j (1/c_i + 1/c_j) grad W_ij                   (eq. 12)
//   ordoubadi                eq. 8 plus imaginary particles of colour 0 and mass m_i, made
//                            on the fly: for a surface particle i, an image of every
//                            non-surface neighbour j at 2 r_i - r_j; for another particle i,
//                            an image of i through every surface neighbour j at 2 r_j - r_i,
//                            used where it lies within r_c of i
//   cover_vector             n_i = -b_i on surface particles, zero elsewhere (no filter)
// With grad W_ij pointing from i towards j, each sum points into the liquid, like the colour
// gradient; the disk test checks this for every scheme. The normals are computed where a stage
// reads them (Inputs::where): the particles that may join the band (the transition band's
// near_surface, or the surface particles) and, with shifting, near_surface, whose particles the
// shifting moves along their normal (src/core/plan.cpp). They are zero elsewhere: the work of a
// large drop then grows with its surface, not its volume.
template <Scheme S, int Dim, class Shape>
struct NormalsFunctor {
  NeighborList neighbors;
  PairKernel pairs; // F_ij of every scheme but Ordoubadi's, whose images need W at other radii
  smoothing::Kernel<Shape, Dim> kernel;
  Inputs<Dim> in;
  Outputs<Dim> out;
  double epsilon;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (in.where.extent(0) > 0 && in.where(i) == 0) {
      store<Dim>(out.normal, i, Vec<Dim>::zero());
      store<Dim>(out.nhat, i, Vec<Dim>::zero());
    } else if constexpr (S == Scheme::cover_vector) {
      const Vec<Dim> b = load<Dim>(in.cover, i);
      const double length = norm(b);
      const bool kept = in.surface(i) != 0 && length > 0.0;
      store<Dim>(out.normal, i, kept ? -1.0 * b : Vec<Dim>::zero());
      store<Dim>(out.nhat, i, kept ? (1.0 / length) * b : Vec<Dim>::zero());
    } else {
      const Vec<Dim> sum = colour_gradient(i);
      const double length = norm(sum);
      const bool kept = length > epsilon;
      store<Dim>(out.normal, i, kept ? sum : Vec<Dim>::zero());
      store<Dim>(out.nhat, i, kept ? (-1.0 / length) * sum : Vec<Dim>::zero());
    }
  }

  KOKKOS_INLINE_FUNCTION Vec<Dim> colour_gradient(const int i) const {
    if constexpr (S == Scheme::ordoubadi)
      return colour_gradient_with_images(i);
    else {
      const auto volume_j = gather(in.volume);
      const auto c_j = gather(in.colour);
      const double c_i = in.colour(i);
      // V_j (c_j - c_i) F_ij r_ij, or Russell's V_j (1/c_i + 1/c_j) F_ij r_ij, with
      // grad W_ij = F_ij r_ij; the corrected scheme applies L_i^-1 to the sum
      const Vec<Dim> sum = sum_over_pairs<Dim>(
          neighbors, pairs, gather(in.x), i, load<Dim>(in.x, i),
          [&](const int j, const Vec<Dim>& rij, double, const double f_ij, Vec<Dim>& t) {
            double weight;
            if constexpr (S == Scheme::russell)
              weight = volume_j(j) * (1.0 / c_i + 1.0 / c_j(j));
            else
              weight = volume_j(j) * (c_j(j) - c_i);
            t = (weight * f_ij) * rij; // F_ij zero beyond r_c
          });
      if constexpr (S == Scheme::color_gradient_corrected)
        return load_matrix<Dim>(in.inverse, i) * sum;
      else
        return sum;
    }
  }

  // Ordoubadi's images, which a pair makes or not by its particles' surface flags: a branch per
  // pair, so a plain loop.
  KOKKOS_INLINE_FUNCTION Vec<Dim> colour_gradient_with_images(const int i) const {
    const auto& x = in.x;
    const auto& volume = in.volume;
    const auto& c = in.colour;
    const double c_i = c(i);
    const double image_volume = volume(i);
    const bool surface_i = in.surface(i) != 0;
    Vec<Dim> sum = Vec<Dim>::zero();
    for_each_neighbor(neighbors, x, i, load<Dim>(x, i),
                      [&](const int j, const Vec<Dim>& rij, double r) {
                        sum += (volume(j) * (c(j) - c_i)) * kernel.gradient(rij, r);
                        const bool surface_j = in.surface(j) != 0;
                        if (surface_i && !surface_j) {
                          // image of j through i: r_i - r_j' = -r_ij, at the same distance
                          sum += (image_volume * (0.0 - c_i)) * kernel.gradient(-1.0 * rij, r);
                        } else if (!surface_i && surface_j && 2.0 * r < kernel.support_radius) {
                          // image of i through j: r_i - r_j' = 2 r_ij
                          sum += (image_volume * (0.0 - c_i)) * kernel.gradient(2.0 * rij, 2.0 * r);
                        }
                      });
    return sum;
  }
};

template <Scheme S, int Dim, class Shape>
void interface_normals(const NeighborList& neighbors, const PairKernel& pairs,
                       const smoothing::Kernel<Shape, Dim>& kernel, const Inputs<Dim>& in,
                       double epsilon, const Outputs<Dim>& out, int n) {
  if (S != Scheme::ordoubadi && S != Scheme::cover_vector)
    require_pairs(neighbors, pairs.f, schemes[static_cast<int>(S)].label);
  Kokkos::parallel_for(schemes[static_cast<int>(S)].label, each_particle(n),
                       NormalsFunctor<S, Dim, Shape>{neighbors, pairs, kernel, in, out, epsilon});
}

// near(i) = 1 where a surface particle lies within r_c of i, i itself included: the particles
// that may join the transition band, and those the shifting moves along their normal. Only a
// surface neighbour's distance is taken: most particles of a large drop have none.
template <int Dim>
void near_surface(const NeighborList& neighbors, const VectorField<Dim>& x,
                  const IndexField& surface, const IndexField& near, int n) {
  Kokkos::parallel_for(
      "tensio::normals::near_surface", each_particle(n), KOKKOS_LAMBDA(const int i) {
        bool found = surface(i) != 0;
        for_each_flagged_neighbor(neighbors, x, surface, i, load<Dim>(x, i),
                                  [&](int, int, const Vec<Dim>&) { found = true; });
        near(i) = found ? 1 : 0;
      });
}

// The particles that carry curvature and force (the paper's transition band): those with a kept
// normal in the rule's set,
//   transition: near_surface (a surface particle within r_c), so that interior voids without
//               detected surface particles carry no force;
//   surface:    the detected surface particles ("no smoothing");
//   filter:     every particle (eq. 13 alone): rule_set is empty.
template <int Dim>
void band(const VectorField<Dim>& nhat, const IndexField& rule_set, const IndexField& in_band,
          int n) {
  Kokkos::parallel_for(
      "tensio::normals::band", each_particle(n), KOKKOS_LAMBDA(const int i) {
        bool kept = false;
        for (int d = 0; d < Dim; ++d)
          kept = kept || nhat(i, d) != 0.0;
        const bool in_set = rule_set.extent(0) == 0 || rule_set(i) != 0;
        in_band(i) = kept && in_set ? 1 : 0;
      });
}

} // namespace tensio::normals
