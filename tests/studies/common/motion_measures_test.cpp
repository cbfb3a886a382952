// The measures every optimal-control study reports of a solved motion.

#include "studies/common/motion_measures.h"

#include <gtest/gtest.h>

#include "tests/engine/builtin_avatars.h"

namespace dhsim::studies {
namespace {

TEST(MotionMeasures, MetabolicRateChargesPositiveAndNegativeWorkByTheirEfficiencies) {
  // The reported rate is the goal's integrand without smoothing: 6 N m at +2 rad/s is 12 W of
  // positive work (48 W at 25%), at -2 rad/s 12 W absorbed (10 W at 1.2); 0.5 W per N m of
  // maintenance heat and the basal rate on top. The pelvis' residual force does no muscle work:
  // 100 N at 1 m/s costs nothing.
  const engine::AvatarSystem& avatar = test::builtinSystem(false, engine::Conversion::Merged);
  engine::OcpProblem problem;
  problem.free_dofs = {"knee_flexion_r", "pelvis_tx"};
  problem.positive_work_efficiency = 0.25;
  problem.negative_work_efficiency = 1.2;
  problem.default_maintenance_heat = 0.5;
  problem.basal_rate_W = 80.0;
  engine::Trajectory motion(
      {"u/knee_flexion_r", "tau/knee_flexion_r", "u/pelvis_tx", "tau/pelvis_tx"});
  motion.append(0.0, Eigen::Vector4d(2.0, 6.0, 1.0, 100.0));
  motion.append(0.1, Eigen::Vector4d(-2.0, 6.0, 1.0, 100.0));
  const engine::Trajectory rate = metabolicRate(avatar, problem, motion);
  const int mechanical = rate.findColumn("metabolic/mechanical_W");
  const int maintenance = rate.findColumn("metabolic/maintenance_W");
  const int total = rate.findColumn("metabolic/total_W");
  EXPECT_NEAR(rate.value(0, mechanical), 48.0, 1e-12);
  EXPECT_NEAR(rate.value(1, mechanical), 10.0, 1e-12);
  EXPECT_NEAR(rate.value(0, maintenance), 3.0, 1e-12);
  EXPECT_NEAR(rate.value(0, total), 48.0 + 3.0 + 80.0, 1e-12);
  problem.free_dofs.push_back("ankle_dorsiflexion_r");
  EXPECT_THROW(metabolicRate(avatar, problem, motion), std::invalid_argument);
}

}  // namespace
}  // namespace dhsim::studies
