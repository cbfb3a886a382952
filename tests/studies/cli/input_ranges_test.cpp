// Every number dhsim reads has a documented range, checked as it is read: the tables themselves,
// their Markdown (docs/input-ranges.md), and each loader against every one of its numbers set
// far outside any physical value.

#include "studies/cli/input_ranges.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "models/avatar_description.h"
#include "physiology/scenario_reader.h"
#include "studies/ergonomics/ergonomics_scenario.h"
#include "studies/lever/lever_scenario.h"
#include "studies/simulate/simulation_scenario.h"
#include "tests/studies/study_test_support.h"

namespace {

using dhsim::test::freshDir;

namespace fs = std::filesystem;
using dhsim::models::FieldRange;
using dhsim::models::FieldRanges;


std::string readText(const fs::path& file) {
  std::ifstream is(file);
  std::ostringstream os;
  os << is.rdbuf();
  return os.str();
}

TEST(FieldRanges, PatternsIndicesKeysAndListElements) {
  const FieldRanges t("test", {{"equipment[].mass", "kg", 0.01, 200.0, "mass"},
                               {"initial.posture.*", "deg", -1000.0, 1000.0, "angle"},
                               {"loads[].time", "s", 0.0, 10.0, "time"},
                               {"rows[].lower (revolute)", "deg", -360.0, 360.0, "limit", true}});
  EXPECT_EQ(dhsim::models::fieldPattern("branches[0] (leg_r).rows[12] (knee).lower"),
            "branches[].rows[].lower");
  EXPECT_EQ(&t.of("equipment[3].mass"), &t.ranges()[0]);
  EXPECT_EQ(&t.of("initial.posture.knee_flexion_r"), &t.ranges()[1]);
  EXPECT_EQ(&t.of("loads[1].time[4]"), &t.ranges()[2]);  // an element has its list's range
  EXPECT_EQ(&t.of("rows[].lower (revolute)"), &t.ranges()[3]);
  EXPECT_THROW(t.of("equipment[0].size"), std::logic_error);
  EXPECT_THROW(t.of("initial.speeds.knee"), std::logic_error);
  EXPECT_EQ(t.violation("equipment[0].mass", 30.0), "");
  EXPECT_EQ(t.violation("equipment[0].mass", 0.01), "");  // both ends included
  EXPECT_EQ(t.violation("equipment[0].mass", 201.0), "= 201: must lie in [0.01, 200] kg (mass)");
  EXPECT_NE(t.violation("equipment[0].mass", std::nan("")), "");
  EXPECT_NE(t.violation("equipment[0].mass", INFINITY), "");
  EXPECT_EQ(t.violation("rows[].lower (revolute)", -INFINITY), "");
  EXPECT_THROW(FieldRanges("bad", {{"a", "s", 2.0, 1.0, "inverted"}}), std::logic_error);
  EXPECT_THROW(FieldRanges("bad", {{"a", "s", 0.0, 1.0, ""}, {"a", "s", 0.0, 1.0, ""}}),
               std::logic_error);
}

TEST(FieldRanges, EveryRangeIsFiniteAndDescribed) {
  int fields = 0;
  for (const FieldRanges* table : dhsim::studies::allInputRanges()) {
    for (const FieldRange& r : table->ranges()) {
      ++fields;
      EXPECT_TRUE(std::isfinite(r.min) && std::isfinite(r.max)) << r.field;
      EXPECT_FALSE(r.unit.empty()) << r.field;
      EXPECT_FALSE(r.meaning.empty()) << r.field;
    }
  }
  std::cout << "[measure] " << fields << " numeric fields and flags with documented ranges\n";
  EXPECT_GT(fields, 100);
}

TEST(FieldRanges, TheMarkdownInTheRepositoryIsTheGeneratedOne) {
  const std::string file = readText(fs::path(DHSIM_SOURCE_DIR) / "docs" / "input-ranges.md");
  EXPECT_EQ(file, dhsim::studies::inputRangesMarkdown())
      << "regenerate with: build/bin/dhsim ranges --markdown > docs/input-ranges.md";
  const dhsim::test::CommandRun run = dhsim::test::runDhsim("ranges --markdown", "2>/dev/null");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.output, dhsim::studies::inputRangesMarkdown());
}

