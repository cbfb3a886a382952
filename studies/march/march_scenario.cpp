#include "studies/march/march_scenario.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "physiology/scenario_reader.h"
#include "studies/common/scenario_fields.h"

namespace dhsim::studies {
namespace {

constexpr const char* kBuiltins = "hot-march, road-march";
/// Bounds on what a scenario may ask for, checked before any work.
constexpr size_t kMaxSegments = 1000;
constexpr size_t kMaxRests = 1000;
constexpr size_t kMaxDrinks = 10000;
constexpr double kMaxRouteDuration_s = 72.0 * 3600.0;

std::string marchScenarioPath(const std::string& name) {
  return name == "hot-march" || name == "road-march" ? builtinScenarioPath(name) : "";
}

MarchPace readPace(const ScenarioReader& r, const YAML::Node& node, const std::string& field) {
  const ScenarioFields f(r, node, field,
                         {"speed_m_s", "vo2max_pct", "heart_rate_bpm", "finish_in_min"});
  int given = 0;
  MarchPace pace;
  if (YAML::Node n = f.get("speed_m_s")) {
    pace.kind = MarchPace::Kind::Speed;
    pace.speed_m_s = r.number(n, f.field("speed_m_s"), false, "pace.speed_m_s");
    ++given;
  }
  if (YAML::Node n = f.get("vo2max_pct")) {
    pace.kind = MarchPace::Kind::Vo2maxFraction;
    pace.vo2max_fraction = r.number(n, f.field("vo2max_pct"), false, "pace.vo2max_pct") / 100.0;
    ++given;
  }
  if (YAML::Node n = f.get("heart_rate_bpm")) {
    pace.kind = MarchPace::Kind::HeartRate;
    pace.heart_rate_bpm = r.number(n, f.field("heart_rate_bpm"), false, "pace.heart_rate_bpm");
    ++given;
  }
  if (YAML::Node n = f.get("finish_in_min")) {
    pace.kind = MarchPace::Kind::FinishTime;
    pace.finish_in_s = 60.0 * r.number(n, f.field("finish_in_min"), false, "pace.finish_in_min");
    ++given;
  }
  if (given != 1)
    r.fail(field,
           "give exactly one of speed_m_s, vo2max_pct, heart_rate_bpm and finish_in_min (the "
           "pace's target)");
  return pace;
}

physiology::Person readPerson(const ScenarioReader& r, const YAML::Node& node,
                              const std::string& source) {
  if (!node.IsMap()) r.fail("person", "expected a mapping");
  YAML::Node physiology_fields = YAML::Clone(node);
  std::optional<int> percentile;
  if (node["strength_scale"]) physiology_fields.remove("strength_scale");
  if (YAML::Node p = node["percentile"]) {
    percentile = r.integer(p, "person.percentile");
    if (*percentile != 5 && *percentile != 50 && *percentile != 95)
      r.fail("person.percentile", "= " + std::to_string(*percentile) + ": expected 5, 50 or 95");
    if (node["stature_m"] || node["mass_kg"])
      r.fail("person.percentile", "give either percentile or stature_m and mass_kg, not both");
    physiology_fields.remove("percentile");
  }
  physiology::Person person = physiology::parsePerson(physiology_fields, source, "person");
  if (percentile || (!node["stature_m"] && !node["mass_kg"])) {
    const models::BodyDimensions body = models::presetBody(person.sex, percentile.value_or(50));
    person.stature_m = body.stature_m;
    person.mass_kg = body.mass_kg;
  } else if (!node["stature_m"] || !node["mass_kg"]) {
    r.fail("person", "stature_m and mass_kg go together");
  }
  return person;
}

/// The `load` section: the carried mass (kg) and where it is worn.
void readLoad(const ScenarioReader& r, const YAML::Node& node, MarchScenario& sc) {
  const ScenarioFields load(r, node, "load", {"mass", "placement"});
  load.nonNegative("mass", sc.load_kg);
  load.text("placement", sc.load_placement);
}

/// One segment of `route` (its field name `field`), walked at `default_pace` unless it gives its
/// own.
MarchSegment readSegment(const ScenarioReader& r, const YAML::Node& node, const std::string& field,
                         const MarchPace& default_pace) {
  const ScenarioFields s(r, node, field,
                         {"distance_km", "duration_min", "grade_pct", "terrain", "pace"});
  MarchSegment seg;
  seg.pace = default_pace;
  if (YAML::Node n = s.get("distance_km"))
    seg.distance_m = 1000.0 * r.number(n, s.field("distance_km"), false, "route[].distance_km");
  if (YAML::Node n = s.get("duration_min"))
    seg.duration_s = 60.0 * r.number(n, s.field("duration_min"), false, "route[].duration_min");
  if (YAML::Node n = s.get("grade_pct"))
    seg.grade_pct = r.number(n, s.field("grade_pct"), false, "route[].grade_pct");
  s.text("terrain", seg.terrain);
  if (YAML::Node n = s.get("pace")) seg.pace = readPace(r, n, s.field("pace"));
  return seg;
}

/// The `route` segments in walking order, with the top-level `pace` as the default pace.
std::vector<MarchSegment> readRoute(const ScenarioReader& r, const YAML::Node& root) {
  MarchPace default_pace;
  if (YAML::Node p = root["pace"]) default_pace = readPace(r, p, "pace");
  const YAML::Node route = r.child(root, "", "route", true);
  if (!route.IsSequence()) r.fail("route", "expected a list of segments");
  if (route.size() > kMaxSegments)
    r.fail("route", "has " + std::to_string(route.size()) + " segments, more than " +
                        std::to_string(kMaxSegments));
  std::vector<MarchSegment> segments;
  for (size_t i = 0; i < route.size(); ++i)
    segments.push_back(readSegment(r, route[i], ScenarioReader::index("route", i), default_pace));
  return segments;
}

/// The `rests` section: a rest after every so much walking (a mapping), or rests at march times
/// (a list).
void readRests(const ScenarioReader& r, YAML::Node rests, MarchScenario& sc) {
  if (rests.IsMap()) {
    const ScenarioFields f(r, rests, "rests", {"every_min", "duration_min", "load_off"});
    PeriodicRests p;
    p.every_walking_s = 60.0 * r.number(f.get("every_min", true), "rests.every_min");
    p.duration_s = 60.0 * r.number(f.get("duration_min", true), "rests.duration_min");
    f.flag("load_off", p.load_off);
    sc.periodic_rests = p;
  } else if (rests.IsSequence()) {
    if (rests.size() > kMaxRests)
      r.fail("rests", "has " + std::to_string(rests.size()) + " rests, more than " +
                          std::to_string(kMaxRests));
    for (size_t i = 0; i < rests.size(); ++i) {
      const std::string field = ScenarioReader::index("rests", i);
      const ScenarioFields f(r, rests[i], field, {"at_min", "duration_min", "load_off"});
      MarchRest rest;
      rest.at_s =
          60.0 * r.number(f.get("at_min", true), f.field("at_min"), false, "rests[].at_min");
      rest.duration_s = 60.0 * r.number(f.get("duration_min", true), f.field("duration_min"), false,
                                        "rests[].duration_min");
      f.flag("load_off", rest.load_off);
      sc.rests.push_back(rest);
    }
  } else {
    r.fail("rests", "expected {every_min, duration_min, load_off} or a list of rests");
  }
}

/// `drinking.at`: drinks at march times, appended to `drinks`.
void readDrinkList(const ScenarioReader& r, YAML::Node at, std::vector<physiology::Drink>& drinks) {
  if (!at.IsSequence()) r.fail("drinking.at", "expected a list of {at_min, volume_L}");
  if (at.size() > kMaxDrinks)
    r.fail("drinking.at",
           "has " + std::to_string(at.size()) + " drinks, more than " + std::to_string(kMaxDrinks));
  for (size_t i = 0; i < at.size(); ++i) {
    const std::string field = ScenarioReader::index("drinking.at", i);
    const ScenarioFields d(r, at[i], field, {"at_min", "volume_L"});
    drinks.push_back(
        {60.0 * r.number(d.get("at_min", true), d.field("at_min"), false, "drinking.at[].at_min"),
         r.number(d.get("volume_L", true), d.field("volume_L"), false, "drinking.at[].volume_L")});
  }
}

/// `drinking.replace_losses`: drinks that replace the water lost beyond a tolerated deficit.
physiology::AdLibitumDrinking readReplaceLosses(const ScenarioReader& r, YAML::Node rule) {
  const ScenarioFields d(r, rule, "drinking.replace_losses",
                         {"every_min", "tolerated_deficit_L", "max_volume_L"});
  physiology::AdLibitumDrinking a;
  if (YAML::Node n = d.get("every_min"))
    a.interval_s = 60.0 * r.number(n, "drinking.replace_losses.every_min");
  d.number("tolerated_deficit_L", a.tolerated_deficit_L);
  d.number("max_volume_L", a.max_volume_L);
  return a;
}

/// The `drinking` section: drinks at a fixed interval (up to the longest march allowed) or at
/// march times, and the rule that replaces losses.
void readDrinking(const ScenarioReader& r, YAML::Node drinking, MarchScenario& sc) {
  const ScenarioFields f(r, drinking, "drinking",
                         {"every_min", "volume_L", "at", "replace_losses"});
  if (YAML::Node every = f.get("every_min")) {
    const double every_s = 60.0 * r.number(every, "drinking.every_min");
    const double volume_L = r.number(f.get("volume_L", true), "drinking.volume_L");
    if (volume_L > 0.0) {
      for (double t = every_s; t <= kMaxRouteDuration_s && sc.drinks.size() < kMaxDrinks;
           t += every_s)
        sc.drinks.push_back({t, volume_L});
    }
  } else if (f.get("volume_L")) {
    r.fail("drinking.volume_L", "goes with every_min");
  }
  if (YAML::Node at = f.get("at")) {
    if (f.get("every_min")) r.fail("drinking.at", "give either every_min or at, not both");
    readDrinkList(r, at, sc.drinks);
  }
  if (YAML::Node rule = f.get("replace_losses")) sc.replace_losses = readReplaceLosses(r, rule);
}

/// The `environment` section, on `base` for the fields it does not give; its grade, terrain and
/// load are the march's own.
physiology::Environment readEnvironment(const ScenarioReader& r, YAML::Node env,
                                        const std::string& path,
                                        const physiology::Environment& base) {
  for (const char* key : {"grade_pct", "terrain_factor", "carried_load_kg"}) {
    if (env.IsMap() && env[key])
      r.fail(std::string("environment.") + key,
             "is set by the march itself (the route's grade and terrain, the load)");
  }
  return physiology::parseEnvironment(env, path, "environment", base);
}

/// `environment_changes`: each at a march time, the fields a change does not give those of the
/// environment before it (`start` before the first).
std::vector<physiology::EnvironmentChange> readEnvironmentChanges(
    const ScenarioReader& r, YAML::Node changes, const std::string& path,
    const physiology::Environment& start) {
  if (!changes.IsSequence()) r.fail("environment_changes", "expected a list");
  std::vector<physiology::EnvironmentChange> out;
  physiology::Environment previous = start;
  for (size_t i = 0; i < changes.size(); ++i) {
    const std::string f = ScenarioReader::index("environment_changes", i);
    const ScenarioFields c(r, changes[i], f, {"at_min", "environment"});
    physiology::EnvironmentChange change;
    change.time_s = 60.0 * r.number(c.get("at_min", true), c.field("at_min"), false,
                                    "environment_changes[].at_min");
    change.environment = physiology::parseEnvironment(c.get("environment", true), path,
                                                      c.field("environment"), previous);
    previous = change.environment;
    out.push_back(change);
  }
  return out;
}

/// The `limits` section: the core temperature, dehydration, heart rate and slowest speed that end
/// the march.
void readLimits(const ScenarioReader& r, const YAML::Node& node, MarchLimits& limits) {
  const ScenarioFields f(r, node, "limits",
                         {"core_temp_C", "body_mass_loss_pct", "heart_rate_margin_bpm",
                          "heart_rate_hold_min", "min_speed_m_s"});
  f.number("core_temp_C", limits.core_temp_C);
  f.number("body_mass_loss_pct", limits.body_mass_loss_pct);
  f.number("heart_rate_margin_bpm", limits.heart_rate_margin_bpm);
  if (YAML::Node n = f.get("heart_rate_hold_min"))
    limits.heart_rate_hold_s = 60.0 * r.number(n, "limits.heart_rate_hold_min");
  f.number("min_speed_m_s", limits.min_speed_m_s);
}

/// The `gait` section: the gait predictor, the sagittal model by default (seconds per solve; the
/// full model, with the built-in walk's guess, held DOFs and intervals, takes minutes, README
/// "Walking"), and when and at which speeds the march solves gaits.
void readGait(const ScenarioReader& r, const YAML::Node& node, MarchScenario& sc) {
  sc.gait.model = "sagittal";
  sc.gait.guess = "compass";
  sc.gait.intervals = 15;
  sc.gait.verification_strides = 1;
  sc.gait.solver.threads = 1;  // the sagittal problem is too small to share
  const ScenarioFields gait(
      r, node, "gait",
      {"model", "intervals", "resolve_capacity_drop", "speed_step_m_s", "max_iterations"});
  gait.text("model", sc.gait.model);
  if (sc.gait.model != "sagittal" && sc.gait.model != "full")
    r.fail("gait.model", "= '" + sc.gait.model + "': expected sagittal or full");
  if (sc.gait.model == "full") {
    const GaitScenario walk = loadGaitScenario("walk");
    sc.gait.guess = walk.guess;
    sc.gait.held_dofs = walk.held_dofs;
    sc.gait.intervals = walk.intervals;
  }
  if (YAML::Node n = gait.get("intervals")) sc.gait.intervals = r.integer(n, "gait.intervals");
  sc.gait.solver.max_iterations = 3000;
  if (YAML::Node n = gait.get("max_iterations"))
    sc.gait.solver.max_iterations = r.integer(n, "gait.max_iterations");
  gait.number("resolve_capacity_drop", sc.resolve_capacity_drop);
  gait.number("speed_step_m_s", sc.speed_step_m_s);
}

}  // namespace

const models::FieldRanges& marchScenarioRanges() {
  static const models::FieldRanges ranges(
      "march scenario (dhsim march --scenario; person and environment as in the physiology "
      "scenario)",
      {
          {"load.mass", "kg", 0.0, 100.0, "carried load"},
          {"route[].distance_km", "km", 0.01, 500.0, "length of a segment"},
          {"route[].duration_min", "min", 0.1, 4320.0, "walking time of a segment"},
          {"route[].grade_pct", "%", -30.0, 30.0, "grade of a segment, uphill positive"},
          {"pace.speed_m_s", "m/s", 0.3, 2.5, "fixed walking speed"},
          {"pace.vo2max_pct", "%", 10.0, 100.0,
           "self-paced: the fastest speed costing at most this share of VO2max"},
          {"pace.heart_rate_bpm", "bpm", 60.0, 220.0,
           "self-paced: the fastest speed at most at this heart rate (Swain et al. 1998)"},
          {"pace.finish_in_min", "min", 1.0, 4320.0, "walking time to cover a segment in"},
          {"rests.every_min", "min", 1.0, 1440.0, "walking time between rests"},
          {"rests.duration_min", "min", 0.5, 1440.0, "length of each rest"},
          {"rests[].at_min", "min", 0.0, 4320.0, "march time at which a rest starts"},
          {"rests[].duration_min", "min", 0.5, 1440.0, "length of a rest"},
          {"drinking.every_min", "min", 1.0, 1440.0, "time between drinks"},
          {"drinking.volume_L", "L", 0.0, 2.0, "volume of each drink"},
          {"drinking.at[].at_min", "min", 0.0, 4320.0, "march time of a drink"},
          {"drinking.at[].volume_L", "L", 0.0, 2.0, "volume of a drink"},
          {"drinking.replace_losses.every_min", "min", 1.0, 1440.0,
           "time between drinks that replace losses"},
          {"drinking.replace_losses.tolerated_deficit_L", "L", 0.0, 5.0,
           "water deficit left unreplaced"},
          {"drinking.replace_losses.max_volume_L", "L", 0.0, 2.0, "largest drink"},
          {"environment_changes[].at_min", "min", 0.0, 4320.0, "march time of a change"},
          {"limits.core_temp_C", "C", 37.5, 42.0, "core temperature that ends the march"},
          {"limits.body_mass_loss_pct", "%", 0.5, 10.0, "dehydration that ends the march"},
          {"limits.heart_rate_margin_bpm", "bpm", 0.0, 30.0,
           "heart rate this close to its maximum ..."},
          {"limits.heart_rate_hold_min", "min", 0.0, 60.0, "... for this long ends the march"},
          {"limits.min_speed_m_s", "m/s", 0.2, 2.0, "slowest self-paced speed before giving up"},
          {"gait.intervals", "1", 4, 60, "collocation intervals of each gait"},
          {"gait.resolve_capacity_drop", "1", 0.005, 0.5,
           "fall of a residual capacity that re-solves the gait"},
          {"gait.speed_step_m_s", "m/s", 0.01, 0.5, "self-paced speeds are multiples of this"},
          {"gait.max_iterations", "1", 10, 100000, "Ipopt's iteration limit of each gait solve"},
          {"person.percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"person.strength_scale", "1", 0.2, 3.0,
           "unfatigued strength, x the built-in dynamic strength"},
      });
  return ranges;
}

void checkMarchScenario(const MarchScenario& sc) {
  auto fail = [&](const std::string& field, const std::string& what) {
    throw ScenarioError(sc.source + ": " + field + (what.rfind("=", 0) == 0 ? " " : ": ") + what);
  };
  if (sc.route.empty()) fail("route", "a march needs at least one segment");
  for (size_t i = 0; i < sc.route.size(); ++i) {
    const MarchSegment& s = sc.route[i];
    const std::string f = ScenarioReader::index("route", i);
    if (bool(s.distance_m) == bool(s.duration_s))
      fail(f, "give exactly one of distance_km and duration_min");
    if (s.pace.kind == MarchPace::Kind::FinishTime && !s.distance_m)
      fail(f + ".pace.finish_in_min", "a target time needs a segment with a distance_km");
    if (std::find(gaitTerrainNames().begin(), gaitTerrainNames().end(), s.terrain) ==
        gaitTerrainNames().end())
      fail(f + ".terrain", "'" + s.terrain + "': expected hard or soft");
  }
  for (size_t i = 1; i < sc.rests.size(); ++i) {
    const MarchRest& a = sc.rests[i - 1];
    const MarchRest& b = sc.rests[i];
    if (b.at_s < a.at_s + a.duration_s)
      fail(ScenarioReader::index("rests", i) + ".at_min",
           "= " + ScenarioReader::format(b.at_s / 60.0) + ": overlaps the rest before it (" +
               ScenarioReader::format(a.at_s / 60.0) + " + " +
               ScenarioReader::format(a.duration_s / 60.0) + " min)");
  }
  for (size_t i = 1; i < sc.drinks.size(); ++i) {
    if (sc.drinks[i].time_s < sc.drinks[i - 1].time_s)
      fail(ScenarioReader::index("drinking.at", i) + ".at_min", "drinks must be in time order");
  }
  for (size_t i = 1; i < sc.environment_changes.size(); ++i) {
    if (sc.environment_changes[i].time_s <= sc.environment_changes[i - 1].time_s)
      fail(ScenarioReader::index("environment_changes", i) + ".at_min",
           "changes must be in increasing time order");
  }
  double duration_s = 0.0;
  for (const MarchSegment& s : sc.route) {
    if (s.duration_s) duration_s += *s.duration_s;
    if (s.distance_m && s.pace.kind == MarchPace::Kind::Speed)
      duration_s += *s.distance_m / s.pace.speed_m_s;
    if (s.distance_m && s.pace.kind != MarchPace::Kind::Speed)
      duration_s += *s.distance_m / sc.limits.min_speed_m_s;
  }
  if (duration_s > kMaxRouteDuration_s)
    fail("route", "walks for up to " + ScenarioReader::format(duration_s / 3600.0) +
                      " h (at the slowest speed the march allows), more than 72 h");
}

MarchScenario loadMarchScenario(const std::string& path_or_name) {
  const std::string builtin = marchScenarioPath(path_or_name);
  const std::string path = builtin.empty() ? path_or_name : builtin;
  const ScenarioReader r(path, &marchScenarioRanges());
  const YAML::Node root = loadScenarioYaml(path, kBuiltins);
  r.checkKeys(root, "",
              {"name", "person", "load", "route", "pace", "rests", "drinking", "environment",
               "environment_changes", "limits", "gait"});
  MarchScenario sc;
  sc.source = path;
  sc.name =
      root["name"] ? r.text(root["name"], "name") : std::filesystem::path(path).stem().string();
  try {
    sc.person = readPerson(r, mapOrEmpty(root, "person"), path);
    if (YAML::Node n = mapOrEmpty(root, "person")["strength_scale"])
      sc.strength_scale = r.number(n, "person.strength_scale");
    readLoad(r, mapOrEmpty(root, "load"), sc);
    sc.route = readRoute(r, root);
    if (YAML::Node rests = root["rests"]) readRests(r, rests, sc);
    if (YAML::Node drinking = root["drinking"]) readDrinking(r, drinking, sc);
    if (YAML::Node env = root["environment"])
      sc.environment = readEnvironment(r, env, path, sc.environment);
    if (YAML::Node changes = root["environment_changes"])
      sc.environment_changes = readEnvironmentChanges(r, changes, path, sc.environment);
    readLimits(r, mapOrEmpty(root, "limits"), sc.limits);
    readGait(r, mapOrEmpty(root, "gait"), sc);
  } catch (const std::invalid_argument& e) {
    // The physiology readers name the file and field themselves.
    throw ScenarioError(e.what());
  }
  checkMarchScenario(sc);
  return sc;
}

}  // namespace dhsim::studies
