#include "studies/ergonomics/posture_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "engine/posture/posture_prediction.h"
#include "engine/simulation/gltf_export.h"
#include "studies/common/result_folder.h"
#include "studies/ergonomics/ergonomics_scenario.h"
#include "studies/report/result_report.h"

namespace dhsim::studies {
namespace {

/// "POINT=x,y,z" -> target; throws std::invalid_argument naming the text.
engine::PostureTarget parseTarget(const std::string& text) {
  const size_t eq = text.find('=');
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("--target '" + text + "': " + why +
                                 " (expected POINT=x,y,z in m, ground frame)");
  };
  if (eq == std::string::npos || eq == 0) throw bad("no point name");
  engine::PostureTarget t;
  t.point = text.substr(0, eq);
  std::stringstream ss(text.substr(eq + 1));
  std::string item;
  int i = 0;
  while (std::getline(ss, item, ',')) {
    if (i >= 3) throw bad("more than three coordinates");
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      throw bad("'" + item + "' is not a number");
    }
    if (used != item.size()) throw bad("'" + item + "' is not a number");
    const std::string violation = postureFlagRanges().violation("posture --target", v);
    if (!violation.empty()) throw bad("coordinate " + violation);
    t.position_G_m[i++] = v;
  }
  if (i != 3) throw bad("fewer than three coordinates");
  return t;
}

std::string formatTable(const engine::AvatarSystem& avatar, const engine::PostureSolution& s) {
  std::ostringstream os;
  char line[200];
  os << "posture: " << engine::toString(s.status) << " (" << s.solver_status << ")\n";
  for (const auto& t : s.targets) {
    std::snprintf(line, sizeof line, "  %-22s %-11s residual %.6f m  at (%.4f, %.4f, %.4f)\n",
                  t.point.c_str(), t.reached ? "reached" : "NOT reached", t.residual_m,
                  t.position_G_m.x(), t.position_G_m.y(), t.position_G_m.z());
    os << line;
  }
  std::snprintf(
      line, sizeof line,
      "discomfort %.6g   joint displacement %.4f rad^2   effort %.4g   potential %.1f J\n",
      s.discomfort, s.joint_displacement, s.effort, s.potential_energy_J);
  os << line;
  os << "near a limit:";
  for (const auto& n : s.near_limit) os << " " << n;
  os << (s.near_limit.empty() ? " none\n" : "\n");
  os << "gravity torque, % of strength (largest):";
  std::vector<std::pair<double, int>> pct;
  for (int k = 0; k < s.gravity_torque_pct.size(); ++k)
    if (std::isfinite(s.gravity_torque_pct[k])) pct.push_back({s.gravity_torque_pct[k], k});
  std::sort(pct.rbegin(), pct.rend());
  for (size_t i = 0; i < std::min<size_t>(5, pct.size()); ++i) {
    std::snprintf(line, sizeof line, " %s %.1f%%", avatar.model().dof(pct[i].second).name.c_str(),
                  pct[i].first);
    os << line;
  }
  std::snprintf(line, sizeof line, "\nsolved in %.1f ms, %d iterations\n", 1e3 * s.solve_time_s,
                s.iterations);
  os << line;
  return os.str();
}

}  // namespace

nlohmann::json postureJson(const engine::AvatarSystem& avatar, const engine::PostureSolution& s) {
  const models::AvatarModel& m = avatar.model();
  nlohmann::json j;
  j["status"] = engine::toString(s.status);
  j["solver_status"] = s.solver_status;
  j["reached"] = nlohmann::json::object();
  j["residual_m"] = nlohmann::json::object();
  j["position_m"] = nlohmann::json::object();
  for (const auto& t : s.targets) {
    j["reached"][t.point] = t.reached;
    j["residual_m"][t.point] = t.residual_m;
    j["position_m"][t.point] = {t.position_G_m.x(), t.position_G_m.y(), t.position_G_m.z()};
  }
  for (const auto& d : s.directions) {
    j["direction_reached"][d.point] = d.reached;
    j["direction_angle_deg"][d.point] = d.angle_rad * 180.0 / M_PI;
  }
  j["discomfort"] = s.discomfort;
  j["joint_displacement"] = s.joint_displacement;
  j["effort"] = std::isfinite(s.effort) ? nlohmann::json(s.effort) : nlohmann::json(nullptr);
  j["potential_energy_J"] = s.potential_energy_J;
  j["q"] = nlohmann::json::object();
  j["gravity_torque_pct"] = nlohmann::json::object();
  j["gravity_torque_Nm"] = nlohmann::json::object();
  for (int k = 0; k < m.numDofs(); ++k) {
    j["q"][m.dof(k).name] = s.q[k];
    if (std::isfinite(s.gravity_torque_pct[k])) {
      j["gravity_torque_pct"][m.dof(k).name] = s.gravity_torque_pct[k];
      j["gravity_torque_Nm"][m.dof(k).name] = s.gravity_torque_Nm[k];
    }
  }
  j["near_limit"] = s.near_limit;
  j["iterations"] = s.iterations;
  j["solve_time_ms"] = 1e3 * s.solve_time_s;
  return j;
}

