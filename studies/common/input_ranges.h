#pragma once
// The documented ranges of the numbers in the studies' scenario files and on the command line
// (models/field_range.h). `dhsim ranges` prints every table dhsim has, these and those of the
// avatar file (models) and the physiology scenario (physiology); docs/input-ranges.md is the
// Markdown output.

#include <string>
#include <vector>

#include "models/field_range.h"

namespace dhsim::studies {

/// Most rows a forward simulation reports (duration / report_interval), before it starts.
constexpr double kMaxReportedStates = 1e6;
/// Most integration steps of the fixed-step integrator (duration / fixed_step).
constexpr double kMaxFixedSteps = 1e8;
/// Most grid points of a reach zone.
constexpr long kMaxZonePoints = 1'000'000;

/// The `avatar:` section shared by the simulate, posture, reach and grasp scenarios.
const models::FieldRanges& avatarSectionRanges();
const models::FieldRanges& simulationScenarioRanges();
const models::FieldRanges& ergonomicsScenarioRanges();
const models::FieldRanges& leverScenarioRanges();
const models::FieldRanges& gaitScenarioRanges();
const models::FieldRanges& marchScenarioRanges();
/// Numeric flags, named "<command> <flag>" ("lever --intervals").
const models::FieldRanges& commandLineRanges();

/// Every table, in the order `dhsim ranges` prints them.
std::vector<const models::FieldRanges*> allInputRanges();

/// All tables as one Markdown document (the content of docs/input-ranges.md).
std::string inputRangesMarkdown();

}  // namespace dhsim::studies
