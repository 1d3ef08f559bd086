// Kernel facts (method.md §1.1): normalisation in 2D and 3D, compact support, gradient, and the
// discrete partition of unity on the fluid lattice at h = 1.5 dp.
#include "slamsph/physics/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace slamsph;

namespace {
// Simpson's rule for integral_0^{2h} W(r) (2 pi r | 4 pi r^2) dr.
template <int Dim>
double radial_integral(const WendlandC2<Dim>& kernel) {
  const int n = 20000;
  const double b = kernel.support_radius();
  const double step = b / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * step;
    const double shell = Dim == 2 ? 2.0 * pi * r : 4.0 * pi * r * r;
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * kernel.value(r) * shell;
  }
  return sum * step / 3.0;
}
} // namespace

TEST(Kernel, Wendland2DIntegratesToOne) {
  for (double h : {0.00495, 0.015, 1.0})
    EXPECT_NEAR(radial_integral(WendlandC2<2>(h)), 1.0, 1e-9);
}

TEST(Kernel, Wendland3DIntegratesToOne) {
  for (double h : {0.00495, 0.3})
    EXPECT_NEAR(radial_integral(WendlandC2<3>(h)), 1.0, 1e-9);
}

TEST(Kernel, ValueAndGradientVanishAtSupportRadius) {
  const WendlandC2<2> kernel(0.01);
  EXPECT_EQ(kernel.value(0.02), 0.0);
  EXPECT_EQ(kernel.gradient_factor(0.02), 0.0);
  EXPECT_EQ(kernel.value(0.03), 0.0);
  EXPECT_LT(kernel.value(0.02 * (1 - 1e-6)), 1e-20 * kernel.value(0.0) + 1e-18);
  EXPECT_GT(kernel.value(0.0199), 0.0);
}

TEST(Kernel, GradientMatchesFiniteDifferenceOfValue) {
  const double h = 0.01;
  const WendlandC2<2> kernel(h);
  for (double q : {0.1, 0.5, 1.0, 1.5, 1.9}) {
    const double r = q * h, dr = 1e-7 * h;
    const double dw_dr = (kernel.value(r + dr) - kernel.value(r - dr)) / (2 * dr);
    // grad W = F(r) x  =>  dW/dr = F(r) r
    EXPECT_NEAR(kernel.gradient_factor(r) * r, dw_dr, 1e-6 * std::abs(dw_dr)) << "q = " << q;
  }
}

TEST(Kernel, LatticeSumsAtOnePointFiveDp) {
  // At a node of the fluid lattice (where particles start), sum_b V_b grad W_ab vanishes (compared
  // with its natural scale 1/h) and sum_b V_b W_ab is close to 1. Between nodes the Shepard sum
  // stays within 2 % of 1 (Wendland C2 at h = 1.5 dp).
  const double dp = 0.01, h = 1.5 * dp, volume = dp * dp;
  const WendlandC2<2> kernel(h);
  auto sums = [&](const Vec2& x_a) {
    double sum_w = 0.0;
    Vec2 sum_grad{};
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) {
        const Vec2 x_ab = x_a - Vec2{i * dp, j * dp};
        const double r = norm(x_ab);
        sum_w += volume * kernel.value(r);
        sum_grad += volume * kernel.gradient(x_ab, r);
      }
    return std::make_pair(sum_w, sum_grad);
  };
  const auto [w_node, grad_node] = sums({0.0, 0.0});
  EXPECT_LT(norm(grad_node) * h, 1e-3);
  EXPECT_NEAR(w_node, 1.0, 1e-2);
  for (Vec2 x_a : {Vec2{0.3 * dp, 0.17 * dp}, Vec2{0.5 * dp, 0.5 * dp}})
    EXPECT_NEAR(sums(x_a).first, 1.0, 2e-2);
}

TEST(Kernel, BoundaryForceShapeIsPaperEquationTwo) {
  EXPECT_DOUBLE_EQ(boundary_force_shape(0.0), 1.0);
  EXPECT_DOUBLE_EQ(boundary_force_shape(2.0), 0.0);
  EXPECT_DOUBLE_EQ(boundary_force_shape(2.5), 0.0);
  // (1/8)(1 + 3q/2)(2 - q)^3 as printed in the paper
  for (double q : {0.3, 1.0, 1.7})
    EXPECT_NEAR(boundary_force_shape(q), (1 + 1.5 * q) * std::pow(2 - q, 3) / 8.0, 1e-15);
}
