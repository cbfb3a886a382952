#pragma once
// The built-in avatars scaled to the 50th-percentile male, built once per test binary, and the
// (hands, conversion) cases that parameterized tests run over.

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>

#include "engine/multibody/avatar_system.h"

namespace dhsim::test {

/// santos55 (false) or santos105_hands (true), 50th-percentile male.
std::shared_ptr<const models::AvatarModel> builtinAvatar(bool with_hands);
/// Its system with gravity only.
const engine::AvatarSystem& builtinSystem(bool with_hands, engine::Conversion conversion);

struct AvatarCase {
  bool with_hands;
  engine::Conversion conversion;
};
void PrintTo(const AvatarCase& c, std::ostream* os);
/// "Dof55PerDof", "Dof105Merged", ...
std::string caseName(const ::testing::TestParamInfo<AvatarCase>& info);

}  // namespace dhsim::test
