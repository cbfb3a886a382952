#include "studies/gait/gait_scenario.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/optimal_control/ipopt_solver.h"
#include "engine/optimal_control/reproducible_linear_algebra.h"
#include "models/avatar_description.h"
#include "models/joint_strength.h"
#include "physiology/joint_group.h"
#include "studies/common/content_hash.h"
#include "studies/common/scenario_fields.h"
#include "studies/gait/gait_code_digest.h"

namespace dhsim::studies {
namespace {

constexpr const char* kBuiltins = "walk, loaded-walk";

std::string gaitScenarioPath(const std::string& name) {
  return name == "walk" || name == "loaded-walk" ? builtinScenarioPath(name) : "";
}

const std::vector<std::string>& loadPlacements() {
  static const std::vector<std::string> names = {"backpack", "vest", "hands"};
  return names;
}

const std::vector<std::string>& gaitModels() {
  static const std::vector<std::string> names = {"full", "sagittal"};
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

const models::FieldRanges& gaitScenarioRanges() {
  static const models::FieldRanges ranges(
      "gait scenario (dhsim gait --scenario)",
      withSolverSection({
          {"speed", "m/s", 0.0, 6.0, "average forward speed, walking or running"},
          {"grade", "%", -45.0, 45.0, "ground grade, uphill positive"},
          {"terrain.stiffness", "N/m^2", 1e3, 1e9, "plane-strain modulus of the ground"},
          {"terrain.dissipation", "s/m", 0.0, 50.0, "Hunt-Crossley dissipation"},
          {"terrain.static_friction", "1", 0.0, 3.0, "static friction coefficient"},
          {"terrain.dynamic_friction", "1", 0.0, 3.0, "dynamic friction coefficient"},
          {"terrain.viscous_friction", "s/m", 0.0, 10.0, "viscous friction coefficient"},
          {"terrain.transition_velocity", "m/s", 1e-4, 10.0, "Stribeck transition velocity"},
          {"load.mass", "kg", 0.0, 100.0, "carried load"},
          {"strength_scale.*", "1", 0.01, 3.0,
           "strength of a joint group, x the person's unfatigued dynamic strength"},
          {"mesh.intervals", "1", 1, 200, "collocation intervals of the simulated stride part"},
          {"stride.min_duration", "s", 0.2, 5.0, "shortest stride"},
          {"stride.max_duration", "s", 0.2, 5.0, "longest stride"},
          {"goal.metabolic_weight", "kg m/J", 0.0, 1e6,
           "weight of the metabolic cost of transport"},
          {"goal.torque_rate_weight", "1", 0.0, 1e6, "weight of the torque-rate smoothness"},
          {"goal.maintenance_heat", "W/(N m)", 0.0, 100.0, "maintenance heat per joint torque"},
          {"goal.positive_work_efficiency", "1", 0.05, 1.0,
           "muscle efficiency of positive joint work"},
          {"goal.negative_work_efficiency", "1", 0.1, 5.0,
           "muscle efficiency of negative joint work (its magnitude)"},
          {"goal.age", "years", 10.0, 100.0, "age, for the basal rate"},
          {"goal.smooth_abs_epsilon", "W or N m", 1e-8, 10.0, "smoothing of the absolute values"},
          {"goal.residual_weight", "1/(N^2 s)", 1e-12, 1e12, "weight of the residual forces"},
          {"goal.max_joint_speed", "rad/s or m/s", 0.1, 100.0, "bound on every free DOF's speed"},
          {"goal.max_joint_acceleration", "rad/s^2 or m/s^2", 1.0, 1e5,
           "bound on every free DOF's acceleration"},
          {"verification.strides", "1", 1, 20, "strides replayed in the forward simulator"},
          {"verification.feedback_frequency", "Hz", 0.1, 20.0, "PD bandwidth of the replay"},
          {"verification.damping_ratio", "1", 0.05, 5.0, "PD damping ratio of the replay"},
      }));
  return ranges;
}

const std::vector<std::string>& gaitTerrainNames() {
  static const std::vector<std::string> names = {"hard", "soft"};
  return names;
}

engine::ContactOptions terrainContact(const std::string& name) {
  engine::ContactOptions c;  // hard: the predictive-gait values (system_options.h)
  c.feet = true;
  if (name == "hard") return c;
  if (name == "soft") {
    // Sand-like ground. Stiffness: a tenth of hard ground's modulus sinks a standing foot 4.6
    // times deeper (the Hertz indentation grows as E^(-2/3)): about 2 cm instead of 4 mm, the
    // centimetre sinkage of walking on dry sand (Lejeune et al. 1998, J Exp Biol 201:2071).
    // Dissipation: 2.5 times hard ground's, sand absorbing the work of each heel strike (walking
    // on sand takes 1.6-2.7 times the mechanical work of hard ground, Lejeune et al. 1998).
    // Friction: 0.55, tan of the internal friction angle of loose dry sand (about 29 deg), the
    // shear a sole can develop in it.
    c.stiffness_N_m2 = 1e5;
    c.dissipation_s_m = 5.0;
    c.static_friction = 0.55;
    c.dynamic_friction = 0.55;
    c.viscous_friction = 0.5;
    return c;
  }
  throw std::invalid_argument("unknown terrain '" + name + "' (expected " +
                              joined(gaitTerrainNames()) + " or a mapping of contact parameters)");
}

double pandolfTerrainFactor(const std::string& terrain) {
  return terrain == "soft" ? 2.1 : 1.0;
}

void checkGaitScenario(const GaitScenario& sc, const std::string& field_prefix) {
  const models::FieldRanges& ranges = gaitScenarioRanges();
  auto check = [&](const char* field, double value) {
    const std::string violation = ranges.violation(field, value);
    if (!violation.empty()) throw ScenarioError(field_prefix + field + " " + violation);
  };
  check("speed", sc.speed_m_s);
  check("grade", sc.grade_pct);
  check("load.mass", sc.load_kg);
  if (sc.speed_m_s <= 0.0)
    throw ScenarioError(field_prefix + "speed = " + ScenarioReader::format(sc.speed_m_s) +
                        ": must be positive");
  if (!contains(loadPlacements(), sc.load_placement))
    throw ScenarioError(field_prefix + "load.placement: '" + sc.load_placement +
                        "' is not a placement on the body (expected " + joined(loadPlacements()) +
                        ")");
  for (const auto& [group, scale] : sc.strength_scale)
    check(("strength_scale." + group).c_str(), scale);
  if (sc.min_stride_s >= sc.max_stride_s)
    throw ScenarioError(field_prefix +
                        "stride.min_duration = " + ScenarioReader::format(sc.min_stride_s) +
                        ": must be less than stride.max_duration");
}

std::string gaitSolutionKey(const GaitScenario& sc) {
  std::ostringstream os;
  os.precision(17);
  auto line = [&os](const char* key, const auto& value) { os << key << ": " << value << "\n"; };
  line("code", kGaitCodeDigest);
  line("ipopt", engine::ipoptVersion());
  line("blas", engine::blasKernels());
  const std::string avatar_file =
      sc.avatar.model_path.value_or(models::builtinAvatarPath(sc.avatar.hands));
  line("avatar_file", contentHash(fileBytes(avatar_file)));
  line("strength_file", contentHash(fileBytes(models::builtinJointStrengthPath())));
  if (sc.avatar.body) {
    line("sex", models::toString(sc.avatar.body->sex));
    line("stature_m", sc.avatar.body->stature_m);
    line("body_mass_kg", sc.avatar.body->mass_kg);
  }
  line("speed_m_s", sc.speed_m_s);
  line("grade_pct", sc.grade_pct);
  const engine::ContactOptions& c = sc.contact;
  line("contact", "");
  for (double v : {c.sphere_radius_m, c.stiffness_N_m2, c.dissipation_s_m, c.static_friction,
                   c.dynamic_friction, c.viscous_friction, c.transition_velocity_m_s})
    os << "  " << v << "\n";
  line("load_kg", sc.load_kg);
  line("load_placement", sc.load_placement);
  line("model", sc.model);
  for (const std::string& dof : sc.held_dofs) line("held", dof);
  for (const auto& [group, scale] : sc.strength_scale)
    os << "strength_scale." << group << ": " << scale << "\n";
  line("guess", sc.guess);
  line("intervals", sc.intervals);
  line("half_stride", sc.half_stride);
  line("min_stride_s", sc.min_stride_s);
  line("max_stride_s", sc.max_stride_s);
  for (double v :
       {sc.metabolic_weight, sc.torque_rate_weight, sc.maintenance_heat_W_Nm,
        sc.positive_work_efficiency, sc.negative_work_efficiency, sc.age_years,
        sc.smooth_abs_epsilon, sc.residual_weight, sc.max_joint_speed, sc.max_joint_acceleration})
    line("goal", v);
  line("residual_actuators", sc.residual_actuators);
  line("max_iterations", sc.solver.max_iterations);
  line("tolerance", sc.solver.tolerance);
  line("constraint_tolerance", sc.solver.constraint_tolerance);
  line("exact_hessian", sc.solver.exact_hessian);
  line("physical_scaling", sc.physical_scaling);
  for (const auto& [option, value] : sc.solver.ipopt_options)
    os << "ipopt." << option << ": " << value << "\n";
  return os.str();
}

GaitScenario loadGaitScenario(const std::string& path_or_name) {
  const std::string builtin = gaitScenarioPath(path_or_name);
  const std::string path = builtin.empty() ? path_or_name : builtin;
  const ScenarioReader r(path, &gaitScenarioRanges());
  const YAML::Node root = loadScenarioYaml(path, kBuiltins);
  r.checkKeys(root, "",
              {"name", "avatar", "speed", "grade", "terrain", "load", "model", "held",
               "strength_scale", "guess", "mesh", "stride", "goal", "verification", "solver"});
  GaitScenario sc;
  sc.source = path;
  sc.name =
      root["name"] ? r.text(root["name"], "name") : std::filesystem::path(path).stem().string();
  sc.avatar = readAvatarChoice(path, root["avatar"]);
  if (sc.avatar.model_path || sc.avatar.hands)
    r.fail("avatar", "the gait study uses the built-in 55-DOF model (no model file, no hands)");
  if (YAML::Node n = root["speed"]) sc.speed_m_s = r.positive(n, "speed");
  if (YAML::Node n = root["grade"]) sc.grade_pct = r.number(n, "grade");

  if (YAML::Node n = root["terrain"]) {
    if (n.IsScalar()) {
      sc.terrain = r.text(n, "terrain");
      try {
        sc.contact = terrainContact(sc.terrain);
      } catch (const std::invalid_argument& e) {
        r.fail("terrain", e.what());
      }
    } else {
      const ScenarioFields t(r, n, "terrain",
                             {"stiffness", "dissipation", "static_friction", "dynamic_friction",
                              "viscous_friction", "transition_velocity"});
      sc.terrain = "custom";
      t.positive("stiffness", sc.contact.stiffness_N_m2);
      t.nonNegative("dissipation", sc.contact.dissipation_s_m);
      t.nonNegative("static_friction", sc.contact.static_friction);
      t.nonNegative("dynamic_friction", sc.contact.dynamic_friction);
      t.nonNegative("viscous_friction", sc.contact.viscous_friction);
      t.positive("transition_velocity", sc.contact.transition_velocity_m_s);
    }
  }

  const ScenarioFields load(r, mapOrEmpty(root, "load"), "load", {"mass", "placement"});
  load.nonNegative("mass", sc.load_kg);
  load.text("placement", sc.load_placement);

  if (YAML::Node n = root["model"]) {
    sc.model = r.text(n, "model");
    if (!contains(gaitModels(), sc.model))
      r.fail("model", "'" + sc.model + "': expected " + joined(gaitModels()));
  }
  if (YAML::Node n = root["guess"]) {
    sc.guess = r.text(n, "guess");
    if (sc.guess != "sagittal" && sc.guess != "compass" && sc.guess != "arms-held")
      r.fail("guess", "'" + sc.guess + "': expected compass, arms-held or sagittal");
  }
  if (YAML::Node held = root["held"]) {
    if (!held.IsSequence()) r.fail("held", "expected a list of DOF names");
    for (size_t i = 0; i < held.size(); ++i)
      sc.held_dofs.push_back(r.text(held[i], ScenarioReader::index("held", i)));
  }

  if (YAML::Node scales = root["strength_scale"]) {
    if (!scales.IsMap()) r.fail("strength_scale", "expected a mapping joint group: scale");
    for (const auto& item : scales) {
      const std::string group = r.key(item.first, "strength_scale");
      try {
        physiology::parseJointGroup(group.c_str(), ("strength_scale." + group).c_str());
      } catch (const std::invalid_argument& e) {
        r.fail("strength_scale", e.what());
      }
      sc.strength_scale[group] =
          r.number(item.second, "strength_scale." + group, false, "strength_scale.*");
    }
  }

  const ScenarioFields mesh(r, mapOrEmpty(root, "mesh"), "mesh", {"intervals", "half_stride"});
  mesh.positiveInt("intervals", sc.intervals);
  mesh.flag("half_stride", sc.half_stride);

  const ScenarioFields stride(r, mapOrEmpty(root, "stride"), "stride",
                              {"min_duration", "max_duration"});
  stride.positive("min_duration", sc.min_stride_s);
  stride.positive("max_duration", sc.max_stride_s);

  const ScenarioFields goal(
      r, mapOrEmpty(root, "goal"), "goal",
      {"metabolic_weight", "torque_rate_weight", "maintenance_heat", "positive_work_efficiency",
       "negative_work_efficiency", "age", "smooth_abs_epsilon", "residual_actuators",
       "residual_weight", "max_joint_speed", "max_joint_acceleration"});
  goal.positive("metabolic_weight", sc.metabolic_weight);
  goal.nonNegative("torque_rate_weight", sc.torque_rate_weight);
  goal.nonNegative("maintenance_heat", sc.maintenance_heat_W_Nm);
  goal.positive("positive_work_efficiency", sc.positive_work_efficiency);
  goal.positive("negative_work_efficiency", sc.negative_work_efficiency);
  goal.positive("age", sc.age_years);
  goal.positive("smooth_abs_epsilon", sc.smooth_abs_epsilon);
  goal.flag("residual_actuators", sc.residual_actuators);
  goal.positive("residual_weight", sc.residual_weight);
  goal.positive("max_joint_speed", sc.max_joint_speed);
  goal.positive("max_joint_acceleration", sc.max_joint_acceleration);

  const ScenarioFields verification(r, mapOrEmpty(root, "verification"), "verification",
                                    {"strides", "feedback_frequency", "damping_ratio"});
  verification.positiveInt("strides", sc.verification_strides);
  verification.positive("feedback_frequency", sc.verification_frequency_hz);
  verification.positive("damping_ratio", sc.verification_damping_ratio);

  const ScenarioFields solver(r, mapOrEmpty(root, "solver"), "solver",
                              {"max_iterations", "tolerance", "constraint_tolerance", "max_wall_s",
                               "threads", "hessian", "scaling", "ipopt"});
  readScenarioSolver(solver, sc.solver);
  if (YAML::Node n = solver.get("scaling")) {
    const std::string scaling = r.text(n, "solver.scaling");
    if (scaling != "physical" && scaling != "ipopt")
      r.fail("solver.scaling", "= '" + scaling + "': expected physical or ipopt");
    sc.physical_scaling = scaling == "physical";
  }
  checkGaitScenario(sc, path + ": ");
  return sc;
}

}  // namespace dhsim::studies
