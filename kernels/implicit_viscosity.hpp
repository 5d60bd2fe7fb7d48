#pragma once
// Implicit viscosity: the viscous term of the momentum equation (the paper's eq. 2, methods.md
// "Fluid model"), m_i dv_i/dt = -sum_j k_ij (v_i - v_j) with
//   k_ij = (V_i^2 + V_j^2) eta (-dW/dr) / r_ij >= 0,
// advanced over a step by backward Euler, after the explicit (pressure, surface-tension, body)
// forces have given v*:
//   m_i v_i + dt sum_j k_ij (v_i - v_j) = m_i v*_i,   i.e.  A v = M v*,  A = M + dt K.
// k_ij = k_ji and every row of A is strictly diagonally dominant, so A is symmetric positive
// definite: each velocity component is solved by conjugate gradients with the Jacobi
// preconditioner (A in compressed rows, KokkosBlas axpby and update). Backward Euler damps every
// mode, so the step is no longer bound by 0.125 h^2 rho / eta.
// Every sum is taken in an order that depends neither on the thread count, nor on the ranks, nor
// on the backend: A p is our own row-by-row product, each row summed in its entries' order (the
// neighbour list's, by id), where KokkosSparse::spmv splits a row into interleaved partial sums
// chosen by the row's length and the backend; and the dot products are reproducible
// (reproducible_dot.hpp), where KokkosBlas::dot's last bits depend on the thread count.
// On several ranks (issue 19) a rank holds the rows of its owned particles, whose columns
// include its ghosts: the vectors that A multiplies (u, p) have their ghosts refreshed, so that
// every rank, and one rank, take the same iterations to the same bits.
#include "kernels/neighbor_list.hpp"
#include "kernels/reproducible_sum.hpp"
#include "kernels/smoothing_kernels.hpp"

#include <KokkosBlas1_axpby.hpp>
#include <KokkosBlas1_update.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace tensio::implicit_viscosity {

// What one solve did: the most CG iterations of any component, and the largest relative
// residual |M v* - A v| / |M v*| it ended with.
struct Report {
  int iterations = 0;
  double residual = 0.0;
  bool converged = true;
};

// What the solve needs of the ranks (parallel/halo.hpp, parallel/ranks.hpp); left empty, the
// solve is one rank's.
// Its collectives max and sum are reproducible::SumRanks'.
struct Ranks : reproducible::SumRanks {
  std::function<void(const ScalarField&)> refresh_ghosts; // the owners' values into the ghosts
};

// The terms a_i b_i and a_i c_i of {a.b, a.c}.
struct Products {
  ScalarField a, b, c;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, double (&t)[2]) const {
    t[0] = a(i) * b(i);
    t[1] = a(i) * c(i);
  }
};

// {a.b, a.c} over the first n entries on every rank, of count terms in all, from this rank's
// largest |a_i b_i| and |a_i c_i| (the first pass, which a kernel that writes a, b or c can take
// as it goes): the maxima over ranks set the grids, and one more pass sums the parts.
inline Kokkos::Array<double, 2> dot_two_from(const reproducible::Largest& largest,
                                             const ScalarField& a, const ScalarField& b,
                                             const ScalarField& c, int n, long count,
                                             const Ranks& ranks) {
  return reproducible::sums_from<2>("tensio::implicit_viscosity::dot_parts",
                                    reproducible::Maxima<2>{{largest.ab, largest.ac}},
                                    Products{a, b, c}, n, count, ranks);
}

// {a.b, a.c}: two that share a vector in the same passes (the residual's r.z and r.r).
inline Kokkos::Array<double, 2> dot_two(const ScalarField& a, const ScalarField& b,
                                        const ScalarField& c, int n, long count,
                                        const Ranks& ranks = {}) {
  return reproducible::sums<2>("tensio::implicit_viscosity::dot_largest",
                               "tensio::implicit_viscosity::dot_parts", Products{a, b, c}, n, count,
                               ranks);
}

inline double dot(const ScalarField& a, const ScalarField& b, int n, long count,
                  const Ranks& ranks = {}) {
  return dot_two(a, b, b, n, count, ranks)[0];
}

// y = A x for A in compressed rows (row_map, entries, values), over n rows, each row's entries
// summed in their order (the diagonal, then the neighbour list's row); and the largest
// |x_i y_i|, the first pass of x.y.
struct Product : reproducible::LargestReduction {
  IndexField row_map, entries;
  ScalarField values, x, y;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, reproducible::Largest& l) const {
    double sum = 0.0;
    for (int k = row_map(i); k < row_map(i + 1); ++k)
      sum += values(k) * x(entries(k));
    y(i) = sum;
    keep(l, x(i) * sum, 0.0);
  }
};

