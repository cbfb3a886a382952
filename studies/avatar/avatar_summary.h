#pragma once
// The headline numbers of a scaled avatar, as a table for people and JSON for programs.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"

namespace dhsim::studies {

struct AvatarSummary {
  std::string source;
  std::string sex;
  double stature_m = 0.0;
  double mass_kg = 0.0;       ///< sum of the segment masses
  double com_height_m = 0.0;  ///< whole-body CoM height in the neutral posture
  int dof = 0;
  int bodies = 0;  ///< Simbody mobilized bodies
  int segments = 0;
  std::string conversion;
  std::vector<std::pair<std::string, int>> branches;  ///< name -> DOF count
  struct SegmentRow {
    std::string name;
    double length_m = 0.0;
    double mass_kg = 0.0;
  };
  std::vector<SegmentRow> segment_rows;
};

AvatarSummary summarizeAvatar(const engine::AvatarSystem& avatar);
nlohmann::json toJson(const AvatarSummary& summary);
std::string formatTable(const AvatarSummary& summary);

}  // namespace dhsim::studies
