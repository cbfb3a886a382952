#pragma once
// `dhsim physiology`: integrate a physiology scenario, write its timeline, plots and summary.

#include <ostream>
#include <string>
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct PhysiologyCommandOptions {
  bool report = true;    ///< writes report.html with the result (--no-report: does not)
  std::string scenario;  ///< scenario YAML file (physiology/scenario_reader.h) or "hot-march"
  std::string out_dir;   ///< physiology.sto, *.png, summary.json
  bool quiet = false;    ///< no progress lines on stderr
};

/// Runs the command; returns the process exit code (0 ok, 2 bad input, 1 other failure). A failed
/// run leaves none of its files in out_dir.
int runPhysiologyCommand(const PhysiologyCommandOptions& options, std::ostream& out,
                         std::ostream& err);

/// Adds `dhsim physiology` with its flags to the command line `dhsim`.
Subcommand addPhysiologyCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