inline reproducible::Largest multiply(const Product& product, int n) {
  reproducible::Largest most{0.0, 0.0};
  Kokkos::parallel_reduce("tensio::implicit_viscosity::multiply", each_particle(n), product, most);
  return most;
}

// One CG iteration's updates in one pass: u += alpha p, r -= alpha q, z = D^-1 r (the Jacobi
// preconditioner), and the largest |r_i z_i| and |r_i r_i|, the first pass of r.z and r.r.
struct Step : reproducible::LargestReduction {
  ScalarField u, p, r, q, z, inverse_diagonal;
  double alpha;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, reproducible::Largest& l) const {
    u(i) += alpha * p(i);
    r(i) -= alpha * q(i);
    z(i) = inverse_diagonal(i) * r(i);
    keep(l, r(i) * z(i), r(i) * r(i));
  }
};

// z = D^-1 r, the Jacobi preconditioner (a free function: CUDA's extended lambdas may not live
// in private members).
inline void apply_jacobi(const ScalarField& z, const ScalarField& inverse_diagonal,
                         const ScalarField& r, int n) {
  Kokkos::parallel_for(
      "tensio::implicit_viscosity::precondition", each_particle(n),
      KOKKOS_LAMBDA(const int i) { z(i) = inverse_diagonal(i) * r(i); });
}

// The system matrix A = M + dt K, rebuilt after each binning; its storage grows as needed.
template <int Dim, class Shape>
class ViscousSystem {
public:
  // Row i: the diagonal m_i + dt sum_j k_ij first, then -dt k_ij for each entry j of the
  // neighbour list's row, in its order (k_ij = 0 for an entry beyond r_c). The rows are the n
  // owned particles'; the columns, all the rank holds (owned and ghosts: columns >= n).
  void assemble(const NeighborList& neighbors, const smoothing::Kernel<Shape, Dim>& kernel,
                double eta, double dt, const VectorField<Dim>& x, const ScalarField& m,
                const ScalarField& volume, int n, int columns) {
    // the rows are the neighbour list's, each with the diagonal in front
    if (static_cast<int>(row_map_.extent(0)) != n + 1)
      row_map_ = allocate<IndexField>("tensio::implicit_viscosity::row_map", n + 1);
    const auto row_map = row_map_;
    const auto count = neighbors.count;
    int nnz = 0;
    Kokkos::parallel_scan(
        "tensio::implicit_viscosity::row_map", Kokkos::RangePolicy<ExecSpace>(0, n + 1),
        KOKKOS_LAMBDA(const int i, int& offset, const bool final) {
          if (final)
            row_map(i) = offset;
          offset += i < n ? count(i) + 1 : 0;
        },
        nnz);
    if (static_cast<int>(entries_.extent(0)) < nnz) {
      // room for a quarter more, so that the storage is not grown at every step
      entries_ = allocate<IndexField>("tensio::implicit_viscosity::entries", nnz + nnz / 4 + 1);
      values_ = allocate<ScalarField>("tensio::implicit_viscosity::values", nnz + nnz / 4 + 1);
    }
    const auto entries = entries_;
    const auto values = values_;
    Kokkos::parallel_for(
        "tensio::implicit_viscosity::assemble", each_particle(n), KOKKOS_LAMBDA(const int i) {
          const double volume_i = volume(i);
          const int first = row_map(i);
          int k = first + 1;
          double diagonal = m(i);
          // every entry of the list's row, zero beyond r_c (the pairs a Verlet skin holds)
          const double cutoff_squared = neighbors.cutoff_squared;
          for_each_listed(neighbors, x, i, load<Dim>(x, i),
                          [&](const int j, const Vec<Dim>&, const double r2) {
                            double k_ij = 0.0;
                            if (r2 < cutoff_squared) {
                              const double r = compat::sqrt(r2);
                              const double volume_j = volume(j);
                              k_ij = (volume_i * volume_i + volume_j * volume_j) * eta *
                                     (-kernel.derivative(r)) / r;
                              diagonal += dt * k_ij;
                            }
                            entries(k) = j;
                            values(k) = -dt * k_ij;
                            ++k;
                          });
          entries(first) = i;
          values(first) = diagonal;
        });
    n_ = n;
    columns_ = columns;
  }

