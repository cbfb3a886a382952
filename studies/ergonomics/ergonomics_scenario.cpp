#include "studies/ergonomics/ergonomics_scenario.h"

#include <filesystem>

#include "models/avatar_scaling.h"
#include "models/yaml_reader.h"

namespace dhsim::studies {
namespace {

using Reader = models::YamlReader<ScenarioError>;
constexpr double kDegToRad = M_PI / 180.0;

std::vector<std::string> readNames(const Reader& r, const YAML::Node& node,
                                   const std::string& field) {
  if (!node.IsSequence()) r.fail(field, "expected a list of names");
  std::vector<std::string> out;
  for (size_t i = 0; i < node.size(); ++i) out.push_back(r.text(node[i], Reader::index(field, i)));
  return out;
}

/// seat: the seated posture's hip point (ground, m) and joint angles (deg).
void readSeat(const Reader& r, const YAML::Node& seat, SeatSpec& out) {
  r.checkKeys(seat, "seat",
              {"hip_point", "pelvis_tilt", "hip_flexion", "knee_flexion", "ankle_dorsiflexion"});
  if (seat["hip_point"]) out.hip_point_G_m = r.vector3(seat["hip_point"], "seat.hip_point");
  if (seat["pelvis_tilt"]) out.pelvis_tilt_deg = r.number(seat["pelvis_tilt"], "seat.pelvis_tilt");
  if (seat["hip_flexion"]) out.hip_flexion_deg = r.number(seat["hip_flexion"], "seat.hip_flexion");
  if (seat["knee_flexion"])
    out.knee_flexion_deg = r.number(seat["knee_flexion"], "seat.knee_flexion");
  if (seat["ankle_dorsiflexion"])
    out.ankle_dorsiflexion_deg = r.number(seat["ankle_dorsiflexion"], "seat.ankle_dorsiflexion");
}

/// locked: DOF -> value added to the neutral (deg, or m for a prismatic DOF).
std::map<std::string, double> readLocked(const Reader& r, const YAML::Node& locked) {
  if (!locked.IsMap()) r.fail("locked", "expected a mapping DOF: value");
  std::map<std::string, double> out;
  for (const auto& item : locked) {
    const std::string dof = r.key(item.first, "locked");
    out[dof] = r.number(item.second, "locked." + dof, false, "locked.*");
  }
  return out;
}

/// targets: each a point and its target position (ground, m).
std::vector<engine::PostureTarget> readTargets(const Reader& r, const YAML::Node& targets) {
  if (!targets.IsSequence()) r.fail("targets", "expected a list");
  std::vector<engine::PostureTarget> out;
  for (size_t i = 0; i < targets.size(); ++i) {
    const std::string f = Reader::index("targets", i);
    r.checkKeys(targets[i], f, {"point", "position"});
    out.push_back({r.text(r.child(targets[i], f, "point", true), f + ".point"),
                   r.vector3(r.child(targets[i], f, "position", true), f + ".position")});
  }
  return out;
}

/// directions: each an axis of a point's frame, the ground direction it must take and the
/// largest angle from it (deg in the file, rad here).
std::vector<engine::DirectionTarget> readDirections(const Reader& r, const YAML::Node& dirs) {
  if (!dirs.IsSequence()) r.fail("directions", "expected a list");
  std::vector<engine::DirectionTarget> out;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const std::string f = Reader::index("directions", i);
    r.checkKeys(dirs[i], f, {"point", "axis", "direction", "tolerance"});
    engine::DirectionTarget d;
    d.point = r.text(r.child(dirs[i], f, "point", true), f + ".point");
    d.axis_F = r.vector3(r.child(dirs[i], f, "axis", true), f + ".axis");
    d.direction_G = r.vector3(r.child(dirs[i], f, "direction", true), f + ".direction");
    if (dirs[i]["tolerance"])
      d.tolerance_rad = r.positive(dirs[i]["tolerance"], f + ".tolerance") * kDegToRad;
    out.push_back(d);
  }
  return out;
}

/// The objective: one named measure, or weights of the four (those not given 0).
void readObjective(const Reader& r, const YAML::Node& root, engine::MeasureWeights& out) {
  if (root["measure"] && root["weights"]) r.fail("weights", "give either measure or weights");
  if (root["measure"]) {
    try {
      out = measureWeights(r.text(root["measure"], "measure"), "measure");
    } catch (const std::invalid_argument& e) {
      r.fail("measure", e.what());
    }
  }
  if (YAML::Node w = root["weights"]) {
    r.checkKeys(w, "weights", {"discomfort", "displacement", "effort", "potential"});
    out = {0.0, 0.0, 0.0, 0.0};
    if (w["displacement"]) out.displacement = r.number(w["displacement"], "weights.displacement");
    if (w["discomfort"]) out.discomfort = r.number(w["discomfort"], "weights.discomfort");
    if (w["effort"]) out.effort = r.number(w["effort"], "weights.effort");
    if (w["potential"]) out.potential = r.number(w["potential"], "weights.potential");
  }
}

/// floor: its height (ground, m) and the points kept above it.
void readFloor(const Reader& r, const YAML::Node& floor, ErgonomicsScenario& sc) {
  r.checkKeys(floor, "floor", {"z", "points"});
  if (floor["z"]) sc.floor_z_m = r.number(floor["z"], "floor.z");
  if (floor["points"]) sc.above_floor = readNames(r, floor["points"], "floor.points");
}

/// obstacles: boxes (ground, m), each with the points kept out of it.
std::vector<engine::ObstacleBox> readObstacles(const Reader& r, const YAML::Node& obstacles) {
  if (!obstacles.IsSequence()) r.fail("obstacles", "expected a list");
  std::vector<engine::ObstacleBox> out;
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const std::string f = Reader::index("obstacles", i);
    r.checkKeys(obstacles[i], f, {"name", "lower", "upper", "points"});
    engine::ObstacleBox b;
    b.name = obstacles[i]["name"] ? r.text(obstacles[i]["name"], f + ".name") : f;
    b.lower_G_m = r.vector3(r.child(obstacles[i], f, "lower", true), f + ".lower");
    b.upper_G_m = r.vector3(r.child(obstacles[i], f, "upper", true), f + ".upper");
    if (!((b.upper_G_m - b.lower_G_m).array() > 0.0).all())
      r.fail(f, "empty or inverted box: every lower corner coordinate must be below upper");
    b.points = readNames(r, r.child(obstacles[i], f, "points", true), f + ".points");
    out.push_back(b);
  }
  return out;
}

