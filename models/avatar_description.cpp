#include "models/avatar_description.h"

#include "models/field_range.h"
#include "models/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <sstream>

namespace dhsim::models {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Reader = YamlReader<AvatarFileError>;

constexpr double kMaxNestedIncludes = 8;

void readUnits(const Reader& reader, const YAML::Node& root, AvatarDescription& out,
               double& angle_scale) {
  YAML::Node units = reader.child(root, "", "units", true);
  const std::string length =
      reader.text(reader.child(units, "units", "length", true), "units.length");
  const std::string mass = reader.text(reader.child(units, "units", "mass", true), "units.mass");
  const std::string angle = reader.text(reader.child(units, "units", "angle", true), "units.angle");
  if (length == "stature")
    out.length_unit = LengthUnit::Stature;
  else if (length == "m")
    out.length_unit = LengthUnit::Meter;
  else
    reader.fail("units.length", "'" + length + "': expected 'stature' or 'm'");
  if (mass == "body_mass")
    out.mass_unit = MassUnit::BodyMass;
  else if (mass == "kg")
    out.mass_unit = MassUnit::Kilogram;
  else
    reader.fail("units.mass", "'" + mass + "': expected 'body_mass' or 'kg'");
  if (angle == "deg")
    angle_scale = kPi / 180.0;
  else if (angle == "rad")
    angle_scale = 1.0;
  else
    reader.fail("units.angle", "'" + angle + "': expected 'deg' or 'rad'");
}

JointType parseJointType(const Reader& reader, const std::string& text, const std::string& field) {
  if (text == "revolute") return JointType::Revolute;
  if (text == "prismatic") return JointType::Prismatic;
  if (text == "fixed") return JointType::Fixed;
  reader.fail(field, "unknown joint type '" + text + "' (expected revolute, prismatic or fixed)");
}

/// An angle of the file (deg or rad as its units say), in rad, within the table's range in deg.
double readAngle(const Reader& reader, const YAML::Node& node, const std::string& field,
                 const std::string& range_field, double angle_scale) {
  const double value = reader.unrangedNumber(node, field);
  const double deg = value * angle_scale * 180.0 / kPi;
  const std::string violation = rangeViolation(avatarFileRanges().of(range_field), deg);
  if (!violation.empty())
    reader.failValue(angle_scale == 1.0 ? field + " (" + numberText(value) + " rad)" : field,
                     violation);
  return value * angle_scale;
}

DhRowDescription readRow(const Reader& reader, const YAML::Node& node, const std::string& field,
                         double angle_scale) {
  DhRowDescription row;
  row.name = reader.text(reader.child(node, field, "name", true), field + ".name");
  const std::string here = field + " (" + row.name + ")";
  reader.checkKeys(
      node, here,
      {"name", "type", "theta", "d", "a", "alpha", "lower", "upper", "neutral", "stiffness"});
  row.type = parseJointType(
      reader, reader.text(reader.child(node, here, "type", true), here + ".type"), here + ".type");
  auto child = [&](const char* key) { return reader.child(node, here, key, true); };
  auto key = [&](const char* k) { return Reader::join(here, k); };
  row.theta =
      readAngle(reader, child("theta"), key("theta"), "branches[].rows[].theta", angle_scale);
  row.d = reader.number(child("d"), key("d"), false, "branches[].rows[].d");
  row.a = reader.number(child("a"), key("a"), false, "branches[].rows[].a");
  row.alpha =
      readAngle(reader, child("alpha"), key("alpha"), "branches[].rows[].alpha", angle_scale);
  if (row.type == JointType::Fixed) return row;
  const bool revolute = row.type == JointType::Revolute;
  const double limit_scale = revolute ? angle_scale : 1.0;
  auto limit = [&](const char* k) {
    const std::string range =
        std::string("branches[].rows[].") + k + (revolute ? " (revolute)" : " (prismatic)");
    return revolute ? readAngle(reader, child(k), key(k), range, angle_scale)
                    : reader.number(child(k), key(k), true, range);
  };
  row.lower = limit("lower");
  row.upper = limit("upper");
  row.neutral = limit("neutral");
  row.stiffness =
      reader.number(child("stiffness"), key("stiffness"), false, "branches[].rows[].stiffness");
  std::ostringstream os;
  if (row.lower > row.upper) {
    os << "lower limit " << row.lower / limit_scale << " is above upper limit "
       << row.upper / limit_scale;
    reader.fail(here + ".lower", os.str());
  }
  if (row.neutral < row.lower || row.neutral > row.upper) {
    os << "neutral " << row.neutral / limit_scale << " lies outside [" << row.lower / limit_scale
       << ", " << row.upper / limit_scale << "]";
    reader.fail(here + ".neutral", os.str());
  }
  return row;
}

SegmentDescription readSegment(const Reader& reader, const YAML::Node& node,
                               const std::string& field) {
  SegmentDescription seg;
  seg.name = reader.text(reader.child(node, field, "name", true), field + ".name");
  const std::string here = field + " (" + seg.name + ")";
  reader.checkKeys(node, here,
                   {"name", "frame", "deleva", "share", "proximal", "distal", "mediolateral",
                    "inertia", "mass", "com", "radius"});
  auto key = [&](const char* k) { return Reader::join(here, k); };
  seg.frame = reader.text(reader.child(node, here, "frame", true), key("frame"));
  seg.proximal = reader.vector3(reader.child(node, here, "proximal", true), key("proximal"),
                                "segments[].proximal");
  seg.distal =
      reader.vector3(reader.child(node, here, "distal", true), key("distal"), "segments[].distal");
  if (YAML::Node deleva = reader.child(node, here, "deleva", false)) {
    seg.deleva = reader.text(deleva, key("deleva"));
    if (YAML::Node share = reader.child(node, here, "share", false)) {
      seg.share = reader.number(share, key("share"), false, "segments[].share");
      if (seg.share <= 0.0 || seg.share > 1.0) {
        std::ostringstream os;
        os << "= " << seg.share << ": must lie in (0, 1]";
        reader.fail(key("share"), os.str());
      }
    }
    YAML::Node inertia = reader.child(node, here, "inertia", false);
    if (inertia) {
      const std::string model = reader.text(inertia, key("inertia"));
      if (model != "cylinder") reader.fail(key("inertia"), "'" + model + "': expected 'cylinder'");
      seg.cylinder = true;
    } else {
      seg.mediolateral = reader.vector3(reader.child(node, here, "mediolateral", true),
                                        key("mediolateral"), "segments[].mediolateral");
    }
    if ((seg.distal - seg.proximal).norm() <= 0.0) reader.fail(key("distal"), "equals proximal");
    return seg;
  }
  seg.mass =
      reader.number(reader.child(node, here, "mass", true), key("mass"), false, "segments[].mass");
  if (seg.mass <= 0.0) {
    std::ostringstream os;
    os << "= " << seg.mass << ": must be positive";
    reader.fail(key("mass"), os.str());
  }
  seg.com = reader.vector3(reader.child(node, here, "com", true), key("com"), "segments[].com");
  YAML::Node inertia = reader.child(node, here, "inertia", true);
  if (!inertia.IsSequence() || inertia.size() != 6) {
    reader.fail(key("inertia"), "expected [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]");
  }
  double v[6];
  for (size_t i = 0; i < 6; ++i)
    v[i] = reader.number(inertia[i], Reader::index(key("inertia"), i), false, "segments[].inertia");
  seg.inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(seg.inertia);
  const Eigen::Vector3d p = eig.eigenvalues();
  const double tol = 1e-12 * std::max(1.0, p.cwiseAbs().maxCoeff());
  if (p.minCoeff() < -tol || p(0) + p(1) < p(2) - tol) {
    reader.fail(key("inertia"),
                "is not a physical inertia (principal moments must be >= 0 and "
                "satisfy the triangle inequality)");
  }
  seg.radius = reader.number(reader.child(node, here, "radius", true), key("radius"), false,
                             "segments[].radius");
  if (seg.radius <= 0.0) reader.fail(key("radius"), "must be positive");
  return seg;
}

/// Puts `path` on the include chain (the files that include it, outermost first); throws for an
/// include cycle or too deep a nesting.
void enterFile(const std::string& path, std::vector<std::string>& chain) {
  std::error_code ec;
  const std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
  for (size_t i = 0; i < chain.size(); ++i) {
    if (chain[i] != canonical) continue;
    std::string cycle;
    for (size_t k = i; k < chain.size(); ++k) cycle += chain[k] + " -> ";
    throw AvatarFileError(chain.back() + ": include: a cycle (" + cycle + canonical + ")");
  }
  if (chain.size() > kMaxNestedIncludes) {
    throw AvatarFileError(chain.back() + ": include: more than " +
                          std::to_string(static_cast<int>(kMaxNestedIncludes)) +
                          " files nested in one another");
  }
  chain.push_back(canonical);
}

YAML::Node loadAvatarYaml(const Reader& reader, const std::string& path) {
  YAML::Node root;
  try {
    root = loadYamlFile(path);
  } catch (const YAML::BadFile&) {
    throw AvatarFileError(path + ": cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw AvatarFileError(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) reader.fail("(top level)", "expected a mapping");
  return root;
}

void checkTopLevelKeys(const Reader& reader, const YAML::Node& root) {
  reader.checkKeys(
      root, "", {"format", "name", "units", "body", "include", "branches", "segments", "points"});
  if (YAML::Node format = reader.child(root, "", "format", false)) {
    const std::string f = reader.text(format, "format");
    if (f != "dhsim-avatar") reader.fail("format", "'" + f + "': expected 'dhsim-avatar'");
  }
}

/// The optional body of a file scaled to one.
void readBody(const Reader& reader, const YAML::Node& root, AvatarDescription& out) {
  if (YAML::Node body = reader.child(root, "", "body", false)) {
    BodyDimensions dims;
    try {
      dims.sex =
          parseSex(reader.text(reader.child(body, "body", "sex", true), "body.sex"), "body.sex");
    } catch (const std::invalid_argument& e) {
      reader.fail("body", e.what());
    }
    dims.stature_m = reader.number(reader.child(body, "body", "stature", true), "body.stature");
    dims.mass_kg = reader.number(reader.child(body, "body", "mass", true), "body.mass");
    try {
      validateBodyDimensions(dims);
    } catch (const std::invalid_argument& e) {
      reader.fail("body", e.what());
    }
    out.body = dims;
  }
}

void readBranches(const Reader& reader, const YAML::Node& root, double angle_scale,
                  AvatarDescription& out) {
  YAML::Node branches = reader.child(root, "", "branches", true);
  if (!branches.IsSequence()) reader.fail("branches", "expected a list");
  for (size_t b = 0; b < branches.size(); ++b) {
    const std::string field = Reader::index("branches", b);
    BranchDescription branch;
    branch.name = reader.text(reader.child(branches[b], field, "name", true), field + ".name");
    const std::string here = field + " (" + branch.name + ")";
    branch.parent = reader.text(reader.child(branches[b], here, "parent", true), here + ".parent");
    YAML::Node rows = reader.child(branches[b], here, "rows", true);
    if (!rows.IsSequence() || rows.size() == 0)
      reader.fail(here + ".rows", "expected a non-empty list");
    for (size_t r = 0; r < rows.size(); ++r) {
      branch.rows.push_back(
          readRow(reader, rows[r], Reader::index(here + ".rows", r), angle_scale));
    }
    out.branches.push_back(std::move(branch));
  }
}

/// Replaces the item of `list` with item's name, or appends item.
template <class List, class Item>
void replaceOrAdd(List& list, Item item) {
  for (auto& existing : list) {
    if (existing.name == item.name) {
      existing = std::move(item);
      return;
    }
  }
  list.push_back(std::move(item));
}

/// The file's segments, replacing those of an included file with the same name.
void readSegments(const Reader& reader, const YAML::Node& root, AvatarDescription& out) {
  if (YAML::Node segments = reader.child(root, "", "segments", false)) {
    if (!segments.IsSequence()) reader.fail("segments", "expected a list");
    std::set<std::string> here_names;
    for (size_t s = 0; s < segments.size(); ++s) {
      SegmentDescription seg = readSegment(reader, segments[s], Reader::index("segments", s));
      if (!here_names.insert(seg.name).second) {
        reader.fail(Reader::index("segments", s) + ".name", "duplicate name '" + seg.name + "'");
      }
      replaceOrAdd(out.segments, std::move(seg));
    }
  }
}

/// The file's points, replacing those of an included file with the same name.
void readPoints(const Reader& reader, const YAML::Node& root, AvatarDescription& out) {
  if (YAML::Node points = reader.child(root, "", "points", false)) {
    if (!points.IsSequence()) reader.fail("points", "expected a list");
    std::set<std::string> here_names;
    for (size_t p = 0; p < points.size(); ++p) {
      const std::string field = Reader::index("points", p);
      PointDescription point;
      point.name = reader.text(reader.child(points[p], field, "name", true), field + ".name");
      const std::string here = field + " (" + point.name + ")";
      point.frame = reader.text(reader.child(points[p], here, "frame", true), here + ".frame");
      point.position = reader.vector3(reader.child(points[p], here, "position", true),
                                      here + ".position", "points[].position");
      if (!here_names.insert(point.name).second) {
        reader.fail(field + ".name", "duplicate name '" + point.name + "'");
      }
      replaceOrAdd(out.points, std::move(point));
    }
  }
}

/// Reads `path` into `out`; `chain` holds the files that include it, outermost first.
void readFile(const std::string& path, AvatarDescription& out, std::vector<std::string>& chain) {
  enterFile(path, chain);
  Reader reader(path, &avatarFileRanges());
  const YAML::Node root = loadAvatarYaml(reader, path);
  checkTopLevelKeys(reader, root);
  AvatarDescription mine;
  double angle_scale = 1.0;
  readUnits(reader, root, mine, angle_scale);

  if (YAML::Node include = reader.child(root, "", "include", false)) {
    const std::filesystem::path base = std::filesystem::path(path).parent_path();
    const std::string included = (base / reader.text(include, "include")).string();
    readFile(included, out, chain);
    if (out.length_unit != mine.length_unit || out.mass_unit != mine.mass_unit) {
      reader.fail("units", "differ from those of the included file " + included);
    }
  } else {
    out.length_unit = mine.length_unit;
    out.mass_unit = mine.mass_unit;
  }
  out.source = path;

  readBody(reader, root, out);
  readBranches(reader, root, angle_scale, out);
  readSegments(reader, root, out);
  readPoints(reader, root, out);
  chain.pop_back();
}

}  // namespace

const FieldRanges& avatarFileRanges() {
  static const FieldRanges ranges(
      "avatar file (dhsim avatar --model, avatar: {model: FILE})",
      {
          {"body.stature", "m", kMinStature_m, kMaxStature_m, "stature of a scaled file's body"},
          {"body.mass", "kg", kMinMass_kg, kMaxMass_kg, "body mass of a scaled file's body"},
          {"branches[].rows[].theta", "deg", -360.0, 360.0,
           "DH joint angle offset (the same range in rad when units.angle is rad)"},
          {"branches[].rows[].d", "m or stature", -2.0, 2.0, "DH offset along the previous z"},
          {"branches[].rows[].a", "m or stature", -2.0, 2.0, "DH link length along x"},
          {"branches[].rows[].alpha", "deg", -360.0, 360.0, "DH link twist"},
          {"branches[].rows[].lower (revolute)", "deg", -360.0, 360.0, "lower joint limit", true},
          {"branches[].rows[].upper (revolute)", "deg", -360.0, 360.0, "upper joint limit", true},
          {"branches[].rows[].neutral (revolute)", "deg", -360.0, 360.0, "neutral joint angle"},
          {"branches[].rows[].lower (prismatic)", "m or stature", -10.0, 10.0, "lower joint limit",
           true},
          {"branches[].rows[].upper (prismatic)", "m or stature", -10.0, 10.0, "upper joint limit",
           true},
          {"branches[].rows[].neutral (prismatic)", "m or stature", -10.0, 10.0,
           "neutral joint value"},
          {"branches[].rows[].stiffness", "N m/rad or N/m", 0.0, 1e5,
           "passive stiffness toward the neutral"},
          {"segments[].share", "1", 1e-6, 1.0, "share of the de Leva segment's mass"},
          {"segments[].proximal", "m or stature", -2.0, 2.0, "proximal endpoint in the frame"},
          {"segments[].distal", "m or stature", -2.0, 2.0, "distal endpoint in the frame"},
          {"segments[].mediolateral", "1", -10.0, 10.0, "medio-lateral direction in the frame"},
          {"segments[].mass", "kg or body mass", 1e-6, 300.0, "mass of an explicit segment"},
          {"segments[].com", "m or stature", -2.0, 2.0, "centre of mass in the frame"},
          {"segments[].inertia", "kg m^2 (or body mass x stature^2)", -100.0, 100.0,
           "inertia about the centre of mass, frame axes"},
          {"segments[].radius", "m or stature", 1e-4, 1.0, "display radius"},
          {"points[].position", "m or stature", -2.0, 2.0, "position in the frame"},
      });
  return ranges;
}

const char* toString(JointType type) {
  switch (type) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Prismatic:
      return "prismatic";
    default:
      return "fixed";
  }
}

AvatarDescription loadAvatarDescription(const std::string& path) {
  AvatarDescription out;
  std::vector<std::string> chain;
  readFile(path, out, chain);
  if (out.length_unit == LengthUnit::Meter && out.mass_unit == MassUnit::Kilogram && !out.body) {
    throw AvatarFileError(path +
                          ": body: missing field (a file in m and kg must state the body "
                          "it describes: {sex, stature, mass})");
  }
  if ((out.length_unit == LengthUnit::Stature || out.mass_unit == MassUnit::BodyMass) && out.body) {
    throw AvatarFileError(path +
                          ": body: a generic file (units stature/body_mass) must not name "
                          "a body; give it when scaling");
  }
  return out;
}

std::string builtinAvatarPath(bool with_hands) {
  return std::string(DHSIM_MODELS_DIR) + (with_hands ? "/santos105_hands.yaml" : "/santos55.yaml");
}

}  // namespace dhsim::models