  // Solves A v = M v* for each component of v, in place, from v* as the first guess: the owned
  // particles' v, from the v of all the rank holds (the ghosts' current).
  Report solve(const VectorField<Dim>& v, const ScalarField& m, double tolerance,
               int max_iterations, const Ranks& ranks = {}) {
    const int n = n_, columns = columns_;
    for (auto* w : {&b_, &r_, &z_, &q_, &inverse_diagonal_})
      if (static_cast<int>(w->extent(0)) != n)
        *w = allocate<ScalarField>("tensio::implicit_viscosity::work", n);
    for (auto* w : {&u_, &p_}) // multiplied by A: with the ghosts
      if (static_cast<int>(w->extent(0)) != columns)
        *w = allocate<ScalarField>("tensio::implicit_viscosity::work", columns);
    std::vector<long> count{n};
    if (ranks.sum)
      ranks.sum(count);
    const auto inverse_diagonal = inverse_diagonal_;
    const auto values = values_;
    const auto row_map = row_map_;
    Kokkos::parallel_for(
        "tensio::implicit_viscosity::jacobi", each_particle(n),
        KOKKOS_LAMBDA(const int i) { inverse_diagonal(i) = 1.0 / values(row_map(i)); });
    Report report;
    for (int d = 0; d < Dim; ++d) {
      const auto b = b_;
      const auto u = u_;
      Kokkos::parallel_for(
          "tensio::implicit_viscosity::right_hand_side", each_particle(columns),
          KOKKOS_LAMBDA(const int i) {
            u(i) = v(i, d);
            if (i < n)
              b(i) = m(i) * v(i, d);
          });
      const Report component = conjugate_gradients(tolerance, max_iterations, count[0], ranks);
      report.iterations =
          component.iterations > report.iterations ? component.iterations : report.iterations;
      report.residual = component.residual > report.residual ? component.residual : report.residual;
      report.converged = report.converged && component.converged;
      Kokkos::parallel_for(
          "tensio::implicit_viscosity::store", each_particle(n),
          KOKKOS_LAMBDA(const int i) { v(i, d) = u(i); });
    }
    return report;
  }

private:
  // Jacobi-preconditioned CG on A u = b from the guess in u (whose ghosts are current).
  // count: the rows over all ranks.
  Report conjugate_gradients(double tolerance, int max_iterations, long count, const Ranks& ranks) {
    const int n = n_;
    const auto owned = std::make_pair(0, n);
    const auto u = Kokkos::subview(u_, owned), p = Kokkos::subview(p_, owned);
    Report report;
    const double b_norm = std::sqrt(dot(b_, b_, n, count, ranks));
    if (b_norm == 0.0) {
      Kokkos::deep_copy(u, 0.0);
      return report;
    }
    multiply({{}, row_map_, entries_, values_, u_, q_}, n); // q = A u
    KokkosBlas::update(1.0, b_, -1.0, q_, 0.0, r_);         // r = b - A u
    apply_jacobi(z_, inverse_diagonal_, r_, n);
    Kokkos::deep_copy(p, z_);
    if (ranks.refresh_ghosts)
      ranks.refresh_ghosts(p_);
    auto rz_rr = dot_two(r_, z_, r_, n, count, ranks);
    double rz = rz_rr[0];
    report.residual = std::sqrt(rz_rr[1]) / b_norm;
    while (report.residual > tolerance) {
      if (report.iterations == max_iterations) {
        report.converged = false;
        break;
      }
      // q = A p and p.q
      const auto pq_most = multiply({{}, row_map_, entries_, values_, p_, q_}, n);
      const double alpha = rz / dot_two_from(pq_most, p_, q_, q_, n, count, ranks)[0];
      // u += alpha p, r -= alpha q, z = D^-1 r, and r.z, r.r
      reproducible::Largest rz_rr_most{0.0, 0.0};
      Kokkos::parallel_reduce("tensio::implicit_viscosity::step", each_particle(n),
                              Step{{}, u_, p_, r_, q_, z_, inverse_diagonal_, alpha}, rz_rr_most);
      rz_rr = dot_two_from(rz_rr_most, r_, z_, r_, n, count, ranks);
      KokkosBlas::axpby(1.0, z_, rz_rr[0] / rz, p); // p = z + beta p
      if (ranks.refresh_ghosts)
        ranks.refresh_ghosts(p_);
      rz = rz_rr[0];
      ++report.iterations;
      report.residual = std::sqrt(rz_rr[1]) / b_norm;
    }
    return report;
  }

  IndexField row_map_, entries_;
  ScalarField values_;
  ScalarField b_, u_, r_, z_, p_, q_, inverse_diagonal_;
  int n_ = 0, columns_ = 0;
};

} // namespace tensio::implicit_viscosity
