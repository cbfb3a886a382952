#include "studies/ergonomics/reach_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <cmath>
#include <cstdio>

#include "studies/common/result_folder.h"
#include "studies/ergonomics/ergonomics_scenario.h"
#include "studies/ergonomics/zone_differentiation.h"
#include "studies/ergonomics/zone_writers.h"
#include "studies/report/result_report.h"

namespace dhsim::studies {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) {
  nlohmann::json j = nlohmann::json::array();
  for (int a = 0; a < 3; ++a)
    j.push_back(std::isfinite(v[a]) ? nlohmann::json(v[a]) : nlohmann::json(nullptr));
  return j;
}

}  // namespace

int runReachCommand(const ReachCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const ErgonomicsScenario sc = loadErgonomicsScenario(o.scenario);
    if (!sc.reach)
      throw ScenarioError(sc.source + ": reach: missing section (point, lower, upper, resolution)");
    auto model = buildAvatarModel(sc.avatar);
    const engine::PostureProblem base = scenarioProblem(*model, sc);
    ZoneGrid grid;
    grid.point = sc.reach->point;
    grid.lower_G_m = sc.reach->lower_G_m;
    grid.upper_G_m = sc.reach->upper_G_m;
    for (int a = 0; a < 3; ++a) grid.resolution[a] = sc.reach->resolution[a];
    grid.measures = sc.reach->measures;
    grid.threads = sc.reach->threads;
    ResultFolder folder(o.out_dir);
    if (o.report) writeReportOnCommit(folder, err);
    int last_pct = -1;
    const ZoneResult z = differentiateZone(model, base, grid, [&](int done, int total) {
      const int pct = 100 * done / total;
      if (o.quiet || pct / 10 == last_pct / 10) return;
      last_pct = pct;
      char line[96];
      std::snprintf(line, sizeof line, "reach %s: %d / %d points (%d%%)\n", sc.name.c_str(), done,
                    total, pct);
      err << line << std::flush;
    });

    nlohmann::json j;
    j["scenario"] = sc.name;
    j["source"] = sc.source;
    j["status"] = "completed";
    j["point"] = grid.point;
    j["points"] = static_cast<int>(z.points_G_m.size());
    j["reachable"] = z.reachable_count;
    j["failed"] = z.failed;
    j["resolution"] = {z.resolution[0], z.resolution[1], z.resolution[2]};
    j["box"] = {{"lower", vec(grid.lower_G_m)}, {"upper", vec(grid.upper_G_m)}};
    j["envelope"] = {{"lower", vec(z.envelope_lower_G_m)}, {"upper", vec(z.envelope_upper_G_m)}};
    for (size_t m = 0; m < z.measures.size(); ++m)
      j["max"][z.measures[m]] =
          std::isfinite(z.max_value[m]) ? nlohmann::json(z.max_value[m]) : nlohmann::json(nullptr);
    j["stature_m"] = model->body().stature_m;
    j["threads"] = grid.threads;
    const nlohmann::json timing = {{"time_s", z.time_s}};
    writeZoneCsv(z, folder.path("points.csv"));
    writeZoneVti(z, folder.path("zone.vti"));
    for (size_t m = 0; m < z.measures.size(); ++m) {
      for (int iz = 0; iz < z.resolution[2]; ++iz) {
        const std::string name = z.measures[m] + "_z" + std::to_string(iz) + ".png";
        plotZoneSlice(z, static_cast<int>(m), iz, folder.path(name),
                      sc.name + ": " + grid.point + " " + z.measures[m]);
      }
    }
    folder.commitWithSummary(j, timing);
    j.update(timing);
    out << j.dump(2) << "\n";
    return 0;
  } catch (const ScenarioError& e) {
    err << "dhsim reach: error: " << e.what() << "\n";
    return 2;
  } catch (const models::AvatarFileError& e) {
    err << "dhsim reach: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim reach: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim reach: failed: " << e.what() << "\n";
    return 1;
  }
}

Subcommand addReachCommand(CLI::App& dhsim) {
  auto o = std::make_shared<ReachCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "reach",
      "Zone differentiation: posture, reachability and graded discomfort over a grid of targets");
  command
      ->add_option("--scenario", o->scenario,
                   "ergonomics scenario YAML file with a reach section, or the built-in cab-reach "
                   "(right index fingertip over a box in front of the seated operator)")
      ->required();
  command
      ->add_option("--out", o->out_dir,
                   "results folder: points.csv, zone.vti, one PNG per slice and measure, "
                   "summary.json")
      ->required();
  addQuietFlag(command, o->quiet);
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runReachCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
