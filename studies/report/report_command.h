#pragma once
// `dhsim report DIR`: writes DIR/report.html (studies/report/result_report.h) for a result folder
// or a sweep folder, however old. Every study also writes it at the end of its run, unless
// --no-report.

#include <ostream>
#include <string>
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct ReportCommandOptions {
  std::string dir;
};

/// Returns 0 once report.html is written (its path printed to `out`), 2 when DIR is not a result
/// or sweep folder, 1 when one of its files cannot be read or the page cannot be written.
int runReportCommand(const ReportCommandOptions& options, std::ostream& out, std::ostream& err);

/// Adds `dhsim report` with its flags to the command line `dhsim`.
Subcommand addReportCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
