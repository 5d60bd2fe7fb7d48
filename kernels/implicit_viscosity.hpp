#pragma once
// Implicit viscosity: the viscous term of the momentum equation (the paper's eq. 2, methods.md
// "Fluid model"), m_i dv_i/dt = -sum_j k_ij (v_i - v_j) with
//   k_ij = (V_i^2 + V_j^2) eta (-dW/dr) / r_ij >= 0,
// advanced over a step by backward Euler, after the explicit (pressure, surface-tension, body)
// forces have given v*:
//   m_i v_i + dt sum_j k_ij (v_i - v_j) = m_i v*_i,   i.e.  A v = M v*,  A = M + dt K.
// k_ij = k_ji and every row of A is strictly diagonally dominant, so A is symmetric positive
// definite: each velocity component is solved by conjugate gradients with the Jacobi
// preconditioner (KokkosSparse CrsMatrix and spmv, KokkosBlas axpby and update). Backward Euler
// damps every mode, so the step is no longer bound by 0.125 h^2 rho / eta.
// The dot products are ours, not KokkosBlas::dot: a parallel_reduce sums in an order that depends
// on the thread count, and a run must be bitwise identical for any; here each block of a fixed
// size is summed in order, then the block sums in order.
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"

#include <KokkosBlas1_axpby.hpp>
#include <KokkosBlas1_update.hpp>
#include <KokkosSparse_CrsMatrix.hpp>
#include <KokkosSparse_spmv.hpp>

#include <cmath>

namespace tensio::implicit_viscosity {

using Matrix = KokkosSparse::CrsMatrix<double, int, ExecSpace::device_type, void, int>;

// What one solve did: the most CG iterations of any component, and the largest relative
// residual |M v* - A v| / |M v*| it ended with.
struct Report {
  int iterations = 0;
  double residual = 0.0;
  bool converged = true;
};

// Sums of a(i) b(i) in an order fixed by n alone; two that share a vector in one pass (the
// residual's r.z and r.r), so that a CG iteration waits for two results, not three.
class Dot {
public:
  static constexpr int block = 256;

  double operator()(const ScalarField& a, const ScalarField& b, int n) {
    return two(a, b, b, n)[0];
  }

  // {a.b, a.c}
  Kokkos::Array<double, 2> two(const ScalarField& a, const ScalarField& b, const ScalarField& c,
                               int n) {
    const int blocks = (n + block - 1) / block;
    if (static_cast<int>(partial_.extent(0)) < blocks)
      partial_ = allocate<Partials>("tensio::implicit_viscosity::dot_partial", blocks);
    if (total_.extent(0) == 0) {
      total_ = allocate<Partials>("tensio::implicit_viscosity::dot_total", 1);
      total_host_ = Kokkos::create_mirror_view(total_);
    }
    const auto partial = partial_;
    const auto total = total_;
    Kokkos::parallel_for(
        "tensio::implicit_viscosity::dot_blocks", each_particle(blocks),
        KOKKOS_LAMBDA(const int k) {
          const int end = (k + 1) * block < n ? (k + 1) * block : n;
          double ab = 0.0, ac = 0.0;
          for (int i = k * block; i < end; ++i) {
            ab += a(i) * b(i);
            ac += a(i) * c(i);
          }
          partial(k, 0) = ab;
          partial(k, 1) = ac;
        });
    Kokkos::parallel_for(
        "tensio::implicit_viscosity::dot_sum", each_particle(1), KOKKOS_LAMBDA(const int) {
          double ab = 0.0, ac = 0.0;
          for (int k = 0; k < blocks; ++k) {
            ab += partial(k, 0);
            ac += partial(k, 1);
          }
          total(0, 0) = ab;
          total(0, 1) = ac;
        });
    Kokkos::deep_copy(total_host_, total_);
    return {total_host_(0, 0), total_host_(0, 1)};
  }

private:
  using Partials = Kokkos::View<double* [2], MemSpace>;
  Partials partial_, total_;
  Partials::HostMirror total_host_;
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
  // neighbour list's row, in its order (k_ij = 0 for an entry beyond r_c).
  void assemble(const NeighborList& neighbors, const smoothing::Kernel<Shape, Dim>& kernel,
                double eta, double dt, const VectorField<Dim>& x, const ScalarField& m,
                const ScalarField& volume, int n) {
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
    const auto used = std::make_pair(0, nnz);
    matrix_ = Matrix("tensio::implicit_viscosity::A", n, n, nnz, Kokkos::subview(values_, used),
                     row_map_, Kokkos::subview(entries_, used));
    n_ = n;
  }

  // Solves A v = M v* for each component of v, in place, from v* as the first guess.
  Report solve(const VectorField<Dim>& v, const ScalarField& m, double tolerance,
               int max_iterations) {
    const int n = n_;
    for (auto* w : {&b_, &u_, &r_, &z_, &p_, &q_, &inverse_diagonal_})
      if (static_cast<int>(w->extent(0)) != n)
        *w = allocate<ScalarField>("tensio::implicit_viscosity::work", n);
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
          "tensio::implicit_viscosity::right_hand_side", each_particle(n),
          KOKKOS_LAMBDA(const int i) {
            u(i) = v(i, d);
            b(i) = m(i) * v(i, d);
          });
      const Report component = conjugate_gradients(tolerance, max_iterations);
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

  const Matrix& matrix() const { return matrix_; }

private:
  // Jacobi-preconditioned CG on A u = b from the guess in u.
  Report conjugate_gradients(double tolerance, int max_iterations) {
    const int n = n_;
    Report report;
    const double b_norm = std::sqrt(dot_(b_, b_, n));
    if (b_norm == 0.0) {
      Kokkos::deep_copy(u_, 0.0);
      return report;
    }
    KokkosSparse::spmv("N", 1.0, matrix_, u_, 0.0, q_); // q = A u
    KokkosBlas::update(1.0, b_, -1.0, q_, 0.0, r_);     // r = b - A u
    apply_jacobi(z_, inverse_diagonal_, r_, n);
    Kokkos::deep_copy(p_, z_);
    auto rz_rr = dot_.two(r_, z_, r_, n);
    double rz = rz_rr[0];
    report.residual = std::sqrt(rz_rr[1]) / b_norm;
    while (report.residual > tolerance) {
      if (report.iterations == max_iterations) {
        report.converged = false;
        break;
      }
      KokkosSparse::spmv("N", 1.0, matrix_, p_, 0.0, q_); // q = A p
      const double alpha = rz / dot_(p_, q_, n);
      KokkosBlas::axpby(alpha, p_, 1.0, u_);  // u += alpha p
      KokkosBlas::axpby(-alpha, q_, 1.0, r_); // r -= alpha q
      apply_jacobi(z_, inverse_diagonal_, r_, n);
      rz_rr = dot_.two(r_, z_, r_, n);
      KokkosBlas::axpby(1.0, z_, rz_rr[0] / rz, p_); // p = z + beta p
      rz = rz_rr[0];
      ++report.iterations;
      report.residual = std::sqrt(rz_rr[1]) / b_norm;
    }
    return report;
  }

  IndexField row_map_, entries_;
  ScalarField values_;
  Matrix matrix_;
  ScalarField b_, u_, r_, z_, p_, q_, inverse_diagonal_;
  Dot dot_;
  int n_ = 0;
};

} // namespace tensio::implicit_viscosity
