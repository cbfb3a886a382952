#include "studies/ergonomics/grasp_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <Simbody.h>

#include <cstdio>

#include "engine/posture/posture_prediction.h"
#include "engine/simulation/gltf_export.h"
#include "models/joint_strength.h"
#include "studies/common/result_folder.h"
#include "studies/ergonomics/ergonomics_scenario.h"
#include "studies/ergonomics/grasp_analysis.h"
#include "studies/ergonomics/posture_command.h"
#include "studies/report/result_report.h"

namespace dhsim::studies {

int runGraspCommand(const GraspCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const ErgonomicsScenario sc = loadErgonomicsScenario(o.scenario);
    if (!sc.grasp)
      throw ScenarioError(sc.source + ": grasp: missing section (contacts, threshold)");
    auto model = buildAvatarModel(sc.avatar);
    const engine::AvatarSystem avatar(model);
    std::vector<ContactForce> contacts;
    for (size_t i = 0; i < sc.grasp->contacts.size(); ++i) {
      const auto& [point, force] = sc.grasp->contacts[i];
      if (model->findPoint(point) < 0)
        throw ScenarioError(sc.source + ": grasp.contacts[" + std::to_string(i) + "].point = '" +
                            point + "': unknown point of " + model->source() +
                            (sc.avatar.hands ? "" : " (finger points need avatar.hands: true)"));
      contacts.push_back({point, force});
    }
    ResultFolder folder(o.out_dir);
    if (o.report) writeReportOnCommit(folder, err);
    const engine::PostureSolution posture =
        engine::predictPosture(avatar, scenarioProblem(*model, sc));
    if (posture.status == engine::PostureStatus::Failed) {
      const std::string message = "no posture (" + posture.solver_status + ")";
      folder.commitFailure({{"scenario", sc.name},
                            {"source", sc.source},
                            {"status", "failed"},
                            {"message", message}});
      err << "dhsim grasp: failed: " << message << "\n";
      return 1;
    }
    SimTK::State state = avatar.makeState();
    avatar.setQ(state, posture.q);
    const Eigen::VectorXd contact = staticContactTorques(avatar, state, contacts);
    const models::JointStrength strength(*model);
    const std::vector<JointLoad> loads = jointLoads(
        avatar, strength, posture.q, contact, posture.gravity_torque_Nm, sc.grasp->threshold_pct);
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["source"] = sc.source;
    j["status"] = "completed";
    j["posture"] = postureJson(avatar, posture);
    j["posture"].erase("solve_time_ms");
    j["threshold_pct"] = sc.grasp->threshold_pct;
    Eigen::Vector3d total_force = Eigen::Vector3d::Zero();
    for (const ContactForce& c : contacts) total_force += c.force_G_N;
    j["contact_force_N"] = {total_force.x(), total_force.y(), total_force.z()};
    j["warnings"] = nlohmann::json::array();
    for (const JointLoad& l : loads) {
      j["joints"][l.dof] = {{"contact_Nm", l.contact_Nm},
                            {"gravity_Nm", l.gravity_Nm},
                            {"total_Nm", l.total_Nm},
                            {"strength_Nm", l.strength_Nm},
                            {"pct", l.pct},
                            {"warning", l.warning}};
      if (l.warning) j["warnings"].push_back(l.dof);
    }
    engine::exportPoseGlb(avatar, posture.q, folder.path("posture.glb"));
    folder.writeJson("summary.json", j);
    folder.commit();
    char line[160];
    out << "grasp " << sc.name << ": posture " << engine::toString(posture.status) << "\n";
    std::snprintf(line, sizeof line, "%-26s %10s %10s %10s %10s %7s\n", "joint", "contact",
                  "gravity", "total", "strength", "%");
    out << line;
    for (const JointLoad& l : loads) {
      std::snprintf(line, sizeof line, "%-26s %10.4f %10.4f %10.4f %10.2f %7.2f%s\n", l.dof.c_str(),
                    l.contact_Nm, l.gravity_Nm, l.total_Nm, l.strength_Nm, l.pct,
                    l.warning ? "  WARNING" : "");
      out << line;
    }
    out << "(N m; strength in the direction of the total torque)\nwrote " << o.out_dir
        << "/{summary.json, posture.glb" << (o.report ? ", report.html}\n" : "}\n");
    return 0;
  } catch (const ScenarioError& e) {
    err << "dhsim grasp: error: " << e.what() << "\n";
    return 2;
  } catch (const models::AvatarFileError& e) {
    err << "dhsim grasp: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim grasp: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim grasp: failed: " << e.what() << "\n";
    return 1;
  }
}

Subcommand addGraspCommand(CLI::App& dhsim) {
  auto o = std::make_shared<GraspCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "grasp",
      "Static finger, wrist, elbow and shoulder torques of a grasp (tau = sum J^T (-F)), "
      "against strength");
  command
      ->add_option("--scenario", o->scenario,
                   "ergonomics scenario YAML file with a grasp section, or the built-in "
                   "lever-grasp (seated operator pulling a lever handle with 5 N)")
      ->required();
  command->add_option("--out", o->out_dir, "results folder: summary.json, posture.glb")->required();
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runGraspCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
