#pragma once
// What the studies' subcommands share in declaring their flags: a numeric flag checked against its
// documented range (models/field_range.h), the body flags, --quiet and --no-report.

#include <CLI/CLI.hpp>
#include <string>

#include "models/field_range.h"
#include "studies/common/body_flags.h"

namespace dhsim::studies {

/// Checks a numeric flag against its documented range, ranges.of(name) ("lever --intervals").
CLI::Validator documentedRange(const models::FieldRanges& ranges, const std::string& name);

/// --sex, --percentile, --stature and --mass into `body`, the numbers checked against their rows
/// of `ranges` ("<command> --percentile", ...: withBodyFlagRanges).
void addBodyFlags(CLI::App* command, BodyFlags& body, const models::FieldRanges& ranges);

/// --quiet: no progress lines on stderr.
void addQuietFlag(CLI::App* command, bool& quiet);

/// --no-report on a command that writes a result folder: clears `report`.
void addNoReportFlag(CLI::App* command, bool& report);

}  // namespace dhsim::studies
