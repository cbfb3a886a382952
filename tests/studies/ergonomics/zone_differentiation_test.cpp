// Zone differentiation against the planar two-link arm's analytic annulus of reach.

#include <gtest/gtest.h>

#include <cmath>

#include "studies/ergonomics/zone_differentiation.h"
#include "tests/engine/test_models.h"

namespace dhsim::studies {
namespace {

TEST(ZoneDifferentiation, PlanarArmReproducesTheAnnulusOfReach) {
  const double l1 = 0.5, l2 = 0.3, elbow = 2.5;  // elbow within +-2.5 rad
  auto arm = test::planarArm(l1, l2, -elbow, elbow);
  const double r_in = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(elbow));
  const double r_out = l1 + l2;
  engine::PostureProblem base;
  base.weights = {1.0, 0.0, 0.0, 0.0};
  ZoneGrid grid;
  grid.point = "tip";
  grid.lower_G_m = Eigen::Vector3d(-1.0, -1.0, 0.0);
  grid.upper_G_m = Eigen::Vector3d(1.0, 1.0, 0.0);
  grid.resolution[0] = grid.resolution[1] = 21;
  grid.resolution[2] = 1;
  grid.measures = {"displacement", "discomfort"};
  grid.threads = 2;
  const ZoneResult z = differentiateZone(arm, base, grid);
  ASSERT_EQ(z.points_G_m.size(), 441u);
  EXPECT_EQ(z.failed, 0);
  int checked = 0, inside = 0;
  for (size_t i = 0; i < z.points_G_m.size(); ++i) {
    const double r = z.points_G_m[i].head<2>().norm();
    if (std::abs(r - r_in) < 1e-3 || std::abs(r - r_out) < 1e-3) continue;  // on the boundary
    ++checked;
    const bool expected = r > r_in && r < r_out;
    inside += expected;
    EXPECT_EQ(bool(z.reachable[i]), expected) << "r = " << r;
    const double distance = expected ? 0.0 : (r > r_out ? r - r_out : r_in - r);
    EXPECT_NEAR(z.residual_m[i], distance, 1e-6) << "r = " << r;
    for (size_t m = 0; m < z.measures.size(); ++m) {
      if (expected) {
        EXPECT_GE(z.gray[m][i], 0);
        EXPECT_LE(z.gray[m][i], 255);
      } else {
        EXPECT_EQ(z.gray[m][i], kUnreachableGray);
      }
    }
  }
  EXPECT_GT(checked, 400);
  EXPECT_GE(z.reachable_count, inside);
  // The worst reachable point of each measure is graded 255.
  for (size_t m = 0; m < z.measures.size(); ++m)
    EXPECT_EQ(*std::max_element(z.gray[m].begin(), z.gray[m].end()), 255);
  EXPECT_LE(z.envelope_upper_G_m.x(), r_out + 1e-9);
  EXPECT_GE(z.envelope_lower_G_m.x(), -r_out - 1e-9);
}

TEST(ZoneDifferentiation, EmptyOrInvertedBoxIsRejected) {
  auto arm = test::planarArm(0.5, 0.3, -2.5, 2.5);
  ZoneGrid grid;
  grid.point = "tip";
  grid.lower_G_m = Eigen::Vector3d(1.0, -1.0, 0.0);
  grid.upper_G_m = Eigen::Vector3d(-1.0, 1.0, 0.0);
  grid.resolution[0] = grid.resolution[1] = 3;
  try {
    differentiateZone(arm, {}, grid);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inverted box along x"), std::string::npos) << e.what();
  }
  grid.lower_G_m.x() = -1.0;
  grid.upper_G_m.x() = 1.0;
  grid.point = "elbow_tip";
  EXPECT_THROW(differentiateZone(arm, {}, grid), std::invalid_argument);
}

}  // namespace
}  // namespace dhsim::studies
