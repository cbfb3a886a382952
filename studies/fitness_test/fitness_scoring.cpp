#include "studies/fitness_test/fitness_scoring.h"
#include "models/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

namespace dhsim::studies {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& field, const std::string& what) {
  throw FitnessScoringError(file + ": " + field + ": " + what);
}

YAML::Node required(const std::string& file, const YAML::Node& node, const std::string& parent,
                    const char* key) {
  if (!node.IsMap()) fail(file, parent, "expected a mapping");
  YAML::Node child = node[key];
  if (!child) fail(file, parent.empty() ? key : parent + "." + key, "missing");
  return child;
}

template <class T>
T as(const std::string& file, const YAML::Node& node, const std::string& field) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    std::ostringstream value;
    value << node;
    fail(file, field, "unexpected value '" + value.str() + "'");
  }
}

std::string formatNumber(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

}  // namespace

const std::vector<std::string>& fitnessEventNames() {
  static const std::vector<std::string> names = {
      "deadlift", "power_throw", "hand_release_push_ups", "sprint_drag_carry",
      "leg_tuck", "plank",       "two_mile_run"};
  return names;
}

ScoringTable readScoringTable(const std::string& path) {
  YAML::Node root;
  try {
    root = models::loadYamlFile(path);
  } catch (const YAML::Exception& e) {
    throw FitnessScoringError(path + ": " + e.what());
  }
  ScoringTable t;
  t.file = path;
  t.test = as<std::string>(path, required(path, root, "", "test"), "test");
  t.title = as<std::string>(path, required(path, root, "", "title"), "title");
  for (const YAML::Node& s : required(path, root, "", "sources"))
    t.sources.push_back(as<std::string>(path, s, "sources"));
  if (t.sources.empty()) fail(path, "sources", "must name at least one source");
  const YAML::Node units = required(path, root, "", "units");
  const YAML::Node better = required(path, root, "", "better");
  for (const auto& kv : units) {
    const std::string event = as<std::string>(path, kv.first, "units");
    const auto& known = fitnessEventNames();
    if (std::find(known.begin(), known.end(), event) == known.end())
      fail(path, "units." + event, "unknown event");
    t.units[event] = as<std::string>(path, kv.second, "units." + event);
    const std::string direction =
        as<std::string>(path, required(path, better, "better", event.c_str()), "better." + event);
    if (direction != "higher" && direction != "lower")
      fail(path, "better." + event, "'" + direction + "': expected higher or lower");
    t.higher_better[event] = direction == "higher";
  }
  for (const auto& kv : required(path, root, "", "standards")) {
    const std::string name = as<std::string>(path, kv.first, "standards");
    const std::string field = "standards." + name;
    if (!kv.second["minimum_total_points"]) continue;  // a category without a pass rule
    ScoringStandard s;
    s.minimum_event_points = as<int>(path, required(path, kv.second, field, "minimum_event_points"),
                                     field + ".minimum_event_points");
    s.minimum_total_points = as<int>(path, required(path, kv.second, field, "minimum_total_points"),
                                     field + ".minimum_total_points");
    if (kv.second["scale_sex"])
      s.scale_sex = as<std::string>(path, kv.second["scale_sex"], field + ".scale_sex");
    t.standards[name] = s;
  }
  if (t.standards.empty()) fail(path, "standards", "no standard with a pass rule");
  const YAML::Node scales = required(path, root, "", "scales");
  for (size_t i = 0; i < scales.size(); ++i) {
    const std::string field = "scales[" + std::to_string(i) + "]";
    const YAML::Node s = scales[i];
    ScoringScale scale;
    scale.sex = as<std::string>(path, required(path, s, field, "sex"), field + ".sex");
    if (scale.sex != "male" && scale.sex != "female" && scale.sex != "any")
      fail(path, field + ".sex", "'" + scale.sex + "': expected male, female or any");
    const YAML::Node age = required(path, s, field, "age");
    if (!age.IsSequence() || age.size() != 2) fail(path, field + ".age", "expected [min, max]");
    scale.min_age_years = as<int>(path, age[0], field + ".age");
    scale.max_age_years = as<int>(path, age[1], field + ".age");
    if (scale.min_age_years > scale.max_age_years) fail(path, field + ".age", "min above max");
    if (s["version"]) scale.version = as<std::string>(path, s["version"], field + ".version");
    for (const auto& kv : required(path, s, field, "events")) {
      const std::string event = as<std::string>(path, kv.first, field + ".events");
      const std::string efield = field + ".events." + event;
      if (!t.units.count(event)) fail(path, efield, "event without a unit");
      std::vector<std::pair<int, double>>& rows = scale.events[event];
      for (size_t r = 0; r < kv.second.size(); ++r) {
        const std::string rfield = efield + "[" + std::to_string(r) + "]";
        const YAML::Node row = kv.second[r];
        if (!row.IsSequence() || row.size() != 2) fail(path, rfield, "expected [points, raw]");
        const int points = as<int>(path, row[0], rfield);
        const double raw = as<double>(path, row[1], rfield);
        if (points < 0 || points > 100 || !std::isfinite(raw) || raw < 0.0)
          fail(path, rfield, "points outside 0-100 or a negative raw result");
        if (!rows.empty()) {
          const bool worse =
              t.higher_better[event] ? raw < rows.back().second : raw > rows.back().second;
          if (points >= rows.back().first || !worse)
            fail(path, rfield,
                 "[" + std::to_string(points) + ", " + formatNumber(raw) +
                     "]: rows must fall in points and worsen in raw result");
        }
        rows.emplace_back(points, raw);
      }
      if (rows.empty()) fail(path, efield, "no rows");
    }
    t.scales.push_back(std::move(scale));
  }
  if (root["missing"]) {
    for (const YAML::Node& m : root["missing"])
      t.missing.push_back(as<std::string>(path, m, "missing"));
  }
  return t;
}

