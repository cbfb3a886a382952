// `dhsim gait` as a user runs it, on the reduced sagittal model (pelvis and legs in the sagittal
// plane) and a coarse mesh: a periodic gait emerges whose ground reactions carry the body's weight
// over the stride, at the asked speed; the left/right mirror of the DOFs is the mirror image of the
// body; a solve cut short and bad input are refused as they should be.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "engine/simulation/trajectory_io.h"
#include "models/avatar_description.h"
#include "models/avatar_scaling.h"
#include "studies/common/content_hash.h"
#include "studies/common/motion_measures.h"
#include "studies/gait/gait_problem.h"
#include "tests/studies/study_test_support.h"

namespace {

using dhsim::test::freshDir;

using dhsim::test::CommandRun;

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream is(path);
  return nlohmann::json::parse(is);
}

/// The sagittal walk at 1.34 m/s, 15 intervals over half a stride (872 iterations),
/// with the `solver` section given (one collocation thread: ctest runs two tests at once).
std::string sagittalScenario(const std::filesystem::path& dir,
                             const std::string& solver = "{threads: 1}") {
  const std::string path = (dir / "sagittal.yaml").string();
  std::ofstream(path) << "name: sagittal-walk\nspeed: 1.34\nmodel: sagittal\n"
                         "mesh: {intervals: 15, half_stride: true}\n"
                      << "solver: " << solver << "\n";
  return path;
}

std::shared_ptr<const dhsim::models::AvatarModel> model50() {
  return std::make_shared<const dhsim::models::AvatarModel>(dhsim::models::scaleAvatar(
      dhsim::models::loadAvatarDescription(dhsim::models::builtinAvatarPath(false)),
      dhsim::models::presetBody(dhsim::models::Sex::Male, 50)));
}

/// Simpson's rule over equally spaced rows (an even number of intervals).
double simpson(const dhsim::engine::Trajectory& t, int column) {
  const int n = t.numRows() - 1;
  EXPECT_EQ(n % 2, 0);
  const double h = t.duration_s() / n;
  double sum = t.value(0, column) + t.value(n, column);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * t.value(i, column);
  return sum * h / 3.0;
}

TEST(GaitMirror, MirroredPostureIsTheBodysMirrorImage) {
  // For postures within the joint limits, the mirrored DOFs put every right-side point where the
  // left-side point was, reflected in the sagittal plane (y -> -y), and midline points on their
  // own reflection: the signs of mirrorOf are those of the model's DH frames.
  const auto model = model50();
  const dhsim::models::AvatarModel& m = *model;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = m.neutralPosture();
    for (int k = 0; k < m.numDofs(); ++k) {
      const auto& f = m.dof(k);
      if (std::isinf(f.lower) || std::isinf(f.upper)) {
        q[k] += 0.4 * (unit(rng) - 0.5);
        continue;
      }
      q[k] = f.lower + (0.1 + 0.8 * unit(rng)) * (f.upper - f.lower);
    }
    Eigen::VectorXd mirrored = q;
    for (int k = 0; k < m.numDofs(); ++k) {
      const std::string name = m.frames()[m.dofFrame(k)].name;
      const dhsim::studies::MirroredDof md = dhsim::studies::mirrorOf(name);
      mirrored[m.dofIndex(md.dof)] = md.sign * q[k];
    }
    for (const dhsim::models::Point& p : m.points()) {
      std::string twin = p.name;
      if (twin.size() > 2 && twin.substr(twin.size() - 2) == "_r")
        twin.replace(twin.size() - 2, 2, "_l");
      else if (twin.size() > 2 && twin.substr(twin.size() - 2) == "_l")
        twin.replace(twin.size() - 2, 2, "_r");
      const dhsim::models::Point& t = m.points()[m.findPoint(twin)];
      const Eigen::Vector3d here = m.framePose(mirrored, p.frame) * p.position_m;
      Eigen::Vector3d there = m.framePose(q, t.frame) * t.position_m;
      there.y() = -there.y();
      EXPECT_LT((here - there).norm(), 1e-9) << p.name << " trial " << trial;
    }
  }
}

