#include "studies/common/avatar_choice.h"

#include "models/avatar_description.h"
#include "models/avatar_model.h"
#include "models/avatar_scaling.h"
#include "models/yaml_reader.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {
namespace {

using Reader = models::YamlReader<ScenarioError>;

}  // namespace

const models::FieldRanges& avatarSectionRanges() {
  static const models::FieldRanges ranges(
      "avatar section of the simulate, posture, reach and grasp scenarios",
      {
          {"avatar.stature", "m", 1.0, 2.3, "stature (with mass)"},
          {"avatar.mass", "kg", 20.0, 250.0, "body mass (with stature)"},
          {"avatar.percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
      });
  return ranges;
}

AvatarChoice readAvatarChoice(const std::string& file, const YAML::Node& avatar) {
  const Reader r(file, &avatarSectionRanges());
  const YAML::Node node = avatar ? avatar : YAML::Node(YAML::NodeType::Map);
  AvatarChoice out;
  r.checkKeys(node, "avatar", {"model", "hands", "sex", "percentile", "stature", "mass"});
  if (YAML::Node m = r.child(node, "avatar", "model", false))
    out.model_path = r.text(m, "avatar.model");
  if (YAML::Node h = r.child(node, "avatar", "hands", false))
    out.hands = r.boolean(h, "avatar.hands");
  const YAML::Node sex = r.child(node, "avatar", "sex", false),
                   pct = r.child(node, "avatar", "percentile", false),
                   stature = r.child(node, "avatar", "stature", false),
                   mass = r.child(node, "avatar", "mass", false);
  if (out.model_path && out.hands) r.fail("avatar.hands", "applies to the built-in model only");
  models::Sex s = models::Sex::Male;
  try {
    if (sex) s = models::parseSex(r.text(sex, "avatar.sex"), "avatar.sex");
    if (bool(stature) != bool(mass)) r.fail("avatar", "stature and mass go together");
    if (stature) {
      if (pct) r.fail("avatar.percentile", "conflicts with stature and mass");
      models::BodyDimensions body{s, r.number(stature, "avatar.stature"),
                                  r.number(mass, "avatar.mass")};
      models::validateBodyDimensions(body);
      out.body = body;
    } else if (pct || sex || !out.model_path) {
      out.body = models::presetBody(s, pct ? r.integer(pct, "avatar.percentile") : 50);
    }
  } catch (const std::invalid_argument& e) {
    r.fail("avatar", e.what());
  }
  return out;
}

std::shared_ptr<const models::AvatarModel> buildAvatarModel(const AvatarChoice& choice) {
  const std::string path = choice.model_path.value_or(models::builtinAvatarPath(choice.hands));
  const models::AvatarDescription description = models::loadAvatarDescription(path);
  return std::make_shared<const models::AvatarModel>(
      models::scaleAvatar(description, description.body ? std::nullopt : choice.body));
}

}  // namespace dhsim::studies
