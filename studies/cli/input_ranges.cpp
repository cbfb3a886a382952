#include "studies/cli/input_ranges.h"

#include "models/avatar_description.h"
#include "physiology/scenario_ranges.h"
#include "studies/avatar/avatar_command.h"
#include "studies/common/avatar_choice.h"
#include "studies/ergonomics/ergonomics_scenario.h"
#include "studies/ergonomics/posture_command.h"
#include "studies/fitness_test/fitness_test_command.h"
#include "studies/fitness_test/fitness_test_scenario.h"
#include "studies/gait/gait_command.h"
#include "studies/gait/gait_scenario.h"
#include "studies/lever/lever_command.h"
#include "studies/lever/lever_scenario.h"
#include "studies/march/march_command.h"
#include "studies/march/march_scenario.h"
#include "studies/simulate/simulation_scenario.h"
#include "studies/sweep/sweep_command.h"
#include "studies/timeline/endurance_command.h"

namespace dhsim::studies {

const models::FieldRanges& commandLineRanges() {
  static const models::FieldRanges ranges = [] {
    std::vector<models::FieldRange> rows;
    for (const models::FieldRanges* command :
         {&avatarFlagRanges(), &enduranceFlagRanges(), &leverFlagRanges(), &postureFlagRanges(),
          &gaitFlagRanges(), &marchFlagRanges(), &fitnessTestFlagRanges(), &sweepFlagRanges()})
      rows.insert(rows.end(), command->ranges().begin(), command->ranges().end());
    return models::FieldRanges("command-line flags", rows);
  }();
  return ranges;
}

std::vector<const models::FieldRanges*> allInputRanges() {
  return {&models::avatarFileRanges(),
          &avatarSectionRanges(),
          &simulationScenarioRanges(),
          &ergonomicsScenarioRanges(),
          &leverScenarioRanges(),
          &gaitScenarioRanges(),
          &marchScenarioRanges(),
          &fitnessTestScenarioRanges(),
          &physiology::physiologyScenarioRanges(),
          &commandLineRanges()};
}

std::string inputRangesMarkdown() {
  std::string out =
      "# dhsim input ranges\n\nEvery number dhsim reads, with the range it must lie in (both ends "
      "included). A number outside its range is refused with a message naming the file, the "
      "field and the value, and the command exits with status 2 before any work. `[]` stands "
      "for every element of a list, `*` for every key of a mapping. This file is the output of "
      "`dhsim ranges --markdown`.\n";
  for (const models::FieldRanges* r : allInputRanges()) out += "\n" + r->markdown();
  return out;
}

}  // namespace dhsim::studies
