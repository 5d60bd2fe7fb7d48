// Turns the scene's runtime choices (dimension, kernel) into one template instance.
#include "app/run_case.hpp"
#include "kernels/smoothing_kernels.hpp"

#include <stdexcept>

namespace tensio {
namespace {

template <int Dim>
int by_kernel(const Scene& s, const Plan& p, const InitialState& i, double c0,
              const RunOptions& o) {
  if (s.kernel == smoothing::CubicSpline::name)
    return run_case<Dim, smoothing::CubicSpline>(s, p, i, c0, o);
  if (s.kernel == smoothing::WendlandC2::name)
    return run_case<Dim, smoothing::WendlandC2>(s, p, i, c0, o);
  if (s.kernel == smoothing::QuinticSpline::name)
    return run_case<Dim, smoothing::QuinticSpline>(s, p, i, c0, o);
  if (s.kernel == smoothing::Spiky3::name)
    return run_case<Dim, smoothing::Spiky3>(s, p, i, c0, o);
  throw std::logic_error("no instance for kernel " + s.kernel);
}

} // namespace

int dispatch_run(const Scene& s, const Plan& p, const InitialState& i, double c0,
                 const RunOptions& o) {
  return s.dimension == 2 ? by_kernel<2>(s, p, i, c0, o) : by_kernel<3>(s, p, i, c0, o);
}

} // namespace tensio
