// The dispatch to a template instance (src/app/instance.hpp) calls the instance of the scene's
// kernel, and calls no instance a build leaves out (TENSIO_KERNELS), so that this file links
// without them: asking for one of those is an error, not a call.
#include "app/instance.hpp"
#include "kernels/built_kernels.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>

namespace tensio {
namespace {

struct ShapeA {
  static constexpr const char* name = "a";
};
struct ShapeB {
  static constexpr const char* name = "b";
};
struct ShapeC {
  static constexpr const char* name = "c";
};
using Shapes = std::tuple<ShapeA, ShapeB, ShapeC>;

// Only b is built.
struct OnlyB {
  static constexpr bool at(std::size_t i) { return i == 1; }
};

struct Called {
  int dim;
  std::string shape;
};

// The instances of a and c are declared and not defined, as those a build leaves out: a call to
// one would not link.
template <int Dim, class Shape>
Called left_out();

const auto record = [](auto dim, auto shape) {
  using Shape = decltype(shape);
  if constexpr (std::is_same_v<Shape, ShapeB>)
    return Called{decltype(dim)::value, Shape::name};
  else
    return left_out<decltype(dim)::value, Shape>();
};

TEST(Instance, CallsTheBuiltInstanceOfTheNamedKernel) {
  auto f = record;
  const Called c = detail::with_shape<3, OnlyB, Shapes>("b", f);
  EXPECT_EQ(c.dim, 3);
  EXPECT_EQ(c.shape, "b");
}

TEST(Instance, AKernelLeftOutOfTheBuildIsAnError) {
  const auto call = [](const std::string& name) {
    auto f = record;
    return detail::with_shape<2, OnlyB, Shapes>(name, f);
  };
  EXPECT_THROW(call("a"), std::logic_error);
  EXPECT_THROW(call("c"), std::logic_error);
  EXPECT_THROW(call("d"), std::logic_error);
}

// The tests run scenes on every kernel: cmake/TensioKernels.cmake builds them only with all.
TEST(Instance, TheTestBuildHasEveryKernel) {
  for (int i = 0; i < smoothing::kernel_count; ++i)
    EXPECT_TRUE(smoothing::is_built(smoothing::kernel_table[i].name))
        << smoothing::kernel_table[i].name;
  EXPECT_FALSE(smoothing::is_built("gaussian"));
  EXPECT_EQ(std::string(smoothing::built_kernel_list),
            "cubic_spline, wendland_c2, quintic_spline, spiky3");
}

} // namespace
} // namespace tensio