/// Sets every numeric scalar of a valid document, one at a time, to +-1e300 and loads the result
/// with `load` (which must throw `Error`, never accept it or fail another way); the message must
/// name the field's key. Returns the number of bad inputs tried.
template <class Error>
int expectEveryNumberBounded(const std::string& yaml, const fs::path& file,
                             const std::function<void(const std::string&)>& load) {
  YAML::Node root = YAML::Load(yaml);
  {
    std::ofstream(file) << yaml;
    load(file.string());  // the document itself is valid
  }
  int tried = 0;
  std::function<void(YAML::Node, const std::string&)> visit = [&](YAML::Node node,
                                                                  const std::string& key) {
    if (node.IsMap()) {
      for (auto item : node) visit(item.second, item.first.as<std::string>());
    } else if (node.IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i) visit(node[i], key);
    } else if (node.IsScalar()) {
      double value = 0.0;
      if (!YAML::convert<double>::decode(node, value)) return;
      const std::string original = node.Scalar();
      for (const char* bad : {"1e300", "-1e300"}) {
        node = bad;
        YAML::Emitter emitter;
        emitter << root;
        std::ofstream(file) << emitter.c_str();
        ++tried;
        try {
          load(file.string());
          ADD_FAILURE() << key << " = " << bad << " was accepted in " << file;
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find(key), std::string::npos)
              << key << " = " << bad << ": " << e.what();
        } catch (const std::exception& e) {
          ADD_FAILURE() << key << " = " << bad << " failed in the wrong way: " << e.what();
        }
      }
      node = original;
    }
  };
  visit(root, "");
  return tried;
}

TEST(InputRanges, EveryNumberOfTheBuiltInAvatarIsBounded) {
  const fs::path dir = freshDir("avatar");
  const std::string yaml = readText(dhsim::models::builtinAvatarPath(false));
  const int tried = expectEveryNumberBounded<dhsim::models::AvatarFileError>(
      yaml, dir / "santos55.yaml",
      [](const std::string& f) { dhsim::models::loadAvatarDescription(f); });
  std::cout << "[measure] avatar file: " << tried << " bad numbers refused\n";
  EXPECT_GT(tried, 500);
}

const char* const kFullSimulationScenario = R"(
name: everything
avatar: {sex: female, stature: 1.65, mass: 60}
equipment:
  - {name: pack, segment: thorax_upper, mass: 20, point: suprasternale, offset: [-0.2, 0, -0.15],
     size: [0.3, 0.35, 0.5]}
loads:
  - {point: grip_r, force: [0, 0, -50], moment: [0, 0, 1]}
  - {point: hip_point, time: [0, 1], force: [[0, 0, 0], [-80, 0, 0]], moment: [[0, 0, 0], [0, 0, 0]]}
contact: {feet: true, sphere_radius: 0.03, stiffness: 1e6, dissipation: 2, static_friction: 0.8,
          dynamic_friction: 0.7, viscous_friction: 0.5, transition_velocity: 0.2}
passive: {enabled: true, stop_frequency: 8, stop_width: 0.05, damping_frequency: 2,
          damping_ratio: 0.5}
initial: {height_offset: 0.02, posture: {knee_flexion_r: 10}, speeds: {pelvis_tx: 1.0}}
controller: {type: posture_hold, frequency: 2, damping_ratio: 1, support_gain: 1}
simulation: {duration: 5, integrator: rkm, accuracy: 1e-3, fixed_step: 1e-3, max_step: 0.01,
             report_interval: 0.01, fall_height: 0.5, saturation_limit: 1}
)";

TEST(InputRanges, EveryNumberOfASimulationScenarioIsBounded) {
  const fs::path dir = freshDir("simulate");
  int tried = expectEveryNumberBounded<dhsim::studies::ScenarioError>(
      kFullSimulationScenario, dir / "full.yaml",
      [](const std::string& f) { dhsim::studies::loadScenario(f); });
  for (const char* builtin : {"stand", "drop"}) {
    tried += expectEveryNumberBounded<dhsim::studies::ScenarioError>(
        readText(dhsim::studies::builtinScenarioPath(builtin)), dir / "builtin.yaml",
        [](const std::string& f) { dhsim::studies::loadScenario(f); });
  }
  std::cout << "[measure] simulation scenario: " << tried << " bad numbers refused\n";
  EXPECT_GT(tried, 60);
}

TEST(InputRanges, EveryNumberOfTheErgonomicsAndLeverScenariosIsBounded) {
  const fs::path dir = freshDir("ergonomics");
  int ergonomics = 0;
  for (const char* builtin : {"cab", "cab-reach", "lever-grasp"}) {
    ergonomics += expectEveryNumberBounded<dhsim::studies::ScenarioError>(
        readText(dhsim::studies::builtinScenarioPath(builtin)), dir / "builtin.yaml",
        [](const std::string& f) { dhsim::studies::loadErgonomicsScenario(f); });
  }
  const int lever = expectEveryNumberBounded<dhsim::studies::ScenarioError>(
      readText(dhsim::studies::builtinScenarioPath("lever")), dir / "lever.yaml",
      [](const std::string& f) { dhsim::studies::loadLeverScenario(f); });
  std::cout << "[measure] ergonomics scenarios: " << ergonomics << ", lever scenario: " << lever
            << " bad numbers refused\n";
  EXPECT_GT(ergonomics, 30);
  EXPECT_GT(lever, 30);
}

const char* const kFullPhysiologyScenario = R"(
person: {sex: female, age_years: 30, mass_kg: 62, stature_m: 1.65, vo2max_ml_kg_min: 45,
         resting_hr_bpm: 60, max_hr_bpm: 190, start_water_deficit_L: 0.2, start_core_temp_C: 37,
         start_skin_temp_C: 33}