/// reach.resolution into `spec`, refusing more than kMaxZonePoints grid points and a box (already
/// read) that is empty or inverted along an axis of more than one point.
void readReachGrid(const Reader& r, const YAML::Node& reach, ReachSpec& spec) {
  const YAML::Node res = r.child(reach, "reach", "resolution", true);
  if (!res.IsSequence() || res.size() != 3) r.fail("reach.resolution", "expected [nx, ny, nz]");
  for (int a = 0; a < 3; ++a) {
    spec.resolution[a] = r.integer(res[a], Reader::index("reach.resolution", a));
  }
  const long points =
      static_cast<long>(spec.resolution[0]) * spec.resolution[1] * spec.resolution[2];
  if (points > kMaxZonePoints)
    r.fail("reach.resolution", "makes " + std::to_string(points) + " grid points, more than " +
                                   std::to_string(kMaxZonePoints));
  for (int a = 0; a < 3; ++a) {
    const bool flat = spec.resolution[a] == 1;
    if (!(spec.upper_G_m[a] > spec.lower_G_m[a]) &&
        !(flat && spec.upper_G_m[a] == spec.lower_G_m[a]))
      r.fail("reach", "empty or inverted box along axis " + std::string(1, "xyz"[a]) + ": lower " +
                          Reader::format(spec.lower_G_m[a]) + ", upper " +
                          Reader::format(spec.upper_G_m[a]));
  }
}

/// reach: the end-effector, the grid's box (ground, m) and resolution, the measures graded and
/// the worker processes.
ReachSpec readReach(const Reader& r, const YAML::Node& reach) {
  r.checkKeys(reach, "reach", {"point", "lower", "upper", "resolution", "measures", "threads"});
  ReachSpec spec;
  spec.point = r.text(r.child(reach, "reach", "point", true), "reach.point");
  spec.lower_G_m = r.vector3(r.child(reach, "reach", "lower", true), "reach.lower");
  spec.upper_G_m = r.vector3(r.child(reach, "reach", "upper", true), "reach.upper");
  readReachGrid(r, reach, spec);
  if (reach["measures"]) {
    spec.measures = readNames(r, reach["measures"], "reach.measures");
    for (size_t i = 0; i < spec.measures.size(); ++i) {
      try {
        measureWeights(spec.measures[i], "reach.measures");
      } catch (const std::invalid_argument& e) {
        r.fail(Reader::index("reach.measures", i), e.what());
      }
    }
  }
  if (reach["threads"]) {
    spec.threads = r.integer(reach["threads"], "reach.threads");
  }
  return spec;
}

