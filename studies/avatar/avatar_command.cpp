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
  const bool any_body_flag = o.sex || o.percentile || o.stature_m || o.mass_kg;
  if (description.body) {
    if (any_body_flag) {
      throw std::invalid_argument("--model " + description.source +
                                  " is already scaled; --sex, --percentile, --stature and --mass "
                                  "do not apply");
    }
    return std::nullopt;
  }
  const models::Sex sex = models::parseSex(o.sex.value_or("male"), "--sex");
  if (o.stature_m.has_value() != o.mass_kg.has_value()) {
    throw std::invalid_argument("--stature and --mass go together (got only " +
                                std::string(o.stature_m ? "--stature" : "--mass") + ")");
  }
  if (o.stature_m) {
    if (o.percentile) throw std::invalid_argument("--percentile conflicts with --stature/--mass");
    models::BodyDimensions body{sex, *o.stature_m, *o.mass_kg};
    models::validateBodyDimensions(body);
    return body;
  }
  return models::presetBody(sex, o.percentile.value_or(50));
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
  static const models::FieldRanges ranges(
      "dhsim avatar flags", {
                                {"avatar --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
                                {"avatar --stature", "m", 1.0, 2.3, "stature (with --mass)"},
                                {"avatar --mass", "kg", 20.0, 250.0, "body mass (with --stature)"},
                            });
  return ranges;
}

Subcommand addAvatarCommand(CLI::App& dhsim) {
  auto o = std::make_shared<AvatarCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "avatar",
      "Build a DH avatar scaled to a person; print its DOFs, segments, mass and CoM height");
  command->add_option("--sex", o->sex, "male or female (default male)");
  command
      ->add_option("--percentile", o->percentile,
                   "reference body: 5, 50 or 95 (default 50; male ISO 3411, female ANSUR II)")
      ->check(documentedRange(avatarFlagRanges(), "avatar --percentile"));
  command->add_option("--stature", o->stature_m, "stature, m (1.0-2.3; with --mass)")
      ->check(documentedRange(avatarFlagRanges(), "avatar --stature"));
  command->add_option("--mass", o->mass_kg, "body mass, kg (20-250; with --stature)")
      ->check(documentedRange(avatarFlagRanges(), "avatar --mass"));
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
