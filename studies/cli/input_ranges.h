#pragma once
// The documented ranges of every number dhsim reads (models/field_range.h), as `dhsim ranges`
// prints them: those of the avatar file (models), of each study's scenario and flags (studies)
// and of the physiology scenario (physiology). docs/input-ranges.md is the Markdown output.

#include <string>
#include <vector>

#include "models/field_range.h"

namespace dhsim::studies {

/// The numeric flags of every command, named "<command> <flag>" ("lever --intervals"): each
/// command's own table (add<Study>Command's folder) in the order `dhsim --help` lists them.
const models::FieldRanges& commandLineRanges();

/// Every table, in the order `dhsim ranges` prints them.
std::vector<const models::FieldRanges*> allInputRanges();

/// All tables as one Markdown document (the content of docs/input-ranges.md).
std::string inputRangesMarkdown();

}  // namespace dhsim::studies
