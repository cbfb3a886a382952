#include "studies/simulate/simulation_scenario.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "models/yaml_reader.h"
#include "studies/common/scenario_fields.h"

namespace dhsim::studies {
namespace {

using Reader = models::YamlReader<ScenarioError>;

/// contact: which spheres touch the ground and the smooth Hunt-Crossley contact's parameters.
void readContact(const Reader& r, const YAML::Node& node, engine::ContactOptions& c) {
  const ScenarioFields contact(
      r, node, "contact",
      {"feet", "hands", "knees", "elbows", "sphere_radius", "stiffness", "dissipation",
       "static_friction", "dynamic_friction", "viscous_friction", "transition_velocity"});
  contact.flag("feet", c.feet);
  contact.flag("hands", c.hands);
  contact.flag("knees", c.knees);
  contact.flag("elbows", c.elbows);
  contact.positive("sphere_radius", c.sphere_radius_m);
  contact.positive("stiffness", c.stiffness_N_m2);
  contact.nonNegative("dissipation", c.dissipation_s_m);
  contact.nonNegative("static_friction", c.static_friction);
  contact.nonNegative("dynamic_friction", c.dynamic_friction);
  contact.nonNegative("viscous_friction", c.viscous_friction);
  contact.positive("transition_velocity", c.transition_velocity_m_s);
}

/// passive: the joints' stops, passive damping and stiffness.
void readPassive(const Reader& r, const YAML::Node& node, engine::PassiveJointOptions& p) {
  const ScenarioFields passive(r, node, "passive",
                               {"enabled", "stop_frequency", "stop_width", "damping_frequency",
                                "damping_ratio", "stiffness"});
  passive.flag("enabled", p.enabled);
  passive.flag("stiffness", p.stiffness);
  passive.positive("stop_frequency", p.stop_frequency_hz);
  passive.positive("stop_width", p.stop_width_rad);
  passive.positive("damping_frequency", p.damping_frequency_hz);
  passive.nonNegative("damping_ratio", p.damping_ratio);
}

std::map<std::string, double> readValues(const Reader& r, const YAML::Node& node,
                                         const std::string& field) {
  if (!node.IsMap()) r.fail(field, "expected a mapping DOF: value");
  std::map<std::string, double> out;
  for (const auto& item : node) {
    const std::string dof = r.key(item.first, field);
    out[dof] = r.number(item.second, field + "." + dof, false, field + ".*");
  }
  return out;
}

/// equipment: rigid items, each a mass (kg) on a segment with its centre of mass at a point plus
/// an offset (ground axes, m) and the edges of its uniform box (m).
std::vector<EquipmentSpec> readEquipment(const Reader& r, const YAML::Node& eq) {
  if (!eq.IsSequence()) r.fail("equipment", "expected a list");
  std::vector<EquipmentSpec> out;
  for (size_t i = 0; i < eq.size(); ++i) {
    const std::string field = Reader::index("equipment", i);
    r.checkKeys(eq[i], field, {"name", "segment", "mass", "point", "offset", "size"});
    EquipmentSpec e;
    e.name = r.text(r.child(eq[i], field, "name", true), field + ".name");
    e.segment = r.text(r.child(eq[i], field, "segment", true), field + ".segment");
    e.mass_kg = r.positive(r.child(eq[i], field, "mass", true), field + ".mass");
    e.point = r.text(r.child(eq[i], field, "point", true), field + ".point");
    if (YAML::Node o = r.child(eq[i], field, "offset", false))
      e.offset_m = r.vector3(o, field + ".offset");
    if (YAML::Node s = r.child(eq[i], field, "size", false)) {
      e.size_m = r.vector3(s, field + ".size");
      if ((e.size_m.array() < 0.0).any()) r.fail(field + ".size", "must not be negative");
    }
    out.push_back(e);
  }
  return out;
}

/// The times (s, increasing) of a time-varying load into `load.time_s`.
void readLoadTimes(const Reader& r, const YAML::Node& time, const std::string& field,
                   LoadSpec& load) {
  if (!time.IsSequence() || time.size() == 0)
    r.fail(field + ".time", "expected a non-empty list of times, s");
  for (size_t k = 0; k < time.size(); ++k) {
    const double t = r.number(time[k], Reader::index(field + ".time", k));
    if (k > 0 && t <= load.time_s.back())
      r.fail(Reader::index(field + ".time", k), "times must increase");
    load.time_s.push_back(t);
  }
}

/// One [x, y, z] (ground axes) per time of a time-varying load (`name`: force or moment), or
/// zeros when `node` is absent.
void readLoadSeries(const Reader& r, const YAML::Node& node, const std::string& field,
                    const std::string& name, size_t times, std::vector<Eigen::Vector3d>& out) {
  if (!node) {
    out.assign(times, Eigen::Vector3d::Zero());
    return;
  }
  if (!node.IsSequence() || node.size() != times) {
    r.fail(field + "." + name, "expected one [x, y, z] per time (" + std::to_string(times) + ")");
  }
  for (size_t k = 0; k < node.size(); ++k)
    out.push_back(r.vector3(node[k], Reader::index(field + "." + name, k)));
}

/// One load (`field`: "loads[i]"): a force (N) and a moment (N m) at a point, ground axes,
/// constant or sampled at times.
LoadSpec readLoad(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.checkKeys(node, field, {"point", "time", "force", "moment"});
  LoadSpec load;
  load.point = r.text(r.child(node, field, "point", true), field + ".point");
  const YAML::Node time = r.child(node, field, "time", false);
  const YAML::Node force = r.child(node, field, "force", false);
  const YAML::Node moment = r.child(node, field, "moment", false);
  if (!force && !moment) r.fail(field, "needs a force or a moment");
  if (!time) {
    load.force_G_N.push_back(force ? r.vector3(force, field + ".force") : Eigen::Vector3d::Zero());
    load.moment_G_Nm.push_back(moment ? r.vector3(moment, field + ".moment")
                                      : Eigen::Vector3d::Zero());
  } else {
    readLoadTimes(r, time, field, load);
    readLoadSeries(r, force, field, "force", load.time_s.size(), load.force_G_N);
    readLoadSeries(r, moment, field, "moment", load.time_s.size(), load.moment_G_Nm);
  }
  return load;
}

std::vector<LoadSpec> readLoads(const Reader& r, const YAML::Node& loads) {
  if (!loads.IsSequence()) r.fail("loads", "expected a list");
  std::vector<LoadSpec> out;
  for (size_t i = 0; i < loads.size(); ++i)
    out.push_back(readLoad(r, loads[i], Reader::index("loads", i)));
  return out;
}

/// initial: the pelvis' height offset (m), the posture and speeds (file units: deg or m, deg/s
/// or m/s) and whether the posture may lie beyond the joint limits.
void readInitial(const Reader& r, const YAML::Node& init, SimulationScenario& sc) {
  r.checkKeys(init, "initial", {"height_offset", "posture", "speeds", "beyond_limits"});
  if (YAML::Node b = r.child(init, "initial", "beyond_limits", false))
    sc.beyond_limits = r.boolean(b, "initial.beyond_limits");
  if (YAML::Node h = r.child(init, "initial", "height_offset", false))
    sc.height_offset_m = r.number(h, "initial.height_offset");
  if (YAML::Node p = r.child(init, "initial", "posture", false))
    sc.posture = readValues(r, p, "initial.posture");
  if (YAML::Node s = r.child(init, "initial", "speeds", false))
    sc.speeds = readValues(r, s, "initial.speeds");
}

/// controller: its type, its .sto file (relative to the scenario at `path`; needed by
/// torque_playback and tracking) and the PD's frequency (Hz), damping ratio and support gain.
void readController(const Reader& r, const YAML::Node& c, const std::string& path,
                    ControllerSpec& spec) {
  const ScenarioFields controller(r, c, "controller",
                                  {"type", "file", "frequency", "damping_ratio", "support_gain"});
  spec.type = r.text(controller.get("type", true), "controller.type");
  if (spec.type != "none" && spec.type != "posture_hold" && spec.type != "torque_playback" &&
      spec.type != "tracking") {
    r.fail("controller.type",
           "'" + spec.type + "': expected none, posture_hold, torque_playback or tracking");
  }
  if (YAML::Node f = controller.get("file")) {
    spec.file = r.text(f, "controller.file");
    const std::filesystem::path p(spec.file);
    if (p.is_relative()) spec.file = (std::filesystem::path(path).parent_path() / p).string();
  }
  if ((spec.type == "torque_playback" || spec.type == "tracking") && spec.file.empty()) {
    r.fail("controller.file", "missing field (" + spec.type + " needs a .sto file)");
  }
  controller.positive("frequency", spec.frequency_hz);
  controller.positive("damping_ratio", spec.damping_ratio);
  controller.nonNegative("support_gain", spec.support_gain);
}

/// simulation: duration (s), integrator and its accuracy and steps (s), report interval (s) and
/// the ends of a run (fall height, m; saturation time, s).
void readSimulation(const Reader& r, const YAML::Node& node, engine::SimulationOptions& o) {
  const ScenarioFields simulation(r, node, "simulation",
                                  {"duration", "integrator", "accuracy", "fixed_step", "max_step",
                                   "report_interval", "fall_height", "saturation_limit"});
  simulation.positive("duration", o.duration_s);
  if (YAML::Node n = simulation.get("integrator")) {
    try {
      o.integrator = engine::parseIntegratorKind(r.text(n, simulation.field("integrator")),
                                                 simulation.field("integrator"));
    } catch (const std::invalid_argument& e) {
      r.fail(simulation.field("integrator"), e.what());
    }
  }
  simulation.positive("accuracy", o.accuracy);
  simulation.positive("fixed_step", o.fixed_step_s);
  simulation.positive("max_step", o.max_step_s);
  simulation.positive("report_interval", o.report_interval_s);
  simulation.number("fall_height", o.fall_height_m);
  simulation.positive("saturation_limit", o.saturation_limit_s);
}

/// Refuses a run that would report more than kMaxReportedStates states or take more than
/// kMaxFixedSteps fixed steps, before it starts.
void checkRunSize(const Reader& r, const engine::SimulationOptions& o) {
  const double reports = o.duration_s / o.report_interval_s;
  if (reports > kMaxReportedStates) {
    r.fail("simulation.report_interval",
           "= " + Reader::format(o.report_interval_s) + " s over duration " +
               Reader::format(o.duration_s) + " s makes " + Reader::format(reports) +
               " reported states, more than " + Reader::format(kMaxReportedStates));
  }
  const double steps = o.duration_s / o.fixed_step_s;
  if (o.integrator == engine::IntegratorKind::SemiExplicitEuler && steps > kMaxFixedSteps) {
    r.fail("simulation.fixed_step", "= " + Reader::format(o.fixed_step_s) + " s over duration " +
                                        Reader::format(o.duration_s) + " s makes " +
                                        Reader::format(steps) + " steps, more than " +
                                        Reader::format(kMaxFixedSteps));
  }
}

}  // namespace

const models::FieldRanges& simulationScenarioRanges() {
  static const models::FieldRanges ranges(
      "forward-simulation scenario (dhsim simulate --scenario)",
      {
          {"equipment[].mass", "kg", 0.01, 200.0, "mass of a rigid item"},
          {"equipment[].offset", "m", -2.0, 2.0, "item's centre of mass from its point"},
          {"equipment[].size", "m", 0.0, 2.0, "edges of the item's uniform box"},
          {"loads[].time", "s", 0.0, 86400.0, "sample times of a time-varying load"},
          {"loads[].force", "N", -1e5, 1e5, "force at the point, ground axes"},
          {"loads[].moment", "N m", -1e4, 1e4, "moment on the point's segment, ground axes"},
          {"contact.sphere_radius", "m", 1e-3, 0.2, "radius of each contact sphere"},
          {"contact.stiffness", "N/m^2", 1e3, 1e10, "plane-strain modulus of the contact"},
          {"contact.dissipation", "s/m", 0.0, 100.0, "Hunt-Crossley dissipation"},
          {"contact.static_friction", "1", 0.0, 5.0, "static friction coefficient"},
          {"contact.dynamic_friction", "1", 0.0, 5.0, "dynamic friction coefficient"},
          {"contact.viscous_friction", "s/m", 0.0, 100.0, "viscous friction coefficient"},
          {"contact.transition_velocity", "m/s", 1e-5, 1.0,
           "slip speed at which friction is fully developed"},
          {"passive.stop_frequency", "Hz", 0.1, 1000.0, "natural frequency of the joint stops"},
          {"passive.stop_width", "rad", 1e-4, 1.0,
           "width of the stops' rise (m for prismatic joints)"},
          {"passive.damping_frequency", "Hz", 0.01, 1000.0, "frequency of the passive damping"},
          {"passive.damping_ratio", "1", 0.0, 100.0, "damping ratio of the passive joints"},
          {"initial.height_offset", "m", -1.0, 2.0, "pelvis raised above the standing posture"},
          {"initial.posture.*", "deg (revolute), m (prismatic)", -1000.0, 1000.0,
           "initial joint value added to the neutral (also within the joint's limits unless "
           "initial.beyond_limits)"},
          {"initial.speeds.*", "deg/s (revolute), m/s (prismatic)", -1e4, 1e4,
           "initial joint speed"},
          {"controller.frequency", "Hz", 0.01, 100.0, "closed-loop natural frequency of the PD"},
          {"controller.damping_ratio", "1", 0.01, 100.0, "closed-loop damping ratio of the PD"},
          {"controller.support_gain", "1", 0.0, 100.0,
           "gain multiplier of the joints that carry the body"},
          {"simulation.duration", "s", 1e-3, 86400.0, "simulated time"},
          {"simulation.accuracy", "1", 1e-10, 0.1, "relative accuracy of the integrator"},
          {"simulation.fixed_step", "s", 1e-7, 0.1,
           "step of semi-explicit-euler (at most 1e8 steps in all)"},
          {"simulation.max_step", "s", 1e-7, 10.0, "largest step of the error-controlled ones"},
          {"simulation.report_interval", "s", 1e-5, 60.0,
           "time between reported states (at most 1e6 reports in all)"},
          {"simulation.fall_height", "m", -10.0, 3.0,
           "the run ends when the hip point falls below this height"},
          {"simulation.saturation_limit", "s", 1e-3, 1e6,
           "the run ends when an actuator has been saturated this long"},
      });
  return ranges;
}

Eigen::Vector3d LoadSpec::at(const std::vector<double>& time_s,
                             const std::vector<Eigen::Vector3d>& values, double t) {
  if (time_s.empty() || t <= time_s.front()) return values.front();
  if (t >= time_s.back()) return values.back();
  const size_t hi =
      static_cast<size_t>(std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin());
  const double s = (t - time_s[hi - 1]) / (time_s[hi] - time_s[hi - 1]);
  return (1.0 - s) * values[hi - 1] + s * values[hi];
}

SimulationScenario loadScenario(const std::string& path_or_name) {
  const std::string builtin = builtinScenarioPath(path_or_name);
  const std::string path = builtin.empty() ? path_or_name : builtin;
  Reader r(path, &simulationScenarioRanges());
  const YAML::Node root = loadScenarioYaml(path, "stand, drop");
  r.checkKeys(root, "",
              {"name", "avatar", "equipment", "loads", "contact", "passive", "initial",
               "controller", "simulation"});
  SimulationScenario sc;
  sc.source = path;
  sc.name =
      root["name"] ? r.text(root["name"], "name") : std::filesystem::path(path).stem().string();
  sc.avatar = readAvatarChoice(path, root["avatar"]);
  if (YAML::Node eq = r.child(root, "", "equipment", false)) sc.equipment = readEquipment(r, eq);
  if (YAML::Node loads = r.child(root, "", "loads", false)) sc.loads = readLoads(r, loads);
  if (YAML::Node c = r.child(root, "", "contact", false)) readContact(r, c, sc.contact);
  if (YAML::Node p = r.child(root, "", "passive", false)) readPassive(r, p, sc.passive);
  if (YAML::Node init = r.child(root, "", "initial", false)) readInitial(r, init, sc);
  if (YAML::Node c = r.child(root, "", "controller", false))
    readController(r, c, path, sc.controller);
  if (YAML::Node s = r.child(root, "", "simulation", false)) readSimulation(r, s, sc.simulation);
  checkRunSize(r, sc.simulation);
  return sc;
}

}  // namespace dhsim::studies
