#include "physiology/scenario_reader.h"

#include <filesystem>
#include <stdexcept>

#include "models/yaml_reader.h"
#include "physiology/scenario_ranges.h"

namespace dhsim::physiology {

namespace {

using Reader = models::YamlReader<std::invalid_argument>;

/// Reads `key` of `node` into `value` when present, within the range of `range_field` (default:
/// the field itself).
void optionalNumber(const Reader& r, const YAML::Node& node, const std::string& field,
                    const char* key, double& value, const std::string& range_field = "") {
  if (YAML::Node v = r.child(node, field, key, false))
    value = r.number(v, Reader::join(field, key), false, range_field);
}

void optionalNumber(const Reader& r, const YAML::Node& node, const std::string& field,
                    const char* key, std::optional<double>& value,
                    const std::string& range_field = "") {
  if (YAML::Node v = r.child(node, field, key, false))
    value = r.number(v, Reader::join(field, key), false, range_field);
}

Person readPerson(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.checkKeys(node, field,
              {"sex", "age_years", "mass_kg", "stature_m", "vo2max_ml_kg_min", "fitness",
               "resting_hr_bpm", "max_hr_bpm", "heat_acclimatized", "start_water_deficit_L",
               "start_core_temp_C", "start_skin_temp_C"});
  Person p;
  if (YAML::Node v = r.child(node, field, "sex", false)) {
    p.sex = models::parseSex(r.text(v, Reader::join(field, "sex")), Reader::join(field, "sex"));
  }
  optionalNumber(r, node, field, "age_years", p.age_years);
  optionalNumber(r, node, field, "mass_kg", p.mass_kg);
  optionalNumber(r, node, field, "stature_m", p.stature_m);
  optionalNumber(r, node, field, "vo2max_ml_kg_min", p.vo2max_ml_kg_min);
  if (YAML::Node v = r.child(node, field, "fitness", false)) {
    const std::string f = Reader::join(field, "fitness");
    const std::string text = r.text(v, f);
    if (text == "low") {
      p.fitness = FitnessClass::Low;
    } else if (text == "average") {
      p.fitness = FitnessClass::Average;
    } else if (text == "high") {
      p.fitness = FitnessClass::High;
    } else if (text == "elite") {
      p.fitness = FitnessClass::Elite;
    } else {
      r.fail(f, "'" + text + "': expected low, average, high or elite");
    }
  }
  optionalNumber(r, node, field, "resting_hr_bpm", p.resting_hr_bpm);
  optionalNumber(r, node, field, "max_hr_bpm", p.max_hr_bpm);
  if (YAML::Node v = r.child(node, field, "heat_acclimatized", false)) {
    p.heat_acclimatized = r.boolean(v, Reader::join(field, "heat_acclimatized"));
  }
  optionalNumber(r, node, field, "start_water_deficit_L", p.start_water_deficit_L);
  optionalNumber(r, node, field, "start_core_temp_C", p.start_core_temp_C);
  optionalNumber(r, node, field, "start_skin_temp_C", p.start_skin_temp_C);
  return p;
}

/// Fields not given keep the values of `base`. Every environment, also one of
/// environment_changes, has the ranges of the top-level one.
Environment readEnvironment(const Reader& r, const YAML::Node& node, const std::string& field,
                            Environment e) {
  r.checkKeys(
      node, field,
      {"air_temp_C", "relative_humidity_pct", "wind_m_s", "mean_radiant_temp_C", "solar_load_W_m2",
       "altitude_m", "terrain_factor", "grade_pct", "clothing", "carried_load_kg"});
  auto read = [&](const char* key, auto& value) {
    optionalNumber(r, node, field, key, value, std::string("environment.") + key);
  };
  read("air_temp_C", e.air_temp_C);
  read("relative_humidity_pct", e.relative_humidity_pct);
  read("wind_m_s", e.wind_m_s);
  read("mean_radiant_temp_C", e.mean_radiant_temp_C);
  read("solar_load_W_m2", e.solar_load_W_m2);
  read("altitude_m", e.altitude_m);
  read("terrain_factor", e.terrain_factor);
  read("grade_pct", e.grade_pct);
  read("carried_load_kg", e.carried_load_kg);
  if (YAML::Node c = r.child(node, field, "clothing", false)) {
    const std::string f = Reader::join(field, "clothing");
    r.checkKeys(c, f, {"insulation_clo", "evaporative_resistance_m2kPa_W"});
    optionalNumber(r, c, f, "insulation_clo", e.clothing.insulation_clo,
                   "environment.clothing.insulation_clo");
    optionalNumber(r, c, f, "evaporative_resistance_m2kPa_W",
                   e.clothing.evaporative_resistance_m2kPa_W,
                   "environment.clothing.evaporative_resistance_m2kPa_W");
  }
  return e;
}

DemandSample readDemand(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.checkKeys(node, field,
              {"time_s", "kind", "metabolic_rate_W", "speed_m_s", "external_work_W", "target_load",
               "ramp"});
  DemandSample d;
  d.time_s = r.number(r.child(node, field, "time_s", true), Reader::join(field, "time_s"));
  const std::string kind_field = Reader::join(field, "kind");
  const std::string kind = r.text(r.child(node, field, "kind", true), kind_field);
  if (kind == "rest") {
    d.kind = DemandKind::Rest;
  } else if (kind == "metabolic_rate") {
    d.kind = DemandKind::MetabolicRate;
  } else if (kind == "walking") {
    d.kind = DemandKind::Walking;
  } else {
    r.fail(kind_field, "'" + kind + "': expected rest, metabolic_rate or walking");
  }
  optionalNumber(r, node, field, "metabolic_rate_W", d.metabolic_rate_W);
  optionalNumber(r, node, field, "speed_m_s", d.speed_m_s);
  optionalNumber(r, node, field, "external_work_W", d.external_work_W);
  if (YAML::Node v = r.child(node, field, "ramp", false))
    d.ramp = r.boolean(v, Reader::join(field, "ramp"));
  if (YAML::Node loads = r.child(node, field, "target_load", false)) {
    const std::string f = Reader::join(field, "target_load");
    r.checkKeys(loads, f, {"ankle", "knee", "hip", "trunk", "shoulder", "elbow", "hand"});
    for (JointGroup g : kAllJointGroups) {
      optionalNumber(r, loads, f, toString(g), d.target_load[static_cast<int>(g)]);
    }
  }
  return d;
}

MotionReference readMotion(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.checkKeys(node, field,
              {"file", "start_s", "repeat", "maintenance_W_Nm", "max_torque_Nm", "dofs"});
  MotionReference m;
  m.file = r.text(r.child(node, field, "file", true), Reader::join(field, "file"));
  optionalNumber(r, node, field, "start_s", m.start_s);
  if (YAML::Node v = r.child(node, field, "repeat", false))
    m.repeat = r.boolean(v, Reader::join(field, "repeat"));
  optionalNumber(r, node, field, "maintenance_W_Nm", m.maintenance_W_Nm);
  optionalNumber(r, node, field, "max_torque_Nm", m.max_torque_Nm);
  if (YAML::Node dofs = r.child(node, field, "dofs", false)) {
    const std::string f = Reader::join(field, "dofs");
    if (!dofs.IsMap()) r.fail(f, "expected a map of DOF name to settings");
    for (const auto& entry : dofs) {
      MotionDofSettings d;
      d.name = r.key(entry.first, f);
      const std::string df = Reader::join(f, d.name);
      r.checkKeys(entry.second, df, {"group", "maintenance_W_Nm", "max_torque_Nm"});
      if (YAML::Node g = r.child(entry.second, df, "group", false)) {
        const std::string gf = Reader::join(df, "group");
        const std::string text = r.text(g, gf);
        try {
          d.group = parseJointGroup(text.c_str(), gf.c_str());
        } catch (const std::invalid_argument&) {
          r.fail(gf, "'" + text + "': expected ankle, knee, hip, trunk, shoulder, elbow or hand");
        }
      }
      optionalNumber(r, entry.second, df, "maintenance_W_Nm", d.maintenance_W_Nm,
                     "motion.dofs.*.maintenance_W_Nm");
      optionalNumber(r, entry.second, df, "max_torque_Nm", d.max_torque_Nm,
                     "motion.dofs.*.max_torque_Nm");
      m.dofs.push_back(d);
    }
  }
  return m;
}

}  // namespace

Person parsePerson(const YAML::Node& node, const std::string& source, const std::string& field) {
  const Reader r(source, &physiologyScenarioRanges());
  Person p = readPerson(r, node, field);
  try {
    validatePerson(p);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + field + ": " + e.what());
  }
  return p;
}