/// grasp: the contacts (a point and the object's force on the hand, ground, N) and the share of
/// strength (%) above which a joint is flagged.
GraspSpec readGrasp(const Reader& r, const YAML::Node& grasp) {
  r.checkKeys(grasp, "grasp", {"contacts", "threshold"});
  GraspSpec spec;
  const YAML::Node contacts = r.child(grasp, "grasp", "contacts", true);
  if (!contacts.IsSequence() || contacts.size() == 0)
    r.fail("grasp.contacts", "expected a non-empty list");
  for (size_t i = 0; i < contacts.size(); ++i) {
    const std::string f = Reader::index("grasp.contacts", i);
    r.checkKeys(contacts[i], f, {"point", "force"});
    spec.contacts.push_back({r.text(r.child(contacts[i], f, "point", true), f + ".point"),
                             r.vector3(r.child(contacts[i], f, "force", true), f + ".force")});
  }
  if (grasp["threshold"]) spec.threshold_pct = r.positive(grasp["threshold"], "grasp.threshold");
  return spec;
}

}  // namespace

const models::FieldRanges& ergonomicsScenarioRanges() {
  static const models::FieldRanges ranges(
      "ergonomics scenario (dhsim posture / reach / grasp --scenario)",
      {
          {"seat.hip_point", "m", -5.0, 5.0, "hip point of the seated operator, ground"},
          {"seat.pelvis_tilt", "deg", -90.0, 90.0, "seated pelvis tilt"},
          {"seat.hip_flexion", "deg", -90.0, 180.0, "seated hip flexion"},
          {"seat.knee_flexion", "deg", -30.0, 180.0, "seated knee flexion"},
          {"seat.ankle_dorsiflexion", "deg", -90.0, 90.0, "seated ankle dorsiflexion"},
          {"locked.*", "deg (revolute), m (prismatic)", -1000.0, 1000.0,
           "value of a held DOF added to the neutral"},
          {"targets[].position", "m", -10.0, 10.0, "target of a point, ground"},
          {"directions[].axis", "1", -10.0, 10.0, "axis of the point's frame (normalized)"},
          {"directions[].direction", "1", -10.0, 10.0,
           "direction the axis must take, ground (normalized)"},
          {"directions[].tolerance", "deg", 1e-3, 180.0, "largest angle from the direction"},
          {"weights.*", "1", 0.0, 1e6, "weight of one measure in the objective"},
          {"floor.z", "m", -10.0, 10.0, "height of the floor, ground"},
          {"obstacles[].lower", "m", -100.0, 100.0, "lower corner of an obstacle box, ground"},
          {"obstacles[].upper", "m", -100.0, 100.0, "upper corner of an obstacle box, ground"},
          {"reach.lower", "m", -10.0, 10.0, "lower corner of the reach grid, ground"},
          {"reach.upper", "m", -10.0, 10.0, "upper corner of the reach grid, ground"},
          {"reach.resolution", "1", 1, 200,
           "grid points along each axis (at most 1e6 points in all)"},
          {"reach.threads", "1", 1, 64, "worker processes"},
          {"grasp.contacts[].force", "N", -1e4, 1e4, "force of the object on the hand, ground"},
          {"grasp.threshold", "%", 0.1, 1000.0, "share of strength above which a joint is flagged"},
      });
  return ranges;
}

engine::MeasureWeights measureWeights(const std::string& measure, const std::string& field) {
  if (measure == "discomfort") return {0.0, 1.0, 0.0, 0.0};
  if (measure == "displacement") return {1.0, 0.0, 0.0, 0.0};
  if (measure == "effort") return {0.0, 0.0, 1.0, 0.0};
  if (measure == "potential") return {0.0, 0.0, 0.0, 1.0};
  throw std::invalid_argument(field + " = '" + measure +
                              "': expected discomfort, displacement, effort or potential");
}

