#pragma once
// The template instance for a scene's run-time dimension and kernel: f(Dim, Shape) is called
// with std::integral_constant<int, d> and the kernel's shape, found by kernel.name in the one
// list of kernels (kernels/kernel_table.hpp) among those this build instantiates
// (TENSIO_KERNELS, kernels/built_kernels.hpp). `tensio run` and `tensio bench` both dispatch
// here, so a kernel without an instance is the same error in both.
#include "kernels/built_kernels.hpp"
#include "kernels/smoothing_kernels.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>

namespace tensio {

// Every shape, in the order of kernels/kernel_table.hpp; src/CMakeLists.txt instantiates those
// of TENSIO_KERNELS.
using KernelShapes = std::tuple<smoothing::CubicSpline, smoothing::WendlandC2,
                                smoothing::QuinticSpline, smoothing::Spiky3>;
static_assert(std::tuple_size_v<KernelShapes> == smoothing::kernel_count,
              "every kernel of kernels/kernel_table.hpp has a shape");

// Which shapes of KernelShapes have an instance: Built::at(i) for the i-th.
struct BuiltKernels {
  static constexpr bool at(std::size_t i) { return smoothing::kernel_built[i]; }
};

namespace detail {

// f(Dim, Shape) for the shape named `name`, among the shapes built: only theirs are called, so
// the instances left out of the build are never linked against (the first shape's call names the
// result type, unevaluated).
template <int Dim, class Built, class Shapes, class F, std::size_t... I>
auto with_shape(const std::string& name, F& f, std::index_sequence<I...>) {
  using Result = decltype(f(std::integral_constant<int, Dim>{}, std::tuple_element_t<0, Shapes>{}));
  std::optional<Result> result;
  (
      [&] {
        using Shape = std::tuple_element_t<I, Shapes>;
        if constexpr (Built::at(I))
          if (!result && name == Shape::name)
            result.emplace(f(std::integral_constant<int, Dim>{}, Shape{}));
      }(),
      ...);
  if (!result)
    throw std::logic_error("no instance for kernel " + name + " (the scene reader refuses it)");
  return std::move(*result);
}

template <int Dim, class Built, class Shapes, class F>
auto with_shape(const std::string& name, F& f) {
  return with_shape<Dim, Built, Shapes>(name, f,
                                        std::make_index_sequence<std::tuple_size_v<Shapes>>{});
}

} // namespace detail

template <class F>
auto with_instance(const Scene& s, F&& f) {
  if (s.dimension == 2)
    return detail::with_shape<2, BuiltKernels, KernelShapes>(s.kernel, f);
  return detail::with_shape<3, BuiltKernels, KernelShapes>(s.kernel, f);
}

} // namespace tensio
