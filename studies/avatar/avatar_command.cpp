#include "studies/avatar/avatar_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <filesystem>
#include <fstream>

#include "engine/multibody/avatar_system.h"
#include "engine/simulation/gltf_export.h"
#include "models/avatar_scaling.h"
#include "models/avatar_writer.h"
#include "studies/avatar/avatar_summary.h"
#include "studies/common/result_folder.h"
#include "studies/report/result_report.h"

namespace dhsim::studies {
namespace {

std::optional<models::BodyDimensions> chooseBody(const AvatarCommandOptions& o,
                                                 const models::AvatarDescription& description) {
  if (description.body) {
    if (o.body.any()) {
      throw std::invalid_argument("--model " + description.source +
                                  " is already scaled; --sex, --percentile, --stature and --mass "
                                  "do not apply");
    }
    return std::nullopt;
  }
  return bodyFromFlags(models::presetBody(models::Sex::Male, 50), o.body);
}

engine::Conversion parseConversion(const std::string& text) {
  if (text == "merged") return engine::Conversion::Merged;
  if (text == "per-dof") return engine::Conversion::PerDof;
  throw std::invalid_argument("--conversion = '" + text + "': expected 'merged' or 'per-dof'");
}

}  // namespace

int runAvatarCommand(const AvatarCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    if (o.model_path && o.hands)
      throw std::invalid_argument(
          "--hands applies to the built-in model only; drop --model or --hands");
    const std::string path = o.model_path.value_or(models::builtinAvatarPath(o.hands));
    const engine::Conversion conversion = parseConversion(o.conversion);
    const models::AvatarDescription description = models::loadAvatarDescription(path);
    auto model = std::make_shared<const models::AvatarModel>(
        models::scaleAvatar(description, chooseBody(o, description)));
    const engine::AvatarSystem avatar(model, conversion);
    const AvatarSummary summary = summarizeAvatar(avatar);
    const nlohmann::json json = toJson(summary);

    if (o.out_dir) {
      ResultFolder folder(*o.out_dir);
      if (o.report) writeReportOnCommit(folder, err);
      models::writeAvatarFile(*model, folder.path("avatar.yaml"));
      engine::exportPoseGlb(avatar, model->neutralPosture(), folder.path("avatar.glb"));
      folder.writeJson("summary.json", json);
      folder.commit();
    }
    if (o.json) {
      out << json.dump(2) << "\n";
    } else {
      out << formatTable(summary);
      if (o.out_dir)
        out << "\nwrote " << *o.out_dir << "/{avatar.yaml, avatar.glb, summary.json"
            << (o.report ? ", report.html}\n" : "}\n");
    }
    return 0;
  } catch (const models::AvatarFileError& e) {
    err << "dhsim avatar: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim avatar: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim avatar: failed: " << e.what() << "\n";
    return 1;
  }
}

const models::FieldRanges& avatarFlagRanges() {
  static const models::FieldRanges ranges("dhsim avatar flags", withBodyFlagRanges("avatar"));
  return ranges;
}

Subcommand addAvatarCommand(CLI::App& dhsim) {
  auto o = std::make_shared<AvatarCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "avatar",
      "Build a DH avatar scaled to a person; print its DOFs, segments, mass and CoM height");
  addBodyFlags(command, o->body, avatarFlagRanges());
  command->add_option("--model", o->model_path,
                      "avatar description file (YAML; default: built-in 55-DOF model)");
  command->add_flag("--hands", o->hands, "use the built-in model with 25-DOF hands (105 DOFs)");
  command->add_option(
      "--out", o->out_dir,
      "folder for avatar.yaml (scaled model), avatar.glb (neutral pose), summary.json");
  command->add_flag("--json", o->json, "print one JSON object instead of the table");
  command->add_option("--conversion", o->conversion,
                      "Simbody tree: merged (compound mobilizers, default) or per-dof (reference)");
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runAvatarCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
