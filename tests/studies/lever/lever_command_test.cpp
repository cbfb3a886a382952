// `dhsim lever` and `dhsim verify` as a user runs them, on a coarse mesh: the files, the summary,
// the hand paths recomputed independently from solution.sto (DH matrix products of the scaled
// model, not Simbody), the metabolic rate recomputed from the torques and speeds, the forward-
// simulation replay, an unreachable handle and bad input.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "engine/simulation/trajectory_io.h"
#include "models/avatar_description.h"
#include "models/avatar_scaling.h"
#include "studies/lever/lever_scenario.h"
#include "tests/studies/study_test_support.h"

namespace {

using dhsim::test::freshDir;

using dhsim::test::CommandRun;
constexpr double kDegToRad = M_PI / 180.0;

/// A folder of this test process alone: ctest runs the tests of this binary in parallel processes.

std::string builtinLeverText() {
  std::ifstream is(std::string(DHSIM_SOURCE_DIR) + "/studies/scenarios/lever.yaml");
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

/// The built-in scenario with `from` replaced by `to` (which must occur), written to `dir`.
std::string scenarioWith(const std::filesystem::path& dir, const std::string& from,
                         const std::string& to) {
  std::string text = builtinLeverText();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  static int count = 0;
  const std::string path = (dir / ("scenario_in_" + std::to_string(++count) + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream is(path);
  return nlohmann::json::parse(is);
}

/// The coarse lever (6 Hermite-Simpson intervals), solved once per test binary.
struct CoarseLever {
  std::filesystem::path dir;
  CommandRun run;
};
const CoarseLever& coarseLever() {
  static const CoarseLever solved = [] {
    CoarseLever c;
    c.dir = freshDir("coarse");
    c.run = dhsim::test::runDhsim("lever --intervals 6 --out " + c.dir.string());
    return c;
  }();
  return solved;
}

/// Position of a named point at posture q by the DH matrix products of the model.
Eigen::Vector3d pointAt(const dhsim::models::AvatarModel& model, const Eigen::VectorXd& q,
                        const std::string& name) {
  const dhsim::models::Point& p = model.points()[model.findPoint(name)];
  return model.framePose(q, p.frame) * p.position_m;
}

TEST(LeverScenario, TimeLawsRunRestToRest) {
  using dhsim::studies::pathFraction;
  for (const char* law : {"minimum-jerk", "smoothstep"}) {
    EXPECT_DOUBLE_EQ(pathFraction(law, 0.0), 0.0) << law;
    EXPECT_DOUBLE_EQ(pathFraction(law, 1.0), 1.0) << law;
    EXPECT_NEAR(pathFraction(law, 0.5), 0.5, 1e-15) << law;
    const double h = 1e-4;  // speed at the ends ~ 0 (s ~ t^3 or t^2)
    EXPECT_LT(pathFraction(law, h) / h, 1e-3) << law;
    EXPECT_LT((1.0 - pathFraction(law, 1.0 - h)) / h, 1e-3) << law;
  }
  // Minimum jerk peaks at 15/8 of the mean speed at mid-motion.
  const double h = 1e-6;
  EXPECT_NEAR(
      (pathFraction("minimum-jerk", 0.5 + h) - pathFraction("minimum-jerk", 0.5 - h)) / (2 * h),
      1.875, 1e-6);
  EXPECT_THROW(pathFraction("cubic", 0.5), std::invalid_argument);
}

TEST(LeverScenario, InterpolatedTorqueMidpointsReachTheProblem) {
  const auto dir = freshDir("midpoints");
  const dhsim::studies::LeverScenario tied = dhsim::studies::loadLeverScenario("lever");
  EXPECT_TRUE(tied.interpolate_torque_midpoints);
  const dhsim::studies::LeverScenario free_midpoints =
      dhsim::studies::loadLeverScenario(scenarioWith(dir, "interpolate_torque_midpoints: true",
                                                     "interpolate_torque_midpoints: false"));
  EXPECT_FALSE(free_midpoints.interpolate_torque_midpoints);
  EXPECT_TRUE(dhsim::studies::buildLever(tied, 50).problem.interpolate_torque_midpoints);
  EXPECT_FALSE(dhsim::studies::buildLever(free_midpoints, 50).problem.interpolate_torque_midpoints);
}

TEST(LeverCommand, CoarseLeverIsSolvedAndWritesEveryFile) {
  const CoarseLever& c = coarseLever();
  ASSERT_EQ(c.run.exit_code, 0) << c.run.output;
  EXPECT_NE(c.run.output.find("lever: iteration"), std::string::npos) << "no progress lines";
  EXPECT_NE(c.run.output.find("infeasibility"), std::string::npos);
  for (const char* file :
       {"solution.sto", "metabolic.sto", "hand_path.sto", "verification.json", "motion.glb",
        "report.html", "summary.json", "scenario.yaml", "torso_angles.png", "torso_torques.png",
        "right_arm_angles.png", "right_arm_torques.png"}) {
    EXPECT_TRUE(std::filesystem::exists(c.dir / file)) << file;
  }
  const nlohmann::json s = readJson(c.dir / "summary.json");
  EXPECT_EQ(s["status"], "solved");
  EXPECT_EQ(s["percentile"], 50);
  EXPECT_EQ(s["free_dofs"], 30);
  EXPECT_GT(s["iterations"].get<int>(), 0);
  EXPECT_FALSE(s.contains("solve_time_s"));  // timing.json: summary.json is the same every run
  EXPECT_GT(readJson(c.dir / "timing.json")["solve_time_s"].get<double>(), 0.0);
  // At least the basal rate over the 2 s; the arm works against gravity and the handle on top.
  const double basal_W = s["basal_rate_W"].get<double>();
  EXPECT_GT(basal_W, 50.0);
  EXPECT_LT(basal_W, 120.0);
  EXPECT_GT(s["metabolic_energy_J"].get<double>(), 2.0 * basal_W);
  ASSERT_EQ(s["peak_torque_Nm"].size(), 30u);
  // The right shoulder holds the arm up and pulls: its flexion torque is not zero.
  EXPECT_GT(s["peak_torque_Nm"]["shoulder_flexion_r"].get<double>(), 1.0);
  ASSERT_TRUE(s["verification"].contains("rms_joint_error_deg"));
  ASSERT_TRUE(s["verification"].contains("max_point_error_cm"));
}

TEST(LeverCommand, HandsFollowTheHandleAndHoldTheWheel) {
  const CoarseLever& c = coarseLever();
  ASSERT_EQ(c.run.exit_code, 0) << c.run.output;
  // The seated 50th-percentile male rebuilt from the scenario's own definition.
  auto model = dhsim::models::scaleAvatar(
      dhsim::models::loadAvatarDescription(dhsim::models::builtinAvatarPath(false)),
      dhsim::models::presetBody(dhsim::models::Sex::Male, 50));
  Eigen::VectorXd q = model.neutralPosture();
  for (const char* dof : {"hip_flexion_r", "hip_flexion_l", "knee_flexion_r", "knee_flexion_l"})
    q[model.dofIndex(dof)] += 90.0 * kDegToRad;
  double lowest = 1e9;
  for (const dhsim::models::Point& p : model.points())
    lowest = std::min(lowest, (model.framePose(q, p.frame) * p.position_m).z());
  q[model.dofIndex("pelvis_tz")] -= lowest;
  const Eigen::Vector3d hip = pointAt(model, q, "hip_point");
  const Eigen::Vector3d start = hip + Eigen::Vector3d(0.10, -0.30, 0.60),
                        end = hip + Eigen::Vector3d(0.10, -0.30, 0.20),
                        wheel = hip + Eigen::Vector3d(0.40, 0.16, 0.62);

  const dhsim::engine::Trajectory t = dhsim::engine::readSto((c.dir / "solution.sto").string(),
                                                             dhsim::engine::angularColumns(model));
  ASSERT_GE(t.numRows(), 13);  // 6 intervals, Hermite-Simpson: 13 points
  EXPECT_NEAR(t.time_s().back(), 2.0, 1e-12);
  // hand_path.sto: the hand on the avatar and the handle it holds, row for row with the solution.
  const dhsim::engine::Trajectory path =
      dhsim::engine::readSto((c.dir / "hand_path.sto").string(), {});
  ASSERT_EQ(path.numRows(), t.numRows());
  double worst_path_hand = 0.0, worst_path_handle = 0.0;
  double worst_handle = 0.0, worst_wheel = 0.0, lowest_handle = 1e9, highest_handle = -1e9;
  for (int row = 0; row < t.numRows(); ++row) {
    Eigen::VectorXd qr = q;
    for (int k = 0; k < model.numDofs(); ++k) {
      const int col = t.findColumn("q/" + model.frames()[model.dofFrame(k)].name);
      if (col >= 0) qr[k] = t.value(row, col);
    }
    const double s = t.time_s()[row] / 2.0;
    const double f = s * s * s * (10 - 15 * s + 6 * s * s);
    const Eigen::Vector3d grip_r = pointAt(model, qr, "grip_r");
    worst_handle = std::max(worst_handle, (grip_r - (start + f * (end - start))).norm());
    ASSERT_EQ(path.time_s()[row], t.time_s()[row]);
    const auto column = [&](const std::string& name) {
      const int k = path.findColumn(name);
      EXPECT_GE(k, 0) << name;
      return k < 0 ? 0.0 : path.value(row, k);
    };
    const Eigen::Vector3d path_hand(column("hand/x_m"), column("hand/y_m"), column("hand/z_m"));
    const Eigen::Vector3d path_handle(column("handle/x_m"), column("handle/y_m"),
                                      column("handle/z_m"));
    worst_path_hand = std::max(worst_path_hand, (path_hand - grip_r).norm());
    worst_path_handle =
        std::max(worst_path_handle, (path_handle - (start + f * (end - start))).norm());
    worst_wheel = std::max(worst_wheel, (pointAt(model, qr, "grip_l") - wheel).norm());
    lowest_handle = std::min(lowest_handle, grip_r.z() - hip.z());
    highest_handle = std::max(highest_handle, grip_r.z() - hip.z());
  }
  std::cout << "[measure] coarse lever: handle within " << 1e3 * worst_handle
            << " mm of the line, wheel within " << 1e3 * worst_wheel << " mm\n";
  // Both held exactly (lever.yaml: tolerance 0), to the solver's constraint tolerance of 1e-4 m
  // per axis.
  EXPECT_LE(worst_handle, std::sqrt(3.0) * 1e-4);
  EXPECT_LE(worst_wheel, std::sqrt(3.0) * 1e-4);
  EXPECT_LT(worst_path_hand, 1e-9);
  EXPECT_LT(worst_path_handle, 1e-9);
  // The hand travels the whole 40 cm of the lever.
  EXPECT_NEAR(highest_handle, 0.60, 2e-4);
  EXPECT_NEAR(lowest_handle, 0.20, 2e-4);
  // The held DOFs stay out of the file; the free ones are all there with their torques.
  EXPECT_LT(t.findColumn("q/knee_flexion_r"), 0);
  EXPECT_GE(t.findColumn("tau/spine1_flexion"), 0);
  EXPECT_GE(t.findColumn("tau/wrist_deviation_l"), 0);
}

TEST(LeverCommand, MetabolicRateIsTheSantosSumOfTheSolution) {
  const CoarseLever& c = coarseLever();
  ASSERT_EQ(c.run.exit_code, 0) << c.run.output;
  const nlohmann::json s = readJson(c.dir / "summary.json");
  const double basal = s["basal_rate_W"].get<double>(), h = 1.0;  // lever.yaml: 1 W per N m
  auto model = dhsim::models::scaleAvatar(
      dhsim::models::loadAvatarDescription(dhsim::models::builtinAvatarPath(false)),
      dhsim::models::presetBody(dhsim::models::Sex::Male, 50));
  const dhsim::engine::Trajectory t = dhsim::engine::readSto((c.dir / "solution.sto").string(),
                                                             dhsim::engine::angularColumns(model));
  const dhsim::engine::Trajectory m =
      dhsim::engine::readSto((c.dir / "metabolic.sto").string(), {});
  ASSERT_EQ(m.numRows(), t.numRows());
  const int total = m.findColumn("metabolic/total_W");
  ASSERT_GE(total, 0);
  double energy = 0.0;
  for (int row = 0; row < t.numRows(); ++row) {
    double rate = basal;
    for (int col = 0; col < t.numColumns(); ++col) {
      const std::string& name = t.columns()[col];
      if (name.rfind("tau/", 0) != 0) continue;
      const double tau = t.value(row, col), u = t.value(row, t.findColumn("u/" + name.substr(4)));
      rate += std::abs(tau * u) + h * std::abs(tau);
    }
    EXPECT_NEAR(m.value(row, total), rate, 1e-6 * rate) << row;
    if (row > 0)
      energy += 0.5 * (rate + m.value(row - 1, total)) * (t.time_s()[row] - t.time_s()[row - 1]);
  }
  // The goal (smoothed, Simpson quadrature) and the trapezoid of the exact rate agree to within the
  // coarse mesh's quadrature and smoothing differences.
  EXPECT_NEAR(s["metabolic_energy_J"].get<double>(), energy, 0.05 * energy);
}

TEST(LeverCommand, ReplayInTheForwardSimulatorTracksTheSolution) {
  const CoarseLever& c = coarseLever();
  ASSERT_EQ(c.run.exit_code, 0) << c.run.output;
  const nlohmann::json v = readJson(c.dir / "verification.json");
  std::cout << "[measure] coarse lever replay: rms " << v["rms_joint_error_deg"] << " deg, max "
            << v["max_joint_error_deg"] << " deg, point " << v["max_point_error_cm"] << " cm\n";
  EXPECT_EQ(v["end_reason"], "duration");
  EXPECT_LT(v["rms_joint_error_deg"].get<double>(), 1.0);
  EXPECT_LT(v["max_point_error_cm"].get<double>(), 1.0);
  EXPECT_EQ(v["rms_joint_error_deg_per_dof"].size(), 30u);

  const CommandRun closed = dhsim::test::runDhsim("verify --solution " + c.dir.string(), "2>&1");
  ASSERT_EQ(closed.exit_code, 0) << closed.output;
  const nlohmann::json again = readJson(c.dir / "verification.json");
  EXPECT_EQ(again["mode"], "closed-loop");
  // The same replay rebuilt from the folder alone gives the same answer.
  EXPECT_NEAR(again["rms_joint_error_deg"].get<double>(), v["rms_joint_error_deg"].get<double>(),
              1e-6);
  EXPECT_LE(again["solution_max_handle_error_mm"].get<double>(), std::sqrt(3.0) * 0.1);

  const CommandRun open =
      dhsim::test::runDhsim("verify --open-loop --solution " + c.dir.string(), "2>&1");
  ASSERT_EQ(open.exit_code, 0) << open.output;
  const nlohmann::json o = readJson(c.dir / "verification_open_loop.json");
  std::cout << "[measure] coarse lever open-loop replay: within 5 deg for " << o["within_window_s"]
            << " s, max error " << o["max_joint_error_deg"] << " deg\n";
  EXPECT_EQ(o["mode"], "open-loop");
  // The window against the replay's own errors: a replay that left the window has an error beyond
  // it (its last report) and stopped before the end; one that stayed has none and ran to the end.
  const double window_deg = o["window_deg"].get<double>();
  const double within_s = o["within_window_s"].get<double>();
  const double duration_s = o["duration_s"].get<double>();
  if (o["end_reason"] == "left the window") {
    EXPECT_GT(o["max_joint_error_deg"].get<double>(), window_deg);
    EXPECT_LT(within_s, duration_s);
  } else {
    EXPECT_EQ(o["end_reason"], "duration");
    EXPECT_LE(o["max_joint_error_deg"].get<double>(), window_deg);
    EXPECT_NEAR(within_s, duration_s, 1e-9);
  }
  EXPECT_GE(within_s, 0.0);
  // Without feedback the replay drifts at least as far as with it.
  EXPECT_GE(o["max_joint_error_deg"].get<double>(), again["max_joint_error_deg"].get<double>());
}

TEST(LeverCommand, HandleOutOfReachFailsNamingThePoint) {
  const auto dir = freshDir("unreachable");
  const std::string scenario =
      scenarioWith(dir, "start: [0.10, -0.30, 0.60]", "start: [3.10, -0.30, 0.60]");
  const CommandRun run = dhsim::test::runDhsim("lever --quiet --intervals 6 --scenario " +
                                               scenario + " --out " + (dir / "out").string());
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("grip_r"), std::string::npos) << run.output;
  ASSERT_TRUE(std::filesystem::exists(dir / "out" / "summary.json"));
  const nlohmann::json s = readJson(dir / "out" / "summary.json");
  EXPECT_NE(s["status"], "solved");
  EXPECT_NE(s["message"].get<std::string>().find("grip_r"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "solution.sto"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "verification.json"));
  // Nothing to verify in it.
  const CommandRun verify = dhsim::test::runDhsim("verify --solution " + (dir / "out").string());
  EXPECT_EQ(verify.exit_code, 2) << verify.output;
  EXPECT_NE(verify.output.find("no solved motion"), std::string::npos) << verify.output;
}

/// Ipopt stopped by its iteration limit or by the wall-clock limit: the folder says the run
/// failed, why, and holds no motion; the command exits 1.
TEST(LeverCommand, AnIterationOrTimeLimitIsASealedFailure) {
  const auto dir = freshDir("limits");
  struct Case {
    std::string from, to, status;
  };
  for (const Case& c : {Case{"max_iterations: 3000", "max_iterations: 3", "Maximum_Iterations"},
                        Case{"max_iterations: 3000", "max_iterations: 3000\n  max_wall_s: 0.2",
                             "Maximum_WallTime_Exceeded"}}) {
    const auto out = dir / ("out_" + c.status);
    const CommandRun run =
        dhsim::test::runDhsim("lever --quiet --intervals 6 --scenario " +
                              scenarioWith(dir, c.from, c.to) + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 1) << c.to << run.output;
    const nlohmann::json s = readJson(out / "summary.json");
    EXPECT_EQ(s["status"], "not_solved") << c.to;
    EXPECT_FALSE(s.contains("binding_constraint")) << "a limit is no verdict on the task";
    EXPECT_NE(s["message"].get<std::string>().find(c.status), std::string::npos) << s.dump(2);
    EXPECT_NE(s["ipopt_status"].get<std::string>().find(c.status), std::string::npos);
    for (const char* motion : {"solution.sto", "metabolic.sto", "motion.glb", "verification.json"})
      EXPECT_FALSE(std::filesystem::exists(out / motion)) << motion;
  }
}

TEST(LeverCommand, BadInputExitsTwoWithAMessageAndNoFiles) {
  const auto dir = freshDir("bad");
  struct Case {
    std::string args, message;
  };
  const std::string out = " --out " + (dir / "out").string();
  const std::vector<Case> cases = {
      {"lever --percentile 40" + out, "--percentile 40: expected 5, 50 or 95"},
      {"lever", "--out"},
      {"lever --intervals 0" + out, "--intervals: 0 is outside [1, 500]"},
      {"lever --scenario " + (dir / "missing.yaml").string() + out, "cannot open"},
      {"lever --scenario " + scenarioWith(dir, "  tolerance: 0\n", "  tolerance: -0.005\n") + out,
       "handle.tolerance"},
      {"lever --scenario " + scenarioWith(dir, "resistance: 5", "resistence: 5") + out,
       "handle.resistence: unknown field"},
      {"lever --scenario " + scenarioWith(dir, "intervals: 20", "intervals: many") + out,
       "motion.intervals"},
      {"lever --scenario " + scenarioWith(dir, "point: grip_r", "point: grip_x") + out, "grip_x"},
      {"lever --scenario " + scenarioWith(dir, "time_law: minimum-jerk", "time_law: cubic") + out,
       "motion.time_law"},
      {"lever --scenario " + scenarioWith(dir, "percentile: 50}", "percentile: 40}") + out,
       "avatar.percentile"},
      {"lever --scenario " + scenarioWith(dir, "hessian: exact", "hessian: newton") + out,
       "solver.hessian: = 'newton': expected exact or limited-memory"},
      {"verify --solution " + (dir / "nowhere").string(), "not a folder"},
      {"verify", "--solution"},
  };
  for (const Case& c : cases) {
    const CommandRun run = dhsim::test::runDhsim(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json")) << c.args;
  }
}

}  // namespace
