#include "studies/avatar/avatar_summary.h"

#include <Simbody.h>

#include <cstdio>
#include <sstream>

namespace dhsim::studies {

AvatarSummary summarizeAvatar(const engine::AvatarSystem& avatar) {
  const models::AvatarModel& model = avatar.model();
  AvatarSummary s;
  s.source = model.source();
  s.sex = models::toString(model.body().sex);
  s.stature_m = model.body().stature_m;
  s.mass_kg = model.totalMass_kg();
  const SimTK::State state = avatar.makeState();
  s.com_height_m = avatar.centerOfMass(state).z();
  s.dof = model.numDofs();
  s.bodies = avatar.numBodies();
  s.segments = static_cast<int>(model.segments().size());
  s.conversion = engine::toString(avatar.conversion());
  for (const models::Branch& b : model.branches()) s.branches.emplace_back(b.name, b.numDofs);
  for (const models::Segment& seg : model.segments()) {
    s.segment_rows.push_back({seg.name, seg.length_m(), seg.mass_kg});
  }
  return s;
}

nlohmann::json toJson(const AvatarSummary& s) {
  nlohmann::json j;
  j["source"] = s.source;
  j["sex"] = s.sex;
  j["stature_m"] = s.stature_m;
  j["mass_kg"] = s.mass_kg;
  j["com_height_m"] = s.com_height_m;
  j["com_height_fraction_of_stature"] = s.com_height_m / s.stature_m;
  j["dof"] = s.dof;
  j["bodies"] = s.bodies;
  j["segments"] = s.segments;
  j["conversion"] = s.conversion;
  j["branches"] = nlohmann::json::object();
  for (const auto& [name, count] : s.branches) j["branches"][name] = count;
  j["segment_table"] = nlohmann::json::array();
  for (const auto& row : s.segment_rows) {
    j["segment_table"].push_back(
        {{"name", row.name}, {"length_m", row.length_m}, {"mass_kg", row.mass_kg}});
  }
  return j;
}

std::string formatTable(const AvatarSummary& s) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "avatar  %s, %s, stature %.3f m, mass %.2f kg\n",
                s.source.c_str(), s.sex.c_str(), s.stature_m, s.mass_kg);
  out << line;
  std::snprintf(line, sizeof line, "        %d DOFs, %d Simbody bodies (%s), %d segments\n", s.dof,
                s.bodies, s.conversion.c_str(), s.segments);
  out << line;
  std::snprintf(line, sizeof line,
                "        CoM height %.3f m (%.3f x stature) standing neutral\n\n", s.com_height_m,
                s.com_height_m / s.stature_m);
  out << line;
  out << "branch              DOFs\n";
  for (const auto& [name, count] : s.branches) {
    std::snprintf(line, sizeof line, "%-18s %5d\n", name.c_str(), count);
    out << line;
  }
  out << "\nsegment             length_m   mass_kg\n";
  for (const auto& row : s.segment_rows) {
    std::snprintf(line, sizeof line, "%-18s %9.4f %9.4f\n", row.name.c_str(), row.length_m,
                  row.mass_kg);
    out << line;
  }
  return out.str();
}

}  // namespace dhsim::studies