const ScoringTable& scoringTable(const std::string& test) {
  static const std::map<std::string, std::string> files = {{"aft", "aft-2025.yaml"},
                                                           {"acft-2020", "acft-2020.yaml"}};
  static std::map<std::string, std::unique_ptr<ScoringTable>> cache;
  const auto file = files.find(test);
  if (file == files.end())
    throw std::invalid_argument("--version " + test + ": expected aft or acft-2020");
  std::unique_ptr<ScoringTable>& table = cache[test];
  if (!table) {
    table = std::make_unique<ScoringTable>(readScoringTable(
        (std::filesystem::path(DHSIM_FITNESS_SCORING_DIR) / file->second).string()));
  }
  return *table;
}

std::vector<std::string> testEvents(const ScoringTable& table) {
  std::vector<std::string> out;
  for (const std::string& event : fitnessEventNames()) {
    // The 2020 version's plank replaced its leg tuck: one of the two is run.
    if (event == "leg_tuck" && table.units.count("plank")) continue;
    if (table.units.count(event)) out.push_back(event);
  }
  return out;
}

EventScore scoreEvent(const ScoringTable& table, const std::string& standard,
                      const std::string& sex, double age_years, const std::string& event,
                      double raw) {
  const auto s = table.standards.find(standard);
  if (s == table.standards.end())
    throw std::invalid_argument("--standard " + standard + ": the " + table.test +
                                " tables have no such standard");
  if (!table.units.count(event))
    throw std::invalid_argument("event " + event + ": not an event of the " + table.test);
  const std::string scale_sex = s->second.scale_sex.empty() ? sex : s->second.scale_sex;
  for (const ScoringScale& scale : table.scales) {
    if (scale.sex != "any" && scale.sex != scale_sex) continue;
    if (age_years < scale.min_age_years || age_years >= scale.max_age_years + 1) continue;
    const auto rows = scale.events.find(event);
    if (rows == scale.events.end()) continue;
    EventScore score;
    score.event = event;
    score.raw = raw;
    score.scale = scale.sex + " " + std::to_string(scale.min_age_years) + "-" +
                  std::to_string(scale.max_age_years);
    if (!scale.version.empty()) score.scale += " (" + scale.version + ")";
    const bool higher = table.higher_better.at(event);
    for (const auto& [points, needed] : rows->second) {
      if (higher ? raw >= needed : raw <= needed) {
        score.points = points;
        break;
      }
    }
    return score;
  }
  std::ostringstream age;
  age << age_years;
  throw std::invalid_argument("the " + table.test + " tables have no " + scale_sex +
                              " scale for age " + age.str() + " in " + event);
}

TestOutcome testOutcome(const ScoringTable& table, const std::string& standard,
                        const std::vector<EventScore>& scores) {
  const ScoringStandard& s = table.standards.at(standard);
  TestOutcome out;
  for (const EventScore& score : scores) {
    out.total_points += score.points;
    if (score.points < s.minimum_event_points)
      out.failed.push_back(score.event + " below " + std::to_string(s.minimum_event_points) +
                           " points");
  }
  for (const std::string& event : testEvents(table)) {
    const bool scored = std::any_of(scores.begin(), scores.end(),
                                    [&](const EventScore& e) { return e.event == event; });
    if (!scored) out.failed.push_back(event + " not scored");
  }
  if (out.total_points < s.minimum_total_points)
    out.failed.push_back("total below " + std::to_string(s.minimum_total_points) + " points");
  out.passed = out.failed.empty();
  return out;
}

}  // namespace dhsim::studies
