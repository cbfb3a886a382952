#include "studies/fitness_test/fitness_test_scenario.h"

#include <filesystem>

#include "physiology/scenario_reader.h"
#include "studies/common/scenario_fields.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

const models::FieldRanges& fitnessTestScenarioRanges() {
  static const models::FieldRanges ranges(
      "fitness-test scenario (dhsim fitness-test --scenario; environment as in the physiology "
      "scenario)",
      {
          {"person.percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"person.stature_m", "m", 1.0, 2.3, "stature (with mass_kg)"},
          {"person.mass_kg", "kg", 20.0, 250.0, "body mass (with stature_m)"},
          {"person.age_years", "years", 17.0, 100.0, "age on the test day (the tables' ages)"},
          {"person.vo2max_ml_kg_min", "ml/(kg min)", 15.0, 95.0, "maximal oxygen uptake"},
          {"person.strength_scale", "1", 0.2, 3.0, "x the built-in dynamic strength"},
          {"run.core_temp_limit_C", "C", 37.5, 41.0,
           "core temperature the 2-mile run slows down to stay within"},
          {"run.replay_strides", "1", 0, 10, "strides of the run's replay (0: none)"},
      });
  return ranges;
}

FitnessTestScenario loadFitnessTestScenario(const std::string& path) {
  const ScenarioReader r(path, &fitnessTestScenarioRanges());
  const YAML::Node root = loadScenarioYaml(path, "none");
  r.checkKeys(root, "", {"name", "person", "version", "standard", "events", "environment", "run"});
  FitnessTestScenario sc;
  sc.source = path;
  sc.name =
      root["name"] ? r.text(root["name"], "name") : std::filesystem::path(path).stem().string();

  const ScenarioFields person(r, mapOrEmpty(root, "person"), "person",
                              {"sex", "percentile", "stature_m", "mass_kg", "age_years",
                               "vo2max_ml_kg_min", "strength_scale"});
  models::Sex sex = models::Sex::Male;
  if (YAML::Node n = person.get("sex")) {
    const std::string s = r.text(n, "person.sex");
    if (s != "male" && s != "female") r.fail("person.sex", "= " + s + ": expected male or female");
    sex = s == "male" ? models::Sex::Male : models::Sex::Female;
  }
  const bool sized = person.get("stature_m") || person.get("mass_kg");
  if (YAML::Node n = person.get("percentile")) {
    const int p = r.integer(n, "person.percentile");
    if (p != 5 && p != 50 && p != 95)
      r.fail("person.percentile", "= " + std::to_string(p) + ": expected 5, 50 or 95");
    if (sized)
      r.fail("person.percentile", "give either percentile or stature_m and mass_kg, not both");
    sc.person.body = models::presetBody(sex, p);
  } else if (sized) {
    if (!person.get("stature_m") || !person.get("mass_kg"))
      r.fail("person", "stature_m and mass_kg go together");
    sc.person.body = models::BodyDimensions{sex, 0.0, 0.0};
    person.positive("stature_m", sc.person.body.stature_m);
    person.positive("mass_kg", sc.person.body.mass_kg);
  } else {
    sc.person.body = models::presetBody(sex, 50);
  }
  person.positive("age_years", sc.person.age_years);
  if (YAML::Node n = person.get("vo2max_ml_kg_min"))
    sc.person.vo2max_ml_kg_min = r.positive(n, "person.vo2max_ml_kg_min");
  person.positive("strength_scale", sc.person.strength_scale);

  if (YAML::Node n = root["version"]) sc.version = r.text(n, "version");
  if (YAML::Node n = root["standard"]) sc.standard = r.text(n, "standard");
  if (YAML::Node n = root["events"]) {
    if (!n.IsSequence()) r.fail("events", "expected a list of event names");
    std::vector<std::string> events;
    for (size_t i = 0; i < n.size(); ++i)
      events.push_back(r.text(n[i], ScenarioReader::index("events", i)));
    if (events.empty()) r.fail("events", "is empty");
    sc.events = events;
  }
  try {
    if (YAML::Node env = root["environment"]) {
      for (const char* key : {"grade_pct", "terrain_factor", "carried_load_kg"}) {
        if (env.IsMap() && env[key])
          r.fail(std::string("environment.") + key,
                 "is set by the events themselves (level, hard ground, no load)");
      }
      sc.environment = physiology::parseEnvironment(env, path, "environment", sc.environment);
    }
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(e.what());
  }
  const ScenarioFields run(
      r, mapOrEmpty(root, "run"), "run",
      {"core_temp_limit_C", "fatigue_limits_pace", "check_fatigue", "replay_strides"});
  run.positive("core_temp_limit_C", sc.core_temp_limit_C);
  run.flag("fatigue_limits_pace", sc.fatigue_limits_pace);
  run.flag("check_fatigue", sc.check_fatigue);
  if (YAML::Node n = run.get("replay_strides"))
    sc.replay_strides = r.integer(n, "run.replay_strides");
  return sc;
}

}  // namespace dhsim::studies
