#include "studies/simulate/simulation_scenario.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "models/yaml_reader.h"

namespace dhsim::studies {
namespace {

using Reader = models::YamlReader<ScenarioError>;

/// The optional fields of one mapping of the scenario: a setter leaves its default when the key is
/// absent and names "section.key" in any error.
class Section {
 public:
  Section(const Reader& reader, YAML::Node node, std::string name)
      : r_(reader), node_(std::move(node)), name_(std::move(name)) {}

  YAML::Node get(const char* key) const { return r_.child(node_, name_, key, false); }
  std::string field(const char* key) const { return name_ + "." + key; }

  void positive(const char* key, double& out) const {
    if (YAML::Node n = get(key)) out = r_.positive(n, field(key));
  }
  void nonNegative(const char* key, double& out) const {
    if (YAML::Node n = get(key)) {
      out = r_.number(n, field(key));
      if (out < 0.0) r_.fail(field(key), "must not be negative");
    }
  }
  void number(const char* key, double& out) const {
    if (YAML::Node n = get(key)) out = r_.number(n, field(key));
  }
  void flag(const char* key, bool& out) const {
    if (YAML::Node n = get(key)) out = r_.boolean(n, field(key));
  }

 private:
  const Reader& r_;
  YAML::Node node_;
  std::string name_;
};

void readContact(const Reader& r, const YAML::Node& node, engine::ContactOptions& c) {
  r.checkKeys(node, "contact",
              {"feet", "hands", "knees", "elbows", "sphere_radius", "stiffness", "dissipation",
               "static_friction", "dynamic_friction", "viscous_friction", "transition_velocity"});
  const Section section(r, node, "contact");
  section.flag("feet", c.feet);
  section.flag("hands", c.hands);
  section.flag("knees", c.knees);
  section.flag("elbows", c.elbows);
  section.positive("sphere_radius", c.sphere_radius_m);
  section.positive("stiffness", c.stiffness_N_m2);
  section.nonNegative("dissipation", c.dissipation_s_m);
  section.nonNegative("static_friction", c.static_friction);
  section.nonNegative("dynamic_friction", c.dynamic_friction);
  section.nonNegative("viscous_friction", c.viscous_friction);
  section.positive("transition_velocity", c.transition_velocity_m_s);
}

void readPassive(const Reader& r, const YAML::Node& node, engine::PassiveJointOptions& p) {
  r.checkKeys(node, "passive",
              {"enabled", "stop_frequency", "stop_width", "damping_frequency", "damping_ratio",
               "stiffness"});
  const Section section(r, node, "passive");
  section.flag("enabled", p.enabled);
  section.flag("stiffness", p.stiffness);
  section.positive("stop_frequency", p.stop_frequency_hz);
  section.positive("stop_width", p.stop_width_rad);
  section.positive("damping_frequency", p.damping_frequency_hz);
  section.nonNegative("damping_ratio", p.damping_ratio);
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

  if (YAML::Node eq = r.child(root, "", "equipment", false)) {
    if (!eq.IsSequence()) r.fail("equipment", "expected a list");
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
      sc.equipment.push_back(e);
    }
  }
  if (YAML::Node loads = r.child(root, "", "loads", false)) {
    if (!loads.IsSequence()) r.fail("loads", "expected a list");
    for (size_t i = 0; i < loads.size(); ++i) {
      const std::string field = Reader::index("loads", i);
      r.checkKeys(loads[i], field, {"point", "time", "force", "moment"});
      LoadSpec load;
      load.point = r.text(r.child(loads[i], field, "point", true), field + ".point");
      const YAML::Node time = r.child(loads[i], field, "time", false);
      const YAML::Node force = r.child(loads[i], field, "force", false);
      const YAML::Node moment = r.child(loads[i], field, "moment", false);
      if (!force && !moment) r.fail(field, "needs a force or a moment");
      if (!time) {
        load.force_G_N.push_back(force ? r.vector3(force, field + ".force")
                                       : Eigen::Vector3d::Zero());
        load.moment_G_Nm.push_back(moment ? r.vector3(moment, field + ".moment")
                                          : Eigen::Vector3d::Zero());
      } else {
        if (!time.IsSequence() || time.size() == 0)
          r.fail(field + ".time", "expected a non-empty list of times, s");
        for (size_t k = 0; k < time.size(); ++k) {
          const double t = r.number(time[k], Reader::index(field + ".time", k));
          if (k > 0 && t <= load.time_s.back())
            r.fail(Reader::index(field + ".time", k), "times must increase");
          load.time_s.push_back(t);
        }
        auto series = [&](const YAML::Node& node, const std::string& name,
                          std::vector<Eigen::Vector3d>& out) {
          if (!node) {
            out.assign(load.time_s.size(), Eigen::Vector3d::Zero());
            return;
          }
          if (!node.IsSequence() || node.size() != load.time_s.size()) {
            r.fail(field + "." + name,
                   "expected one [x, y, z] per time (" + std::to_string(load.time_s.size()) + ")");
          }
          for (size_t k = 0; k < node.size(); ++k)
            out.push_back(r.vector3(node[k], Reader::index(field + "." + name, k)));
        };
        series(force, "force", load.force_G_N);
        series(moment, "moment", load.moment_G_Nm);
      }
      sc.loads.push_back(std::move(load));
    }
  }
  if (YAML::Node c = r.child(root, "", "contact", false)) readContact(r, c, sc.contact);
  if (YAML::Node p = r.child(root, "", "passive", false)) readPassive(r, p, sc.passive);
  if (YAML::Node init = r.child(root, "", "initial", false)) {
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
  if (YAML::Node c = r.child(root, "", "controller", false)) {
    r.checkKeys(c, "controller", {"type", "file", "frequency", "damping_ratio", "support_gain"});
    ControllerSpec& spec = sc.controller;
    spec.type = r.text(r.child(c, "controller", "type", true), "controller.type");
    if (spec.type != "none" && spec.type != "posture_hold" && spec.type != "torque_playback" &&
        spec.type != "tracking") {
      r.fail("controller.type",
             "'" + spec.type + "': expected none, posture_hold, torque_playback or tracking");
    }
    if (YAML::Node f = r.child(c, "controller", "file", false)) {
      spec.file = r.text(f, "controller.file");
      const std::filesystem::path p(spec.file);
      if (p.is_relative()) spec.file = (std::filesystem::path(path).parent_path() / p).string();
    }
    if ((spec.type == "torque_playback" || spec.type == "tracking") && spec.file.empty()) {
      r.fail("controller.file", "missing field (" + spec.type + " needs a .sto file)");
    }
    const Section section(r, c, "controller");
    section.positive("frequency", spec.frequency_hz);
    section.positive("damping_ratio", spec.damping_ratio);
    section.nonNegative("support_gain", spec.support_gain);
  }
  if (YAML::Node s = r.child(root, "", "simulation", false)) {
    r.checkKeys(s, "simulation",
                {"duration", "integrator", "accuracy", "fixed_step", "max_step", "report_interval",
                 "fall_height", "saturation_limit"});
    engine::SimulationOptions& o = sc.simulation;
    const Section section(r, s, "simulation");
    section.positive("duration", o.duration_s);
    if (YAML::Node n = section.get("integrator")) {
      try {
        o.integrator = engine::parseIntegratorKind(r.text(n, section.field("integrator")),
                                                   section.field("integrator"));
      } catch (const std::invalid_argument& e) {
        r.fail(section.field("integrator"), e.what());
      }
    }
    section.positive("accuracy", o.accuracy);
    section.positive("fixed_step", o.fixed_step_s);
    section.positive("max_step", o.max_step_s);
    section.positive("report_interval", o.report_interval_s);
    section.number("fall_height", o.fall_height_m);
    section.positive("saturation_limit", o.saturation_limit_s);
  }
  // The work and memory a run will take, bounded before it starts.
  const double reports = sc.simulation.duration_s / sc.simulation.report_interval_s;
  if (reports > kMaxReportedStates) {
    r.fail("simulation.report_interval",
           "= " + Reader::format(sc.simulation.report_interval_s) + " s over duration " +
               Reader::format(sc.simulation.duration_s) + " s makes " + Reader::format(reports) +
               " reported states, more than " + Reader::format(kMaxReportedStates));
  }
  const double steps = sc.simulation.duration_s / sc.simulation.fixed_step_s;
  if (sc.simulation.integrator == engine::IntegratorKind::SemiExplicitEuler &&
      steps > kMaxFixedSteps) {
    r.fail("simulation.fixed_step",
           "= " + Reader::format(sc.simulation.fixed_step_s) + " s over duration " +
               Reader::format(sc.simulation.duration_s) + " s makes " + Reader::format(steps) +
               " steps, more than " + Reader::format(kMaxFixedSteps));
  }
  return sc;
}

}  // namespace dhsim::studies