Environment parseEnvironment(const YAML::Node& node, const std::string& source,
                             const std::string& field, const Environment& base) {
  const Reader r(source, &physiologyScenarioRanges());
  Environment e = readEnvironment(r, node, field, base);
  try {
    validateEnvironment(e);
  } catch (const std::invalid_argument& ex) {
    throw std::invalid_argument(source + ": " + field + ": " + ex.what());
  }
  return e;
}

Scenario parseScenario(const YAML::Node& root, const std::string& source) {
  const Reader r(source, &physiologyScenarioRanges());
  r.checkKeys(root, "",
              {"person", "environment", "environment_changes", "demand", "drinks", "drink_every",
               "ad_libitum", "duration_s", "motion", "solver"});
  Scenario s;
  if (YAML::Node p = r.child(root, "", "person", false)) s.person = readPerson(r, p, "person");
  if (YAML::Node e = r.child(root, "", "environment", false)) {
    s.environment = readEnvironment(r, e, "environment", Environment{});
  }
  if (YAML::Node changes = r.child(root, "", "environment_changes", false)) {
    if (!changes.IsSequence()) r.fail("environment_changes", "expected a list");
    Environment previous = s.environment;
    for (size_t i = 0; i < changes.size(); ++i) {
      const std::string f = Reader::index("environment_changes", i);
      r.checkKeys(changes[i], f, {"time_s", "environment"});
      EnvironmentChange c;
      c.time_s = r.number(r.child(changes[i], f, "time_s", true), Reader::join(f, "time_s"));
      c.environment = readEnvironment(r, r.child(changes[i], f, "environment", true),
                                      Reader::join(f, "environment"), previous);
      previous = c.environment;
      s.environment_changes.push_back(c);
    }
  }
  if (YAML::Node demand = r.child(root, "", "demand", false)) {
    if (!demand.IsSequence()) r.fail("demand", "expected a list");
    for (size_t i = 0; i < demand.size(); ++i) {
      s.demand.push_back(readDemand(r, demand[i], Reader::index("demand", i)));
    }
  }
  s.duration_s = r.number(r.child(root, "", "duration_s", true), "duration_s");
  if (YAML::Node drinks = r.child(root, "", "drinks", false)) {
    if (!drinks.IsSequence()) r.fail("drinks", "expected a list");
    for (size_t i = 0; i < drinks.size(); ++i) {
      const std::string f = Reader::index("drinks", i);
      r.checkKeys(drinks[i], f, {"time_s", "volume_L"});
      s.drinks.push_back(
          {r.number(r.child(drinks[i], f, "time_s", true), Reader::join(f, "time_s")),
           r.number(r.child(drinks[i], f, "volume_L", true), Reader::join(f, "volume_L"))});
    }
  }
  if (YAML::Node every = r.child(root, "", "drink_every", false)) {
    if (!s.drinks.empty()) r.fail("drink_every", "give either drinks or drink_every, not both");
    r.checkKeys(every, "drink_every", {"interval_s", "volume_L"});
    const double interval_s =
        r.positive(r.child(every, "drink_every", "interval_s", true), "drink_every.interval_s");
    const double volume_L =
        r.number(r.child(every, "drink_every", "volume_L", true), "drink_every.volume_L");
    for (double t = interval_s; t < s.duration_s; t += interval_s)
      s.drinks.push_back({t, volume_L});
  }
  if (YAML::Node rule = r.child(root, "", "ad_libitum", false)) {
    r.checkKeys(rule, "ad_libitum", {"interval_s", "tolerated_deficit_L", "max_volume_L"});
    AdLibitumDrinking a;
    optionalNumber(r, rule, "ad_libitum", "interval_s", a.interval_s);
    optionalNumber(r, rule, "ad_libitum", "tolerated_deficit_L", a.tolerated_deficit_L);
    optionalNumber(r, rule, "ad_libitum", "max_volume_L", a.max_volume_L);
    s.ad_libitum = a;
  }
  if (YAML::Node m = r.child(root, "", "motion", false)) s.motion = readMotion(r, m, "motion");
  if (YAML::Node solver = r.child(root, "", "solver", false)) {
    r.checkKeys(solver, "solver",
                {"relative_tolerance", "absolute_tolerance", "max_step_s", "max_steps"});
    CvodeOptions c;
    optionalNumber(r, solver, "solver", "relative_tolerance", c.relative_tolerance);
    optionalNumber(r, solver, "solver", "absolute_tolerance", c.absolute_tolerance);
    optionalNumber(r, solver, "solver", "max_step_s", c.max_step_s);
    if (YAML::Node n = r.child(solver, "solver", "max_steps", false))
      c.max_steps = r.integer(n, "solver.max_steps");
    s.solver = c;
  }
  try {
    validateScenario(s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return s;
}

Scenario loadScenario(const std::string& path) {
  YAML::Node root;
  try {
    root = models::loadYamlFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": cannot read scenario: " + e.what());
  }
  Scenario s = parseScenario(root, path);
  if (s.motion && std::filesystem::path(s.motion->file).is_relative()) {
    s.motion->file = (std::filesystem::path(path).parent_path() / s.motion->file).string();
  }
  return s;
}

}  // namespace dhsim::physiology
