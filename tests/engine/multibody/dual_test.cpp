// The dual numbers against closed-form derivatives: first derivatives through every function the
// twin uses, and second derivatives by nesting (Dual<N, Dual<N>>).

#include "engine/multibody/dual.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dhsim::engine {
namespace {

TEST(Dual, FirstDerivativesOfEveryFunctionMatchClosedForms) {
  using D = Dual<2>;
  const double x0 = 0.7, y0 = 1.9;
  const D x = D::variable(x0, 0), y = D::variable(y0, 1);
  // f = sin(x) y^2 + exp(x / y) - sqrt(x y) + tanh(x - y) + pow(y, 1.5) / cos(x) + 3 / y - |x - y|
  const D f = sin(x) * y * y + exp(x / y) - sqrt(x * y) + tanh(x - y) + pow(y, 1.5) / cos(x) +
              3.0 / y - abs(x - y);
  const double t = std::tanh(x0 - y0), sech2 = 1.0 - t * t;
  const double df_dx = std::cos(x0) * y0 * y0 + std::exp(x0 / y0) / y0 -
                       0.5 * y0 / std::sqrt(x0 * y0) + sech2 +
                       std::pow(y0, 1.5) * std::sin(x0) / (std::cos(x0) * std::cos(x0)) + 1.0;
  const double df_dy = 2.0 * std::sin(x0) * y0 - std::exp(x0 / y0) * x0 / (y0 * y0) -
                       0.5 * x0 / std::sqrt(x0 * y0) - sech2 +
                       1.5 * std::sqrt(y0) / std::cos(x0) - 3.0 / (y0 * y0) - 1.0;
  EXPECT_NEAR(f.d[0], df_dx, 1e-13);
  EXPECT_NEAR(f.d[1], df_dy, 1e-13);
}

TEST(Dual, NestedDualsGiveTheHessian) {
  using D1 = Dual<2>;
  using D2 = Dual<2, D1>;
  const double x0 = 0.4, y0 = -1.3;
  const D2 x = D2::variable(D1::variable(x0, 0), 0), y = D2::variable(D1::variable(y0, 1), 1);
  // f = cos(x) y^3 + x^2 / (1 + y^2) + exp(x y)
  const D2 f = cos(x) * y * y * y + x * x / (1.0 + y * y) + exp(x * y);
  const double e = std::exp(x0 * y0), r = 1.0 + y0 * y0;
  const double f_xx = -std::cos(x0) * y0 * y0 * y0 + 2.0 / r + y0 * y0 * e;
  const double f_yy = 6.0 * std::cos(x0) * y0 + x0 * x0 * (6.0 * y0 * y0 - 2.0) / (r * r * r) +
                      x0 * x0 * e;
  const double f_xy = -3.0 * std::sin(x0) * y0 * y0 - 4.0 * x0 * y0 / (r * r) + e * (1.0 + x0 * y0);
  EXPECT_NEAR(f.v.v, std::cos(x0) * y0 * y0 * y0 + x0 * x0 / r + e, 1e-14);
  EXPECT_NEAR(f.d[0].d[0], f_xx, 1e-13);
  EXPECT_NEAR(f.d[1].d[1], f_yy, 1e-13);
  EXPECT_NEAR(f.d[0].d[1], f_xy, 1e-13);
  EXPECT_NEAR(f.d[1].d[0], f_xy, 1e-13);
  EXPECT_EQ(f.d[0].v, f.v.d[0]);  // the first derivatives, twice
  EXPECT_EQ(scalarValue(f), f.v.v);
}

}  // namespace
}  // namespace dhsim::engine