ErgonomicsScenario loadErgonomicsScenario(const std::string& path_or_name) {
  const std::string builtin = builtinScenarioPath(path_or_name);
  const std::string path = builtin.empty() ? path_or_name : builtin;
  Reader r(path, &ergonomicsScenarioRanges());
  const YAML::Node root = loadScenarioYaml(path, "cab, cab-reach, lever-grasp");
  r.checkKeys(root, "",
              {"name", "avatar", "seated", "seat", "locked", "targets", "directions", "measure",
               "weights", "floor", "obstacles", "reach", "grasp"});
  ErgonomicsScenario sc;
  sc.source = path;
  sc.name =
      root["name"] ? r.text(root["name"], "name") : std::filesystem::path(path).stem().string();
  sc.avatar = readAvatarChoice(path, root["avatar"]);
  if (root["seated"]) sc.seated = r.boolean(root["seated"], "seated");
  if (YAML::Node seat = root["seat"]) readSeat(r, seat, sc.seat);
  if (YAML::Node locked = root["locked"]) sc.locked = readLocked(r, locked);
  if (YAML::Node targets = root["targets"]) sc.targets = readTargets(r, targets);
  if (YAML::Node dirs = root["directions"]) sc.directions = readDirections(r, dirs);
  readObjective(r, root, sc.weights);
  if (YAML::Node floor = root["floor"]) readFloor(r, floor, sc);
  if (YAML::Node obstacles = root["obstacles"]) sc.obstacles = readObstacles(r, obstacles);
  if (YAML::Node reach = root["reach"]) sc.reach = readReach(r, reach);
  if (YAML::Node grasp = root["grasp"]) sc.grasp = readGrasp(r, grasp);
  return sc;
}

engine::PostureProblem operatorProblem(const models::AvatarModel& model, bool seated,
                                       const SeatSpec& seat,
                                       const std::map<std::string, double>& locked) {
  engine::PostureProblem p;
  std::map<std::string, double> seat_deg;
  if (seated) {
    seat_deg = {{"pelvis_tilt", seat.pelvis_tilt_deg},
                {"hip_flexion_r", seat.hip_flexion_deg},
                {"hip_flexion_l", seat.hip_flexion_deg},
                {"knee_flexion_r", seat.knee_flexion_deg},
                {"knee_flexion_l", seat.knee_flexion_deg},
                {"ankle_dorsiflexion_r", seat.ankle_dorsiflexion_deg},
                {"ankle_dorsiflexion_l", seat.ankle_dorsiflexion_deg}};
  }
  for (int k = 0; k < model.numDofs(); ++k) {
    const models::DhFrame& f = model.dof(k);
    const std::string& branch = model.branches()[f.branch].name;
    if (branch != "global" && branch.rfind("leg_", 0) != 0) continue;
    double value = f.neutral;
    if (seated) {
      if (f.name == "pelvis_tx") value = seat.hip_point_G_m.x();
      if (f.name == "pelvis_ty") value = seat.hip_point_G_m.y();
      if (f.name == "pelvis_tz") value = seat.hip_point_G_m.z();
      if (auto it = seat_deg.find(f.name); it != seat_deg.end()) value = it->second * kDegToRad;
    }
    if (value < f.lower || value > f.upper) {
      throw std::invalid_argument("seat: " + f.name + " = " + std::to_string(value) +
                                  " lies outside its limits [" + std::to_string(f.lower) + ", " +
                                  std::to_string(f.upper) + "]");
    }
    p.locked_dofs[f.name] = value;
  }
  for (const auto& [name, value] : locked) {
    const int frame = model.findFrame(name);
    if (frame < 0 || model.frames()[frame].dof < 0)
      throw std::invalid_argument("locked." + name + ": unknown DOF of " + model.source());
    const bool revolute = model.frames()[frame].type == models::JointType::Revolute;
    p.locked_dofs[name] = revolute ? value * kDegToRad : value;
  }
  return p;
}

engine::PostureProblem scenarioProblem(const models::AvatarModel& model,
                                       const ErgonomicsScenario& sc) {
  engine::PostureProblem p = operatorProblem(model, sc.seated, sc.seat, sc.locked);
  p.targets = sc.targets;
  p.directions = sc.directions;
  p.above_floor = sc.above_floor;
  p.floor_z_m = sc.floor_z_m;
  p.obstacles = sc.obstacles;
  p.weights = sc.weights;
  return p;
}

}  // namespace dhsim::studies
