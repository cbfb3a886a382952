#include "studies/sweep/sweep_file.h"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

#include "models/yaml_reader.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {
namespace {

using Reader = models::YamlReader<SweepFileError>;

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

/// True if `path` names a node of `root`; otherwise `missing` names the first part that is not
/// there. (Node::reset walks the tree: assigning one node to another would write into it.)
bool findPath(const YAML::Node& root, const std::string& path, std::string& missing) {
  YAML::Node node = root;
  std::string walked;
  for (const std::string& part : splitPath(path)) {
    walked = walked.empty() ? part : walked + "." + part;
    if (part.empty()) {
      missing = walked + " (an empty key)";
      return false;
    }
    if (node.IsMap()) {
      if (!node[part]) {
        missing = walked;
        return false;
      }
      node.reset(node[part]);
    } else if (node.IsSequence()) {
      size_t used = 0;
      int index = -1;
      try {
        index = std::stoi(part, &used);
      } catch (const std::exception&) {
      }
      if (used != part.size() || index < 0 || index >= static_cast<int>(node.size())) {
        missing = walked + " (the list has " + std::to_string(node.size()) + " items)";
        return false;
      }
      node.reset(node[index]);
    } else {
      missing = walked + " (inside a value)";
      return false;
    }
  }
  return true;
}

/// Replaces the node at an existing `path` of `root` with a copy of `value`.
void setPath(YAML::Node root, const std::vector<std::string>& parts, size_t i,
             const YAML::Node& value) {
  const std::string& part = parts[i];
  const bool last = i + 1 == parts.size();
  if (root.IsMap()) {
    if (last) {
      root[part] = YAML::Clone(value);
    } else {
      setPath(root[part], parts, i + 1, value);
    }
  } else {
    const int index = std::stoi(part);
    if (last) {
      root[index] = YAML::Clone(value);
    } else {
      setPath(root[index], parts, i + 1, value);
    }
  }
}

SweepAvatar readAvatar(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.checkKeys(node, field, {"sex", "percentile", "stature_m", "mass_kg"});
  SweepAvatar a;
  try {
    const YAML::Node sex = r.child(node, field, "sex", true);
    a.body.sex = models::parseSex(r.text(sex, field + ".sex"), field + ".sex");
    const YAML::Node pct = node["percentile"], stature = node["stature_m"], mass = node["mass_kg"];
    if (pct && (stature || mass)) r.fail(field, "percentile or stature_m and mass_kg, not both");
    if (pct) {
      a.percentile = r.integer(pct, field + ".percentile");
      a.body = models::presetBody(a.body.sex, *a.percentile);
      a.label = std::string(models::toString(a.body.sex)) + " p" + std::to_string(*a.percentile);
    } else {
      if (!stature || !mass) r.fail(field, "needs a percentile, or stature_m and mass_kg");
      a.body.stature_m = r.number(stature, field + ".stature_m");
      a.body.mass_kg = r.number(mass, field + ".mass_kg");
      models::validateBodyDimensions(a.body);
      char label[64];
      std::snprintf(label, sizeof label, "%s %.2f m %.1f kg", models::toString(a.body.sex),
                    a.body.stature_m, a.body.mass_kg);
      a.label = label;
    }
  } catch (const std::invalid_argument& e) {
    r.fail(field, e.what());
  }
  return a;
}

std::vector<SweepAvatar> readAvatars(const Reader& r, const YAML::Node& node,
                                     const std::string& field) {
  if (node.IsScalar()) {
    if (node.Scalar() != "boundary")
      r.fail(field, "'" + node.Scalar() + "': expected `boundary` or a list of avatars");
    return boundaryAvatars();
  }
  if (!node.IsSequence()) r.fail(field, "expected `boundary` or a list of avatars");
  std::vector<SweepAvatar> out;
  for (size_t i = 0; i < node.size(); ++i)
    out.push_back(readAvatar(r, node[i], Reader::index(field, i)));
  return out;
}

/// Writes `avatar` into the study's avatar section of `scenario`, keeping its other fields.
void applyAvatar(const Reader& r, YAML::Node scenario, const SweepStudy& study,
                 const SweepAvatar& avatar, const std::string& field) {
  const bool takes_body = *study.stature_key != '\0';
  if (!avatar.percentile && !takes_body) {
    r.fail(field, "avatar '" + avatar.label + "': the " + study.command +
                      " study takes a sex and a percentile only");
  }
  const char* key = study.avatar_key;
  if (!scenario[key] || !scenario[key].IsMap()) scenario[key] = YAML::Node(YAML::NodeType::Map);
  YAML::Node section = scenario[key];
  for (const char* old : {"sex", "percentile", "stature", "mass", "stature_m", "mass_kg"})
    section.remove(old);
  section["sex"] = models::toString(avatar.body.sex);
  if (avatar.percentile && study.takes_percentile) {
    section["percentile"] = *avatar.percentile;
  } else {
    section[study.stature_key] = avatar.body.stature_m;
    section[study.mass_key] = avatar.body.mass_kg;
  }
}

/// A scalar node's number, NaN for anything else.
double numberOf(const YAML::Node& value) {
  if (!value.IsScalar()) return std::numeric_limits<double>::quiet_NaN();
  try {
    return value.as<double>();
  } catch (const YAML::Exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

std::string caseId(size_t i) {
  char id[32];
  std::snprintf(id, sizeof id, "case-%04zu", i + 1);
  return id;
}

/// The sweep file's YAML; SweepFileError if it cannot be opened or is not YAML.
YAML::Node loadSweepYaml(const std::string& path) {
  try {
    return models::loadYamlFile(path);
  } catch (const YAML::BadFile&) {
    throw SweepFileError(path + ": cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw SweepFileError(path + ": not valid YAML: " + e.what());
  }
}

/// study: the command swept, one of sweepStudies().
void readStudy(const Reader& r, const YAML::Node& root, SweepFile& sweep) {
  sweep.study = r.text(r.child(root, "", "study", true), "study");
  std::string studies;
  for (const SweepStudy& s : sweepStudies()) {
    if (s.command == sweep.study) sweep.study_spec = &s;
    studies += (studies.empty() ? "" : ", ") + std::string(s.command);
  }
  if (!sweep.study_spec) r.fail("study", "'" + sweep.study + "' is not one of " + studies);
}

/// scenario: a built-in scenario's name or a file (relative to the sweep file at `path`), read
/// as the base scenario, which must be a mapping.
void readBaseScenario(const Reader& r, const YAML::Node& root, const std::string& path,
                      SweepFile& sweep) {
  const std::string base_name = r.text(r.child(root, "", "scenario", true), "scenario");
  sweep.scenario_path = builtinScenarioPath(base_name);
  if (sweep.scenario_path.empty()) {
    const std::filesystem::path p(base_name);
    sweep.scenario_path =
        (p.is_absolute() ? p : std::filesystem::path(path).parent_path() / p).string();
  }
  try {
    sweep.base = models::loadYamlFile(sweep.scenario_path);
  } catch (const YAML::Exception&) {
    r.fail("scenario", "'" + base_name +
                           "' is neither a built-in scenario nor a readable YAML file (" +
                           sweep.scenario_path + ")");
  }
  if (!sweep.base.IsMap()) r.fail("scenario", "'" + sweep.scenario_path + "' is not a mapping");
}

/// design: true for `list` (whose cases the file gives), false for `product` (the default).
bool readDesign(const Reader& r, const YAML::Node& root) {
  const std::string design =
      root["design"] ? r.text(root["design"], "design") : std::string("product");
  if (design != "product" && design != "list")
    r.fail("design", "'" + design + "': expected product or list");
  const bool listed = design == "list";
  if (listed != bool(root["cases"]))
    r.fail(listed ? "design" : "cases", "cases are given with design: list, and only then");
  return listed;
}

/// A path axis' path, which the base scenario must have, and its values (product design only).
void readPathAxis(const Reader& r, const YAML::Node& a, const std::string& field,
                  const SweepFile& sweep, bool listed, SweepAxis& axis) {
  axis.path = r.text(a["path"], field + ".path");
  std::string missing;
  if (!findPath(sweep.base, axis.path, missing)) {
    r.fail(field + ".path",
           "'" + axis.path + "': the base scenario " + sweep.scenario_path + " has no " + missing);
  }
  if (!listed) {
    const YAML::Node values = r.child(a, field, "values", true);
    if (!values.IsSequence() || values.size() == 0)
      r.fail(field + ".values", "expected a non-empty list");
    for (const YAML::Node& v : values) axis.values.push_back(v);
  } else if (a["values"]) {
    r.fail(field + ".values", "with design: list the values are the cases'");
  }
}

/// An avatar axis' avatars (product design), or `avatars: listed` (list design).
void readAvatarAxis(const Reader& r, const YAML::Node& a, const std::string& field, bool listed,
                    SweepAxis& axis) {
  if (a["values"]) r.fail(field + ".values", "an avatar axis lists avatars, not values");
  if (!listed) {
    axis.avatars = readAvatars(r, a["avatars"], field + ".avatars");
    if (axis.avatars.empty()) r.fail(field + ".avatars", "expected a non-empty list");
  } else if (!a["avatars"].IsScalar() || a["avatars"].Scalar() != "listed") {
    r.fail(field + ".avatars", "with design: list write `avatars: listed`");
  }
}

/// axes: each a name (not given twice) and a path with values or avatars. Returns their names.
std::set<std::string> readAxes(const Reader& r, const YAML::Node& root, bool listed,
                               SweepFile& sweep) {
  const YAML::Node axes = r.child(root, "", "axes", true);
  if (!axes.IsSequence() || axes.size() == 0) r.fail("axes", "expected a non-empty list");
  std::set<std::string> names;
  for (size_t i = 0; i < axes.size(); ++i) {
    const std::string field = Reader::index("axes", i);
    const YAML::Node a = axes[i];
    r.checkKeys(a, field, {"name", "path", "values", "avatars"});
    SweepAxis axis;
    axis.name = r.text(r.child(a, field, "name", true), field + ".name");
    if (!names.insert(axis.name).second) r.fail(field + ".name", "'" + axis.name + "' given twice");
    if (bool(a["path"]) == bool(a["avatars"]))
      r.fail(field, "needs a path (with values) or avatars, one of them");
    if (a["path"]) {
      readPathAxis(r, a, field, sweep, listed, axis);
    } else {
      readAvatarAxis(r, a, field, listed, axis);
    }
    sweep.axes.push_back(std::move(axis));
  }
  return names;
}

/// metrics: table column -> JSON pointer into summary.json.
std::map<std::string, std::string> readMetrics(const Reader& r, const YAML::Node& m) {
  if (!m.IsMap()) r.fail("metrics", "expected a mapping of column names to JSON pointers");
  std::map<std::string, std::string> out;
  for (const auto& item : m) {
    const std::string name = r.key(item.first, "metrics");
    const std::string pointer = r.text(item.second, "metrics." + name);
    if (pointer.empty() || pointer[0] != '/')
      r.fail("metrics." + name, "'" + pointer + "' is not a JSON pointer (/key/...)");
    out[name] = pointer;
  }
  return out;
}

/// plots: each a metric against one of the axis `names`.
std::vector<SweepPlot> readPlots(const Reader& r, const YAML::Node& plots,
                                 const std::set<std::string>& names) {
  if (!plots.IsSequence()) r.fail("plots", "expected a list of {metric, against}");
  std::vector<SweepPlot> out;
  for (size_t i = 0; i < plots.size(); ++i) {
    const std::string field = Reader::index("plots", i);
    r.checkKeys(plots[i], field, {"metric", "against"});
    SweepPlot plot{r.text(r.child(plots[i], field, "metric", true), field + ".metric"),
                   r.text(r.child(plots[i], field, "against", true), field + ".against")};
    if (!names.count(plot.against))
      r.fail(field + ".against", "'" + plot.against + "' is not an axis");
    out.push_back(plot);
  }
  return out;
}

/// Appends `c` to `cases` as the next case id, refusing (as `field`) a case whose labels are those
/// of an earlier one; `seen` holds the earlier cases' labels.
void addCase(const Reader& r, std::set<std::string>& seen, const std::string& field, SweepCase c,
             std::vector<SweepCase>& cases) {
  std::string key;
  for (const std::string& l : c.labels) key += l + "\x1f";
  if (!seen.insert(key).second) r.fail(field, "a duplicate case (the same value on every axis)");
  c.id = caseId(cases.size());
  cases.push_back(c);
}

/// The product design's case `c`: each axis' value, the last axis varying fastest.
SweepCase productCase(const Reader& r, const SweepFile& sweep, size_t c) {
  YAML::Node scenario = YAML::Clone(sweep.base);
  std::vector<std::string> labels;
  std::vector<double> numbers;
  size_t rest = c;
  std::vector<size_t> pick(sweep.axes.size());
  for (size_t k = sweep.axes.size(); k-- > 0;) {
    const SweepAxis& a = sweep.axes[k];
    const size_t n = a.isAvatarAxis() ? a.avatars.size() : a.values.size();
    pick[k] = rest % n;
    rest /= n;
  }
  for (size_t k = 0; k < sweep.axes.size(); ++k) {
    const SweepAxis& a = sweep.axes[k];
    const std::string field = Reader::index("axes", k);
    if (a.isAvatarAxis()) {
      applyAvatar(r, scenario, *sweep.study_spec, a.avatars[pick[k]],
                  Reader::index(field + ".avatars", pick[k]));
      labels.push_back(a.avatars[pick[k]].label);
      numbers.push_back(a.avatars[pick[k]].body.stature_m);
    } else {
      setPath(scenario, splitPath(a.path), 0, a.values[pick[k]]);
      labels.push_back(sweepLabel(a.values[pick[k]]));
      numbers.push_back(numberOf(a.values[pick[k]]));
    }
  }
  return {"", labels, numbers, scenario};
}

/// Every case of the product design, in its order.
void addProductCases(const Reader& r, SweepFile& sweep) {
  std::set<std::string> seen;
  size_t total = 1;
  for (const SweepAxis& a : sweep.axes)
    total *= a.isAvatarAxis() ? a.avatars.size() : a.values.size();
  for (size_t c = 0; c < total; ++c)
    addCase(r, seen, "axes", productCase(r, sweep, c), sweep.cases);
}

/// One case of the list design (`field`: "cases[i]"): a value for every axis, by the axis' name.
SweepCase listedCase(const Reader& r, const SweepFile& sweep, const YAML::Node& item,
                     const std::string& field, const std::set<std::string>& names) {
  if (!item.IsMap()) r.fail(field, "expected a mapping of axis names to values");
  for (const auto& kv : item) {
    const std::string name = r.key(kv.first, field);
    if (!names.count(name)) r.fail(field + "." + name, "no axis has this name");
  }
  YAML::Node scenario = YAML::Clone(sweep.base);
  std::vector<std::string> labels;
  std::vector<double> numbers;
  for (const SweepAxis& a : sweep.axes) {
    const YAML::Node v = item[a.name];
    if (!v) r.fail(field, "gives no value for axis '" + a.name + "'");
    if (a.isAvatarAxis()) {
      const SweepAvatar avatar = readAvatar(r, v, field + "." + a.name);
      applyAvatar(r, scenario, *sweep.study_spec, avatar, field + "." + a.name);
      labels.push_back(avatar.label);
      numbers.push_back(avatar.body.stature_m);
    } else {
      setPath(scenario, splitPath(a.path), 0, v);
      labels.push_back(sweepLabel(v));
      numbers.push_back(numberOf(v));
    }
  }
  return {"", labels, numbers, scenario};
}

/// cases: every case of the list design, in the file's order.
void addListedCases(const Reader& r, const YAML::Node& cases, const std::set<std::string>& names,
                    SweepFile& sweep) {
  if (!cases.IsSequence() || cases.size() == 0) r.fail("cases", "expected a non-empty list");
  std::set<std::string> seen;
  for (size_t c = 0; c < cases.size(); ++c) {
    const std::string field = Reader::index("cases", c);
    addCase(r, seen, field, listedCase(r, sweep, cases[c], field, names), sweep.cases);
  }
}

}  // namespace

const std::vector<SweepStudy>& sweepStudies() {
  static const std::vector<SweepStudy> studies = {
      {"march", "person", "stature_m", "mass_kg", true, true},
      {"gait", "avatar", "stature", "mass", true, true},
      {"fitness-test", "person", "stature_m", "mass_kg", true, true},
      {"lever", "avatar", "", "", true, true},
      {"posture", "avatar", "stature", "mass", true, false},
      {"reach", "avatar", "stature", "mass", true, true},
      {"grasp", "avatar", "stature", "mass", true, false},
      {"simulate", "avatar", "stature", "mass", true, true},
      {"physiology", "person", "stature_m", "mass_kg", false, true},
  };
  return studies;
}

std::string sweepLabel(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

SweepFile readSweepFile(const std::string& path) {
  const YAML::Node root = loadSweepYaml(path);
  const Reader r(path);
  r.checkKeys(root, "",
              {"name", "study", "scenario", "axes", "design", "cases", "metrics", "plots"});
  SweepFile sweep;
  sweep.source = path;
  sweep.name =
      root["name"] ? r.text(root["name"], "name") : std::filesystem::path(path).stem().string();
  readStudy(r, root, sweep);
  readBaseScenario(r, root, path, sweep);
  const bool listed = readDesign(r, root);
  const std::set<std::string> names = readAxes(r, root, listed, sweep);
  if (YAML::Node m = root["metrics"]) sweep.metrics = readMetrics(r, m);
  if (YAML::Node plots = root["plots"]) sweep.plots = readPlots(r, plots, names);
  if (!listed) {
    addProductCases(r, sweep);
  } else {
    addListedCases(r, root["cases"], names, sweep);
  }
  return sweep;
}

}  // namespace dhsim::studies
