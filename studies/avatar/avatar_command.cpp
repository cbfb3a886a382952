#include "studies/avatar/avatar_command.h"

#include <filesystem>
#include <fstream>

#include "engine/multibody/avatar_system.h"
#include "engine/simulation/gltf_export.h"
#include "models/avatar_scaling.h"
#include "models/avatar_writer.h"
#include "studies/avatar/avatar_summary.h"
#include "studies/common/result_folder.h"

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
      if (o.report) folder.writeReportOnCommit(err);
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

}  // namespace dhsim::studies