TEST(GaitGuess, ArmsHeldFirstHoldsEveryArmDofAndCarriesTheRestOver) {
  dhsim::studies::GaitScenario sc;
  sc.held_dofs = {"neck_lower_flexion", "wrist_flexion_r"};
  const dhsim::studies::GaitScenario simpler = dhsim::studies::simplerGaitScenario(sc);
  EXPECT_EQ(simpler.guess, "compass");
  EXPECT_EQ(simpler.model, "full");
  for (const char* side : {"_r", "_l"}) {
    for (const char* joint : {"clavicle_elevation", "clavicle_protraction", "shoulder_flexion",
                              "shoulder_abduction", "shoulder_rotation", "elbow_flexion",
                              "elbow_pronation", "wrist_flexion", "wrist_deviation"}) {
      const std::string dof = std::string(joint) + side;
      EXPECT_EQ(std::count(simpler.held_dofs.begin(), simpler.held_dofs.end(), dof), 1) << dof;
    }
  }
  EXPECT_EQ(std::count(simpler.held_dofs.begin(), simpler.held_dofs.end(), "neck_lower_flexion"),
            1);
  EXPECT_EQ(std::count(simpler.held_dofs.begin(), simpler.held_dofs.end(), "hip_flexion_r"), 0);
  sc.guess = "sagittal";
  EXPECT_EQ(dhsim::studies::simplerGaitScenario(sc).model, "sagittal");

  // The guess (0.55 s, 5 rows) takes the solution's columns at the same fraction of the
  // solution's 1.1 s; the column the solution lacks (a held arm DOF) stays as guessed.
  dhsim::engine::Trajectory guess({"q/hip_flexion_r", "q/shoulder_flexion_r"});
  for (int r = 0; r < 5; ++r) guess.append(0.1375 * r, Eigen::Vector2d(0.0, 0.3 + r));
  dhsim::engine::Trajectory solution({"q/pelvis_tx", "q/hip_flexion_r"});
  solution.append(0.0, Eigen::Vector2d(0.0, 0.4));
  solution.append(1.1, Eigen::Vector2d(1.5, -0.4));
  const dhsim::engine::Trajectory carried = dhsim::studies::carriedOverGuess(guess, solution);
  ASSERT_EQ(carried.numRows(), 5);
  EXPECT_EQ(carried.columns(), guess.columns());
  for (int r = 0; r < 5; ++r) {
    EXPECT_NEAR(carried.time_s()[r], 0.275 * r, 1e-12);
    EXPECT_NEAR(carried.value(r, 0), 0.4 - 0.2 * r, 1e-12);
    EXPECT_EQ(carried.value(r, 1), 0.3 + r);
  }
}

TEST(GaitGuess, TheSolveFromASimplerSolutionStartsAtItWithASmallBarrier) {
  dhsim::engine::CollocationOptions options;
  options.ipopt.extra = {{"mu_strategy", "adaptive"}, {"bound_push", "0.01"}};
  const dhsim::engine::CollocationOptions warm = dhsim::studies::warmStartOptions(options);
  EXPECT_EQ(warm.ipopt.extra.at("mu_strategy"), "adaptive");
  EXPECT_EQ(warm.ipopt.extra.at("bound_push"), "0.01");  // the scenario's own value stays
  EXPECT_EQ(warm.ipopt.extra.at("mu_init"), "1e-4");
  EXPECT_EQ(warm.ipopt.extra.at("bound_mult_init_method"), "mu-based");
  EXPECT_EQ(warm.ipopt.extra.at("bound_frac"), "1e-6");
  EXPECT_EQ(options.ipopt.extra.size(), 2u);
}

