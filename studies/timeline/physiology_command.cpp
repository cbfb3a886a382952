#include "studies/timeline/physiology_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "engine/simulation/trajectory.h"
#include "engine/simulation/trajectory_io.h"
#include "physiology/motion_demand.h"
#include "physiology/person_strength.h"
#include "physiology/physiology_simulation.h"
#include "physiology/scenario.h"
#include "physiology/scenario_reader.h"
#include "studies/common/result_folder.h"
#include "studies/common/time_series_plot.h"
#include "studies/report/result_report.h"
#include "studies/timeline/physiology_results.h"

namespace dhsim::studies {
namespace {

/// Most timeline rows written (the output grid is the coarsest step that stays under it).
constexpr int kMaxOutputRows = 500;

physiology::Scenario chooseScenario(const std::string& name) {
  if (name == "hot-march") return physiology::hotMarchScenario();
  return physiology::loadScenario(name);
}

bool hasPrefix(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}

/// Angle and rate columns of rotational DOFs (degrees in a .sto with inDegrees=yes): q/, u/ and
/// udot/ columns except those of translations (a DOF name ending in _tx, _ty or _tz).
bool isAngularColumn(const std::string& column) {
  if (!hasPrefix(column, "q/") && !hasPrefix(column, "u/") && !hasPrefix(column, "udot/"))
    return false;
  const size_t n = column.size();
  return !(n > 3 && column[n - 3] == '_' && column[n - 2] == 't' &&
           (column[n - 1] == 'x' || column[n - 1] == 'y' || column[n - 1] == 'z'));
}

/// Reads the scenario's motion file and splices its demand (Santos estimate, motion_demand.h)
/// into the scenario. Every DOF with both a tau/<dof> and a u/<dof> column contributes. A DOF's
/// strength is, in order: its own motion.dofs.<dof>.max_torque_Nm, motion.max_torque_Nm, or the
/// dynamic strength of the joint-strength model at the motion's q/<dof> and u/<dof> (the model the
/// forward simulator uses, on the built-in avatar scaled to the person). Throws
/// std::invalid_argument naming the file or the field.
physiology::Scenario resolveMotion(const physiology::Scenario& scenario) {
  const physiology::MotionReference& m = *scenario.motion;
  engine::Trajectory motion;
  try {
    motion = engine::readSto(m.file, isAngularColumn);
  } catch (const engine::TrajectoryFileError& e) {
    throw std::invalid_argument(std::string("motion.file: ") + e.what());
  }
  std::vector<physiology::MotionDof> dofs;
  std::vector<std::string> names, dynamic_names;
  std::vector<int> tau_columns, u_columns, q_columns;
  for (const std::string& c : motion.columns()) {
    if (!hasPrefix(c, "tau/")) continue;
    const std::string name = c.substr(4);
    const int u = motion.findColumn("u/" + name);
    if (u < 0) {
      throw std::invalid_argument("motion.file: " + m.file + ": column " + c + " has no u/" + name +
                                  " (joint speed) column");
    }
    physiology::MotionDof dof;
    dof.maintenance_W_Nm = m.maintenance_W_Nm;
    std::optional<double> max_torque_Nm = m.max_torque_Nm;
    std::optional<physiology::JointGroup> group = physiology::jointGroupOfDof(name);
    for (const physiology::MotionDofSettings& s : m.dofs) {
      if (s.name != name) continue;
      if (s.group) group = s.group;
      if (s.maintenance_W_Nm) dof.maintenance_W_Nm = *s.maintenance_W_Nm;
      if (s.max_torque_Nm) max_torque_Nm = s.max_torque_Nm;
    }
    if (!group) {
      throw std::invalid_argument("motion.dofs." + name + ".group: the joint group of DOF '" +
                                  name + "' in " + m.file +
                                  " is not known from its name; give it (ankle, knee, hip, "
                                  "trunk, shoulder, elbow or hand)");
    }
    dof.group = *group;
    int q = -1;
    if (max_torque_Nm) {
      dof.max_torque_Nm = *max_torque_Nm;
    } else {
      q = motion.findColumn("q/" + name);
      if (q < 0) {
        throw std::invalid_argument("motion.file: " + m.file + ": column " + c + " has no q/" +
                                    name +
                                    " (joint angle) column for its dynamic strength; give "
                                    "motion.dofs." +
                                    name + ".max_torque_Nm instead");
      }
      dynamic_names.push_back(name);
    }
    dofs.push_back(dof);
    names.push_back(name);
    tau_columns.push_back(motion.findColumn(c));
    u_columns.push_back(u);
    q_columns.push_back(q);
  }
  for (const physiology::MotionDofSettings& s : m.dofs) {
    if (motion.findColumn("tau/" + s.name) < 0) {
      throw std::invalid_argument("motion.dofs." + s.name + ": " + m.file + " has no column tau/" +
                                  s.name);
    }
  }
  if (dofs.empty()) {
    throw std::invalid_argument("motion.file: " + m.file + " has no tau/<dof> columns");
  }
  if (motion.numRows() < 2 || !(motion.duration_s() > 0.0)) {
    throw std::invalid_argument("motion.file: " + m.file +
                                " needs at least two rows spanning a positive time");
  }
  if (!dynamic_names.empty()) {
    const std::shared_ptr<const models::JointStrength> strength =
        physiology::personJointStrengthFor(scenario.person, dynamic_names);
    if (!strength) {
      std::string missing;
      const auto all = physiology::personJointStrength(scenario.person, true);
      for (const std::string& name : dynamic_names) {
        bool found = false;
        for (int d = 0; d < all->numDofs() && !found; ++d)
          found = all->dofName(d) == name && all->isActuated(d);
        if (!found) {
          missing = name;
          break;
        }
      }
      throw std::invalid_argument("motion.dofs." + missing + ".max_torque_Nm: DOF '" + missing +
                                  "' of " + m.file +
                                  " is not an actuated DOF of the built-in avatars, so the "
                                  "joint-strength model has no strength for it; give its "
                                  "max_torque_Nm (or motion.max_torque_Nm for every DOF)");
    }
    for (size_t i = 0; i < dofs.size(); ++i) {
      if (q_columns[i] < 0) continue;
      for (int d = 0; d < strength->numDofs(); ++d) {
        if (strength->dofName(d) == names[i]) dofs[i].strength_dof = d;
      }
      dofs[i].strength = strength;
    }
  }
  physiology::MotionSamples samples;
  samples.time_s = motion.time_s();
  for (int r = 0; r < motion.numRows(); ++r) {
    std::vector<double> tau, u, q;
    for (size_t i = 0; i < dofs.size(); ++i) {
      tau.push_back(motion.value(r, tau_columns[i]));
      u.push_back(motion.value(r, u_columns[i]));
      q.push_back(q_columns[i] < 0 ? 0.0 : motion.value(r, q_columns[i]));
    }
    samples.torque_Nm.push_back(std::move(tau));
    samples.speed_rad_s.push_back(std::move(u));
    samples.angle_rad.push_back(std::move(q));
  }
  const std::vector<physiology::DemandSample> demand = physiology::demandFromMotion(
      dofs, samples, physiology::basalMetabolicRate_W(scenario.person));
  return physiology::withMotionDemand(scenario, demand, motion.duration_s());
}

/// Output step, s: the smallest of a list of round steps giving at most kMaxOutputRows rows.
double outputStep_s(double duration_s) {
  for (double step :
       {1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0, 600.0, 900.0, 1800.0, 3600.0}) {
    if (duration_s / step <= kMaxOutputRows) return step;
  }
  return duration_s / kMaxOutputRows;
}

nlohmann::json summarize(const physiology::PhysiologyResult& result,
                         const physiology::Scenario& scenario, const std::string& source) {
  const auto& samples = result.samples;
  const physiology::TimelineSample& last = samples.back();
  double peak_core = -INFINITY, peak_hr = -INFINITY, peak_psi = -INFINITY, o2_L = 0.0;
  std::array<double, physiology::kNumJointGroups> min_residual, peak_load{};
  min_residual.fill(1.0);
  for (size_t i = 0; i < samples.size(); ++i) {
    peak_core = std::max(peak_core, samples[i].core_temp_C);
    peak_hr = std::max(peak_hr, samples[i].hr_bpm);
    peak_psi = std::max(peak_psi, samples[i].psi);
    for (size_t g = 0; g < min_residual.size(); ++g) {
      min_residual[g] = std::min(min_residual[g], 1.0 - samples[i].fatigued[g]);
      peak_load[g] = std::max(peak_load[g], samples[i].target_load[g]);
    }
    if (i > 0) {
      const double dt_min = (samples[i].t_s - samples[i - 1].t_s) / 60.0;
      o2_L += 0.5 * (samples[i].vo2_L_min + samples[i - 1].vo2_L_min) * dt_min;
    }
  }
  const double duration_s = last.t_s - samples.front().t_s;
  nlohmann::json j;
  j["scenario"] = source;
  j["status"] = "completed";
  j["duration_s"] = duration_s;
  const double energy_kJ = last.energy_kJ - samples.front().energy_kJ;
  const double demand_energy_kJ = last.demand_energy_kJ - samples.front().demand_energy_kJ;
  j["energy_kJ"] = energy_kJ;
  j["energy_kcal"] = energy_kJ * 1000.0 / kJoulesPerKcal;
  j["demand_energy_kJ"] = demand_energy_kJ;
  j["demand_energy_kcal"] = demand_energy_kJ * 1000.0 / kJoulesPerKcal;
  j["o2_deficit_L"] = last.o2_deficit_L;
  j["water_loss_L"] = last.sweat_L + last.respiratory_water_L;
  j["sweat_L"] = last.sweat_L;
  j["respiratory_water_L"] = last.respiratory_water_L;
  j["water_drunk_L"] = last.drunk_L;
  j["final_water_deficit_L"] = last.water_deficit_L;
  j["body_mass_loss_pct"] = last.body_mass_loss_pct;
  j["peak_core_temp_C"] = peak_core;
  j["peak_hr_bpm"] = peak_hr;
  j["peak_psi"] = peak_psi;
  j["mean_vo2_L_min"] = duration_s > 0.0 ? o2_L / (duration_s / 60.0) : last.vo2_L_min;
  j["body_mass_kg"] = scenario.person.mass_kg;
  nlohmann::json residual = nlohmann::json::object();
  for (size_t g = 0; g < min_residual.size(); ++g)
    residual[physiology::toString(physiology::kAllJointGroups[g])] = min_residual[g];
  j["min_residual_capacity"] = residual;
  nlohmann::json load = nlohmann::json::object();
  for (size_t g = 0; g < peak_load.size(); ++g)
    load[physiology::toString(physiology::kAllJointGroups[g])] = peak_load[g];
  j["peak_target_load"] = load;
  j["events"] = nlohmann::json::array();
  for (const physiology::PhysiologyEvent& e : result.events)
    j["events"].push_back({{"name", e.name}, {"time_s", e.t_s}});
  j["drinks"] = nlohmann::json::array();
  for (const physiology::Drink& d : result.drinks)
    j["drinks"].push_back({{"time_s", d.time_s}, {"volume_L", d.volume_L}});
  j["solver"] = {{"steps", result.steps}, {"rhs_evaluations", result.rhs_evaluations}};
  j["definitions"] = {
      {"energy_kcal",
       "aerobic energy expenditure: the integral of the metabolic rate of the simulated VO2 "
       "(Weir), what indirect calorimetry measures; it lags the demand by the VO2 kinetics"},
      {"demand_energy_kcal",
       "demanded energy: the integral of the demanded metabolic rate plus shivering (for a "
       "motion the Santos estimate |tau qdot| + h|tau| + basal); the energy the task costs"},
      {"peak_target_load",
       "largest target load per joint group over the output samples, fraction of strength (for a "
       "motion: |tau| / tau_max(q, u) of the joint-strength model unless max_torque_Nm is given)"},
      {"o2_deficit_L",
       "integral of VO2 demand - VO2 at the end: the oxygen not yet supplied aerobically "
       "(demand_energy_kcal - energy_kcal in oxygen)"}};
  return j;
}

std::string hours(double t_s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f h", t_s / 3600.0);
  return buffer;
}

}  // namespace

int runPhysiologyCommand(const PhysiologyCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    physiology::Scenario scenario = chooseScenario(o.scenario);
    physiology::validateScenario(scenario);
    if (scenario.motion) scenario = resolveMotion(scenario);
    if (!o.quiet) {
      err << "dhsim physiology: integrating " << hours(scenario.duration_s) << " of " << o.scenario
          << "\n";
    }
    ResultFolder folder(o.out_dir);
    if (o.report) writeReportOnCommit(folder, err);
    try {
      physiology::SimulationOptions options;
      if (scenario.solver) options.cvode = *scenario.solver;
      options.output_interval_s = outputStep_s(scenario.duration_s);
      if (!o.quiet) {
        const std::string total = hours(scenario.duration_s);
        options.progress = [&err, total](double t_s) {
          char line[64];
          std::snprintf(line, sizeof line, "%.2f / %s", t_s / 3600.0, total.c_str());
          err << "dhsim physiology: simulated " << line << std::endl;
        };
      }
      const auto start = std::chrono::steady_clock::now();
      const physiology::PhysiologyResult result = physiology::simulatePhysiology(scenario, options);
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (result.samples.empty()) throw std::runtime_error("the simulation returned no samples");
      if (result.out_of_range) {
        const physiology::TimelineSample& last = result.samples.back();
        char message[256];
        std::snprintf(message, sizeof message,
                      "%s at %.0f s (%s): core temperature %.2f C, body-mass loss %.2f %%; the "
                      "physiology model is not valid beyond",
                      result.out_of_range->name.c_str(), result.out_of_range->t_s,
                      hours(result.out_of_range->t_s).c_str(), last.core_temp_C,
                      last.body_mass_loss_pct);
        folder.commitFailure({{"scenario", o.scenario},
                              {"status", "out_of_range"},
                              {"end_reason", result.out_of_range->name},
                              {"end_time_s", result.out_of_range->t_s},
                              {"message", message}});
        err << "dhsim physiology: ended: " << message << "\n";
        return 1;
      }
      if (!o.quiet) {
        char wall[32];
        std::snprintf(wall, sizeof wall, "%.3f s", wall_s);
        err << "dhsim physiology: simulated " << hours(result.samples.back().t_s) << " in " << wall
            << " (" << result.steps << " steps, " << result.rhs_evaluations
            << " right-hand-side evaluations)\n";
        for (const auto& e : result.events)
          err << "dhsim physiology: event " << e.name << " at " << e.t_s << " s (" << hours(e.t_s)
              << ")\n";
      }

      const engine::Trajectory timeline = physiologyTimeline(result.samples);
      const nlohmann::json summary = summarize(result, scenario, o.scenario);
      engine::writeSto(timeline, folder.path("physiology.sto"), {}, "physiology",
                       {{"scenario", o.scenario}});
      writePhysiologyPlots(timeline, folder);
      folder.commitWithSummary(summary, {{"wall_s", wall_s}});

      char line[320];
      std::snprintf(
          line, sizeof line,
          "%.2f h, %.1f kcal aerobic (%.1f kcal demanded), water loss %.2f L (body "
          "mass -%.2f %%), peak core %.2f C, peak HR %.0f bpm, mean VO2 %.2f L/min, %zu "
          "events\n",
          summary["duration_s"].get<double>() / 3600.0, summary["energy_kcal"].get<double>(),
          summary["demand_energy_kcal"].get<double>(), summary["water_loss_L"].get<double>(),
          summary["body_mass_loss_pct"].get<double>(), summary["peak_core_temp_C"].get<double>(),
          summary["peak_hr_bpm"].get<double>(), summary["mean_vo2_L_min"].get<double>(),
          result.events.size());
      out << o.scenario << ": " << line << "wrote " << o.out_dir
          << "/{physiology.sto, *.png, summary.json" << (o.report ? ", report.html}\n" : "}\n");
      return 0;
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      folder.commitFailure({{"scenario", o.scenario}, {"status", "failed"}, {"message", e.what()}});
      err << "dhsim physiology: failed: " << e.what() << "\n";
      return 1;
    }
  } catch (const std::invalid_argument& e) {
    err << "dhsim physiology: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim physiology: failed: " << e.what() << "\n";
    return 1;
  }
}

Subcommand addPhysiologyCommand(CLI::App& dhsim) {
  auto o = std::make_shared<PhysiologyCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "physiology",
      "Integrate a physiology timeline (VO2, heart rate, heat balance, hydration, fatigue)");
  command
      ->add_option("--scenario", o->scenario,
                   "physiology scenario YAML file, or the built-in hot-march (4 h walk at "
                   "1.34 m/s with 30 kg in 32 C)")
      ->required();
  command
      ->add_option("--out", o->out_dir,
                   "results folder: physiology.sto, one PNG plot per quantity, summary.json")
      ->required();
  addQuietFlag(command, o->quiet);
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runPhysiologyCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