environment: {air_temp_C: 30, relative_humidity_pct: 40, wind_m_s: 1, mean_radiant_temp_C: 35,
              solar_load_W_m2: 200, altitude_m: 300, terrain_factor: 1.2, grade_pct: 2,
              clothing: {insulation_clo: 0.6, evaporative_resistance_m2kPa_W: 0.015},
              carried_load_kg: 20}
environment_changes:
  - {time_s: 600, environment: {air_temp_C: 25, clothing: {insulation_clo: 0.8}}}
demand:
  - {time_s: 0, kind: walking, speed_m_s: 1.3, external_work_W: 0,
     target_load: {knee: 0.1, shoulder: 0.05}}
  - {time_s: 900, kind: metabolic_rate, metabolic_rate_W: 300, ramp: true}
drink_every: {interval_s: 600, volume_L: 0.2}
ad_libitum: {interval_s: 900, tolerated_deficit_L: 1, max_volume_L: 0.5}
duration_s: 1800
)";

TEST(InputRanges, EveryNumberOfAPhysiologyScenarioIsBounded) {
  const fs::path dir = freshDir("physiology");
  const int tried = expectEveryNumberBounded<std::invalid_argument>(
      kFullPhysiologyScenario, dir / "full.yaml",
      [](const std::string& f) { dhsim::physiology::loadScenario(f); });
  std::cout << "[measure] physiology scenario: " << tried << " bad numbers refused\n";
  EXPECT_GT(tried, 60);
}

/// The inputs that once ran for minutes or exhausted memory: each is refused before any work,
/// naming the field, with no results folder.
TEST(InputRanges, InputsBeyondReasonAreRefusedBeforeAnyWork) {
  const fs::path dir = freshDir("beyond");
  struct Case {
    const char* command;
    const char* file;
    const char* yaml;
    const char* expect;
  };
  const Case cases[] = {
      {"physiology", "drink.yaml",
       "drink_every: {interval_s: 1e-3, volume_L: 0.1}\nduration_s: 36000\n",
       "drink_every.interval_s = 0.001: must lie in [60, 86400] s"},
      {"simulate", "report.yaml", "simulation: {duration: 5, report_interval: 1e-9}\n",
       "simulation.report_interval = 1e-09: must lie in"},
      {"simulate", "reports.yaml", "simulation: {duration: 80000, report_interval: 1e-3}\n",
       "reported states, more than 1e+06"},
      {"simulate", "knee.yaml", "initial: {posture: {knee_flexion_r: 1e6}}\n",
       "initial.posture.knee_flexion_r = 1e+06: must lie in"},
      {"simulate", "knee_limit.yaml", "initial: {posture: {knee_flexion_r: 400}}\n",
       "outside the joint's limits"},
      {"physiology", "long.yaml", "duration_s: 1e9\n", "duration_s = 1e+09: must lie in"},
      {"lever", "seat.yaml",
       "handle: {start: [0.1, -0.3, 0.6], end: [0.1, -0.3, 0.2]}\n"
       "seat: {posture: {knee_flexion_r: 170}}\n",
       "seat.posture.knee_flexion_r = 170 deg: outside the joint's limits"},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / c.file) << c.yaml;
    const auto out = dir / (std::string(c.file) + ".out");
    const dhsim::test::CommandRun run =
        dhsim::test::runDhsim(std::string(c.command) + " --quiet --scenario " +
                              (dir / c.file).string() + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << c.yaml << run.output;
    EXPECT_NE(run.output.find(c.expect), std::string::npos) << c.yaml << run.output;
    EXPECT_FALSE(fs::exists(out)) << c.yaml;
  }
  // Starting beyond a limit on purpose is allowed when the scenario says so.
  std::ofstream(dir / "on_purpose.yaml")
      << "initial: {posture: {knee_flexion_r: 170}, beyond_limits: true}\n"
         "simulation: {duration: 0.01}\n";
  const dhsim::test::CommandRun allowed =
      dhsim::test::runDhsim("simulate --quiet --scenario " + (dir / "on_purpose.yaml").string() +
                            " --out " + (dir / "on_purpose").string());
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
}

TEST(InputRanges, FlagsOutsideTheirRangeExitTwo) {
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {"lever --intervals 100000 --out /tmp/dhsim_never", "--intervals"},
           {"avatar --stature 3 --mass 80", "--stature"},
           {"endurance --joint knee --load 2", "--load"},
           {"endurance --joint knee --load 0.5 --rest 1e9,1", "WORK_S = 1e+09"},
           {"posture --target fingertip_r=1e300,0,1", "coordinate = 1e+300"},
       }) {
    const dhsim::test::CommandRun run = dhsim::test::runDhsim(args);
    EXPECT_EQ(run.exit_code, 2) << args << run.output;
    EXPECT_NE(run.output.find(expect), std::string::npos) << args << run.output;
  }
  EXPECT_FALSE(fs::exists("/tmp/dhsim_never"));
}

}  // namespace
