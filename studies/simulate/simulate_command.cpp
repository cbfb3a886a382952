#include "studies/simulate/simulate_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <Simbody.h>

#include <cmath>
#include <cstdio>

#include "controllers/posture_hold.h"
#include "controllers/torque_playback.h"
#include "controllers/tracking_controller.h"
#include "engine/simulation/gltf_export.h"
#include "engine/simulation/simulator.h"
#include "engine/simulation/trajectory_io.h"
#include "models/avatar_scaling.h"
#include "studies/common/result_folder.h"
#include "studies/common/scenario_posture.h"
#include "studies/report/result_report.h"
#include "studies/simulate/simulation_scenario.h"

namespace dhsim::studies {
namespace {

std::shared_ptr<const engine::Controller> makeController(const engine::AvatarSystem& avatar,
                                                         const SimulationScenario& sc,
                                                         const Eigen::VectorXd& posture) {
  const ControllerSpec& c = sc.controller;
  const controllers::PdGains gains =
      controllers::inertiaScaledGains(avatar, c.frequency_hz, c.damping_ratio, c.support_gain);
  if (c.type == "posture_hold")
    return std::make_shared<controllers::PostureHold>(avatar, posture, gains);
  if (c.type == "torque_playback") {
    return std::make_shared<controllers::TorquePlayback>(
        avatar, engine::readSto(c.file, engine::angularColumns(avatar.model())));
  }
  if (c.type == "tracking") {
    return std::make_shared<controllers::TrackingController>(
        avatar, engine::readSto(c.file, engine::angularColumns(avatar.model())), gains);
  }
  return nullptr;
}

}  // namespace

int runSimulateCommand(const SimulateCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const SimulationScenario sc = loadScenario(o.scenario);
    auto model = buildAvatarModel(sc.avatar);
    engine::AvatarSystemOptions options;
    options.actuators = sc.controller.type != "none";
    options.contact = sc.contact;
    options.passive = sc.passive;
    for (const EquipmentSpec& e : sc.equipment)
      options.equipment.push_back(placeEquipment(*model, e, sc.source));
    engine::AvatarSystem avatar(model, engine::Conversion::Merged, options);

    const JointLimitCheck limits{!sc.beyond_limits,
                                 "set initial.beyond_limits: true to start there on purpose"};
    Eigen::VectorXd q0 = scenarioPosture(*model, sc.posture, sc.source, "initial.posture",
                                         model->neutralPosture(), limits);
    const Eigen::VectorXd u0 = scenarioPosture(*model, sc.speeds, sc.source, "initial.speeds",
                                               Eigen::VectorXd::Zero(model->numDofs()));
    const int tz = model->findFrame("pelvis_tz");
    if (tz >= 0 && model->frames()[tz].dof >= 0) q0[model->frames()[tz].dof] += sc.height_offset_m;
    if (avatar.hasActuators()) avatar.setController(makeController(avatar, sc, q0));
    std::vector<engine::ExternalLoad> loads;
    for (const LoadSpec& l : sc.loads) {
      loads.push_back({l.point, [l](double t) { return LoadSpec::at(l.time_s, l.force_G_N, t); },
                       [l](double t) { return LoadSpec::at(l.time_s, l.moment_G_Nm, t); }});
    }
    avatar.setExternalLoads(loads);

    ResultFolder folder(o.out_dir);
    if (o.report) writeReportOnCommit(folder, err);
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["source"] = sc.source;
    j["dof"] = avatar.numDofs();
    engine::SimulationOptions sim = sc.simulation;
    j["integrator"] = engine::toString(sim.integrator);
    j["contact_spheres"] = avatar.numContactSpheres();
    try {
      SimTK::State state = avatar.makeState();
      avatar.setQ(state, q0);
      avatar.setU(state, u0);
      double next_progress = 0.0;
      if (!o.quiet) {
        sim.progress = [&](double t) {
          if (t + 1e-9 < next_progress) return;
          char line[96];
          std::snprintf(line, sizeof line, "simulate %s: t = %.2f / %.2f s\n", sc.name.c_str(), t,
                        sim.duration_s);
          err << line << std::flush;
          next_progress = t + std::max(0.5, sim.duration_s / 10.0);
        };
      }
      const engine::SimulationResult result = engine::simulate(avatar, state, sim);

      const int n_rows = result.forces.numRows();
      double grf_z = 0.0;
      for (int c = 0; c < result.forces.numColumns(); ++c) {
        const std::string& name = result.forces.columns()[c];
        if (name.rfind("grf/", 0) == 0 && name.size() > 2 && name.substr(name.size() - 2) == "/z") {
          grf_z += result.forces.value(n_rows - 1, c);
        }
      }
      SimTK::State final_state = avatar.makeState();
      const Eigen::VectorXd last = result.states.row(result.states.numRows() - 1);
      avatar.setQ(final_state, last.head(avatar.numDofs()));
      const double pelvis_height = model->findPoint("hip_point") >= 0
                                       ? avatar.pointPosition(final_state, "hip_point").z()
                                       : NAN;

      j["status"] = "completed";
      j["simulated_s"] = result.simulated_s;
      j["steps"] = result.steps;
      j["final_pelvis_height_m"] = pelvis_height;
      j["final_vertical_grf_N"] = grf_z;
      j["body_weight_N"] = avatar.bodyWeight_N();
      j["end_reason"] = result.end_reason;
      j["max_limit_violation_Nm"] = result.max_limit_violation_Nm;
      j["saturated_dofs"] = result.saturated_dofs;

      const nlohmann::json timing = {{"wall_s", result.wall_s},
                                     {"real_time_factor", result.simulated_s / result.wall_s}};
      const auto angular = engine::angularColumns(*model);
      engine::writeSto(result.states, folder.path("states.sto"), angular, "states");
      engine::writeSto(result.forces, folder.path("forces.sto"), angular, "forces");
      engine::exportMotionGlb(avatar, result.states, folder.path("motion.glb"));
      folder.commitWithSummary(j, timing);
      nlohmann::json printed = j;
      printed.update(timing);
      out << printed.dump(2) << "\n";
      return 0;
    } catch (const std::exception& e) {
      j["status"] = "failed";
      j["message"] = e.what();
      folder.commitFailure(j);
      err << "dhsim simulate: failed: " << e.what() << "\n";
      return 1;
    }
  } catch (const ScenarioError& e) {
    err << "dhsim simulate: error: " << e.what() << "\n";
    return 2;
  } catch (const models::AvatarFileError& e) {
    err << "dhsim simulate: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim simulate: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim simulate: failed: " << e.what() << "\n";
    return 1;
  }
}

Subcommand addSimulateCommand(CLI::App& dhsim) {
  auto o = std::make_shared<SimulateCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "simulate",
      "Forward-simulate a scenario (avatar, equipment, contact, controller, integrator)");
  command
      ->add_option("--scenario", o->scenario,
                   "scenario YAML file, or a built-in scenario: stand (quiet standing, 5 s), drop "
                   "(a passive fall)")
      ->required();
  command
      ->add_option("--out", o->out_dir,
                   "results folder: states.sto, forces.sto, motion.glb, summary.json")
      ->required();
  addQuietFlag(command, o->quiet);
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runSimulateCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