int runPostureCommand(const PostureCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    ErgonomicsScenario sc;
    if (o.scenario) {
      if (o.sex || o.percentile || o.seated || o.hands || !o.targets.empty() || o.measure) {
        throw std::invalid_argument(
            "--scenario gives the operator and the targets; --sex, --percentile, --seated, "
            "--hands, --target and --measure do not apply");
      }
      sc = loadErgonomicsScenario(*o.scenario);
      if (sc.targets.empty())
        throw ScenarioError(sc.source + ": targets: a posture scenario needs at least one target");
    } else {
      if (o.targets.empty())
        throw std::invalid_argument("give --scenario FILE or at least one --target POINT=x,y,z");
      sc.name = "posture";
      sc.source = "command line";
      sc.avatar.hands = o.hands;
      sc.avatar.body = models::presetBody(models::parseSex(o.sex.value_or("male"), "--sex"),
                                          o.percentile.value_or(50));
      sc.seated = o.seated;
      for (const std::string& t : o.targets) sc.targets.push_back(parseTarget(t));
      sc.weights = measureWeights(o.measure.value_or("discomfort"), "--measure");
    }
    auto model = buildAvatarModel(sc.avatar);
    const engine::AvatarSystem avatar(model);
    const engine::PostureProblem problem = scenarioProblem(*model, sc);
    std::optional<ResultFolder> folder;
    if (o.out_dir) folder.emplace(*o.out_dir);
    if (folder && o.report) writeReportOnCommit(*folder, err);
    const engine::PostureSolution solution = engine::predictPosture(avatar, problem);

    nlohmann::json j = postureJson(avatar, solution);
    j["scenario"] = sc.name;
    j["source"] = sc.source;
    j["dof"] = avatar.numDofs();
    j["stature_m"] = model->body().stature_m;
    j["mass_kg"] = model->body().mass_kg;
    j["seated"] = sc.seated;
    const nlohmann::json timing = {{"solve_time_ms", j["solve_time_ms"]}};
    j.erase("solve_time_ms");
    if (solution.status == engine::PostureStatus::Failed) {
      const std::string message =
          "the optimizer stopped without a posture (" + solution.solver_status + ")";
      if (folder) {
        nlohmann::json failed = {{"scenario", sc.name},
                                 {"source", sc.source},
                                 {"status", "failed"},
                                 {"message", message}};
        folder->commitFailure(failed);
      }
      out << (o.json ? j.dump(2) + "\n" : formatTable(avatar, solution));
      err << "dhsim posture: failed: " << message << "\n";
      return 1;
    }
    if (folder) {
      engine::exportPoseGlb(avatar, solution.q, folder->path("posture.glb"));
      folder->commitWithSummary(j, timing);
    }
    j.update(timing);
    out << (o.json ? j.dump(2) + "\n" : formatTable(avatar, solution));
    if (!o.json && o.out_dir)
      out << "wrote " << *o.out_dir << "/{summary.json, posture.glb"
          << (o.report ? ", report.html}\n" : "}\n");
    return 0;
  } catch (const ScenarioError& e) {
    err << "dhsim posture: error: " << e.what() << "\n";
    return 2;
  } catch (const models::AvatarFileError& e) {
    err << "dhsim posture: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim posture: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim posture: failed: " << e.what() << "\n";
    return 1;
  }
}

const models::FieldRanges& postureFlagRanges() {
  static const models::FieldRanges ranges(
      "dhsim posture flags",
      {
          {"posture --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"posture --target", "m", -10.0, 10.0, "each coordinate of a target, ground"},
      });
  return ranges;
}

Subcommand addPostureCommand(CLI::App& dhsim) {
  auto o = std::make_shared<PostureCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "posture",
      "Predict the posture of an operator touching targets (least discomfort, displacement or "
      "effort); reached or not, residual distance, measures, joints near limits");
  command->add_option("--scenario", o->scenario,
                      "ergonomics scenario YAML file, or the built-in cab (seated "
                      "95th-percentile operator, left hand on the wheel, right index "
                      "fingertip on a panel button)");
  command->add_option("--out", o->out_dir, "results folder: summary.json, posture.glb");
  command->add_option("--sex", o->sex, "male or female (default male)");
  command->add_option("--percentile", o->percentile, "5, 50 or 95 (default 50)")
      ->check(documentedRange(postureFlagRanges(), "posture --percentile"));
  command->add_flag("--seated", o->seated, "seated in the built-in cab's seat (default: standing)");
  command->add_flag("--hands", o->hands,
                    "the 105-DOF avatar with hands (index_tip_r, thumb_tip_r, ...)");
  command->add_option("--target", o->targets,
                      "POINT=x,y,z: a point of the avatar and its target in ground, m "
                      "(repeatable)");
  command->add_option("--measure", o->measure,
                      "discomfort (default), displacement, effort or potential");
  command->add_flag("--json", o->json, "print one JSON object instead of the table");
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runPostureCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