TEST(GaitCommand, SagittalWalkIsPeriodicCarriesTheWeightAndAlternatesTheFeet) {
  const auto dir = freshDir("sagittal");
  const auto out = dir / "out";
  const CommandRun run =
      dhsim::test::runDhsim("gait --scenario " + sagittalScenario(dir) + " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("gait: iteration"), std::string::npos) << "no progress lines";
  for (const char* file :
       {"solution.sto", "grf.sto", "metabolic.sto", "motion.glb", "verification.json",
        "summary.json", "scenario.yaml", "joint_angles.png", "joint_moments.png",
        "joint_powers.png", "ground_reactions.png", "stick_figures.png"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  const nlohmann::json s = readJson(out / "summary.json");
  EXPECT_EQ(s["status"], "solved");
  EXPECT_EQ(s["free_dofs"], 9);
  EXPECT_TRUE(readJson(out / "timing.json").contains("solve_time_s"));
  for (const char* key : {"ipopt_status",
                          "iterations",
                          "speed_m_s",
                          "load_kg",
                          "grade_pct",
                          "terrain",
                          "stride_time_s",
                          "cadence_steps_min",
                          "stride_length_m",
                          "step_width_m",
                          "stance_pct",
                          "double_support_pct",
                          "peak_vgrf_bw",
                          "peak_ap_grf_bw",
                          "metabolic_rate_W_kg",
                          "pandolf_rate_W_kg",
                          "cost_of_transport_J_kg_m",
                          "mechanical_power_W",
                          "peak_joint_torque_Nm",
                          "trunk_lean_deg",
                          "max_residual",
                          "verification"})
    EXPECT_TRUE(s.contains(key)) << key;
  for (const char* key :
       {"strides_completed", "rms_joint_error_deg", "max_foot_slip_cm", "grf_rms_difference_bw"})
    EXPECT_TRUE(s["verification"].contains(key)) << key;

  const auto model = model50();
  const auto angular = dhsim::engine::angularColumns(*model);
  const dhsim::engine::Trajectory stride =
      dhsim::engine::readSto((out / "solution.sto").string(), angular);
  const dhsim::engine::Trajectory grf = dhsim::engine::readSto((out / "grf.sto").string(), angular);
  const double T = stride.duration_s();
  EXPECT_GE(T, 0.7 - 1e-9);
  EXPECT_LE(T, 1.6 + 1e-9);

  // Periodic over the whole stride (the half stride's mirror periodicity, applied twice), the
  // pelvis advancing at 1.34 m/s on average; constraint tolerance 1e-4 (rad, m; rad/s, m/s).
  const int last = stride.numRows() - 1;
  for (const std::string& c : stride.columns()) {
    if (c.rfind("q/", 0) != 0 && c.rfind("u/", 0) != 0) continue;
    const int col = stride.findColumn(c);
    const double change = stride.value(last, col) - stride.value(0, col);
    if (c == "q/pelvis_tx") {
      EXPECT_NEAR(change / T, 1.34, 1e-4 / T) << c;
    } else {
      EXPECT_NEAR(change, 0.0, 2e-4) << c;
    }
  }

  // Over a periodic stride the body's momentum returns to its start: the ground-normal impulse
  // of both feet equals the weight times the stride time (Simpson's rule on the collocation
  // points, the transcription's own quadrature).
  const double weight = s["body_mass_kg"].get<double>() * 9.80665;
  const double impulse = simpson(grf, grf.findColumn("foot_r/force_z_N")) +
                         simpson(grf, grf.findColumn("foot_l/force_z_N"));
  EXPECT_NEAR(impulse / (weight * T), 1.0, 0.005);
  EXPECT_NEAR(s["impulse_error_pct"].get<double>(), 100.0 * (impulse / (weight * T) - 1.0), 1e-3);

  // The feet alternate: each has a stance (carrying weight) and a swing (off the ground), and at
  // some time one carries the body alone.
  for (const char* foot : {"foot_r", "foot_l"}) {
    const int c = grf.findColumn(std::string(foot) + "/force_z_N");
    double high = 0.0, low = INFINITY;
    for (int i = 0; i < grf.numRows(); ++i) {
      high = std::max(high, grf.value(i, c));
      low = std::min(low, grf.value(i, c));
    }
    EXPECT_GT(high, 0.8 * weight) << foot;
    EXPECT_LT(low, 1.0) << foot;
  }
  // The held DOFs stay at the standing posture in the whole-body motion (motion.glb's source):
  // the problem's free DOFs are the sagittal nine and nothing else moves.
  const dhsim::studies::GaitSetup setup =
      dhsim::studies::buildGait(dhsim::studies::loadGaitScenario(sagittalScenario(dir)));
  ASSERT_EQ(setup.problem.free_dofs.size(), 9u);
  const dhsim::engine::Trajectory body = dhsim::studies::fullPostures(setup, stride);
  for (int k = 0; k < model->numDofs(); ++k) {
    const std::string name = model->frames()[model->dofFrame(k)].name;
    if (stride.findColumn("q/" + name) >= 0) continue;
    for (int i = 0; i < body.numRows(); ++i)
      ASSERT_EQ(body.value(i, body.findColumn("q/" + name)), setup.standing_posture[k]) << name;
  }

  // Right foot stance a bit over half the stride, as in walking (not running: double support).
  EXPECT_GT(s["stance_pct"].get<double>(), 50.0);
  EXPECT_LT(s["stance_pct"].get<double>(), 75.0);
  EXPECT_GT(s["double_support_pct"].get<double>(), 0.0);
}

// The same inputs give the same result, byte for byte, in fresh processes: with and without
// progress lines and the report, with one collocation thread or two, and with the heap laid out
// differently (glibc's top padding moves every later allocation; its perturbation fills them).
TEST(GaitCommand, SameInputsGiveTheSameBytes) {
  const auto dir = freshDir("same_bytes");
  std::filesystem::create_directories(dir / "one");
  std::filesystem::create_directories(dir / "two");
  const std::string one = sagittalScenario(dir / "one", "{threads: 1}");
  const std::string two = sagittalScenario(dir / "two", "{threads: 2}");
  struct Run {
    std::string scenario, flags, environment;
  };
  const Run runs[] = {{one, "--quiet", "MALLOC_TOP_PAD_=0"},
                      {two, "--no-report", "MALLOC_TOP_PAD_=1048576 MALLOC_PERTURB_=85"},
                      {one, "", "MALLOC_TOP_PAD_=3000000"}};
  std::vector<std::filesystem::path> outs;
  for (const Run& r : runs) {
    outs.push_back(dir / ("out" + std::to_string(outs.size())));
    const CommandRun run = dhsim::test::runDhsim(
        "gait " + r.flags + " --scenario " + r.scenario + " --out " + outs.back().string(), "2>&1",
        r.environment);
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  for (const char* file : {"solution.sto", "grf.sto", "metabolic.sto", "summary.json"}) {
    const std::string first = dhsim::studies::fileBytes((outs[0] / file).string());
    ASSERT_FALSE(first.empty()) << file;
    for (size_t k = 1; k < outs.size(); ++k)
      EXPECT_TRUE(dhsim::studies::fileBytes((outs[k] / file).string()) == first)
          << file << " of run " << k;
  }
}

TEST(GaitCommand, ASolveCutShortIsASealedFailureNamingTheWorstConstraint) {
  const auto dir = freshDir("cut");
  const auto out = dir / "out";
  const CommandRun run = dhsim::test::runDhsim(
      "gait --quiet --scenario " + sagittalScenario(dir, "{threads: 1, max_iterations: 3}") +
      " --out " + out.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const nlohmann::json s = readJson(out / "summary.json");
  EXPECT_EQ(s["status"], "not_solved");
  EXPECT_NE(s["message"].get<std::string>().find("largest constraint violation"),
            std::string::npos);
  EXPECT_EQ(s["ipopt_status"], "Maximum_Iterations_Exceeded");
  EXPECT_GT(s["constraint_violation"].get<double>(), 0.0);
  EXPECT_GT(s["optimality_error"].get<double>(), 1e-4);  // not converged: above the tolerance
  for (const char* file : {"solution.sto", "grf.sto", "motion.glb", "verification.json"})
    EXPECT_FALSE(std::filesystem::exists(out / file)) << file;
}

TEST(GaitCommand, BadInputExitsTwoNamingTheValueAndWritesNothing) {
  const auto dir = freshDir("bad");
  const std::string scenario = sagittalScenario(dir);
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"--speed 0", "--speed"},
      {"--speed -1", "--speed"},
      {"--speed 7", "--speed"},
      {"--load -5", "--load"},
      {"--load 150", "--load"},
      {"--grade 50", "--grade"},
      {"--terrain ice", "unknown terrain 'ice'"},
      {"--percentile 40", "--percentile 40"},
  };
  for (const Case& c : cases) {
    const auto out = dir / "out";
    const CommandRun run = dhsim::test::runDhsim("gait --scenario " + scenario + " " + c.args +
                                                 " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << c.args << ": " << run.output;
    EXPECT_NE(run.output.find(c.expected), std::string::npos) << c.args << ": " << run.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
  struct FileCase {
    std::string yaml, expected;
  };
  const std::vector<FileCase> file_cases = {
      {"load: {mass: 20, placement: head}\n", "load.placement: 'head'"},
      {"terrain: mud\n", "unknown terrain 'mud'"},
      {"grade: -60\n", "grade"},
      {"held: [hip_flexion_r]\n", "hip_flexion_l"},
      {"held: [elbow_bend]\n", "unknown DOF 'elbow_bend'"},
      {"stride: {min_duration: 1.2, max_duration: 1.0}\n", "stride.min_duration"},
      {"speed: fast\n", "speed"},
  };
  for (const FileCase& c : file_cases) {
    const auto out = dir / "out";
    const std::string path = (dir / "bad.yaml").string();
    std::ofstream(path) << "name: bad\nmodel: sagittal\n" << c.yaml;
    const CommandRun run =
        dhsim::test::runDhsim("gait --scenario " + path + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << c.yaml << run.output;
    EXPECT_NE(run.output.find(c.expected), std::string::npos) << c.yaml << run.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.yaml;
  }
}

}  // namespace
