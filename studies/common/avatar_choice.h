#pragma once
// The `avatar:` section that the simulate, posture, reach, grasp and gait scenarios share: a
// built-in model (with or without hands) or a model file, and the body it is scaled to.

#include <memory>
#include <optional>
#include <string>

#include "models/body_dimensions.h"
#include "models/field_range.h"

namespace YAML {
class Node;
}
namespace dhsim::models {
class AvatarModel;
}

namespace dhsim::studies {

struct AvatarChoice {
  std::optional<std::string> model_path;
  bool hands = false;
  std::optional<models::BodyDimensions> body;  ///< absent for an already scaled model file
};

/// The documented ranges of the `avatar:` section's numbers.
const models::FieldRanges& avatarSectionRanges();

/// The `avatar:` section of scenario file `file` ({sex, percentile} | {sex, stature, mass} |
/// {model: FILE} [, hands]); an absent node is the 50th-percentile male. Throws ScenarioError.
AvatarChoice readAvatarChoice(const std::string& file, const YAML::Node& avatar);

/// The scaled model of a choice: its file (or the built-in santos55 / santos105_hands) scaled to
/// its body, unless the file is already scaled.
std::shared_ptr<const models::AvatarModel> buildAvatarModel(const AvatarChoice& choice);

}  // namespace dhsim::studies
