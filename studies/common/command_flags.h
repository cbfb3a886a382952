#pragma once
// What the studies' subcommands share in declaring their flags: a numeric flag checked against its
// documented range (models/field_range.h), and --no-report.

#include <CLI/CLI.hpp>
#include <string>

#include "models/field_range.h"

namespace dhsim::studies {

/// Checks a numeric flag against its documented range, ranges.of(name) ("lever --intervals").
CLI::Validator documentedRange(const models::FieldRanges& ranges, const std::string& name);

/// --no-report on a command that writes a result folder: clears `report`.
void addNoReportFlag(CLI::App* command, bool& report);

}  // namespace dhsim::studies
