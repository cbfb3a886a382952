#include "studies/report/report_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <stdexcept>

#include "studies/report/result_report.h"

namespace dhsim::studies {

int runReportCommand(const ReportCommandOptions& options, std::ostream& out, std::ostream& err) {
  try {
    out << writeResultReport(options.dir) << "\n";
    return 0;
  } catch (const std::invalid_argument& e) {
    err << "dhsim report: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim report: failed: " << e.what() << "\n";
    return 1;
  }
}

Subcommand addReportCommand(CLI::App& dhsim) {
  auto o = std::make_shared<ReportCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "report",
      "Write DIR/report.html: a result or sweep folder as one page for a browser (summary, "
      "plots, a 3D viewer of the motion with the plot that follows it; works offline)");
  command->add_option("dir", o->dir, "result folder or sweep folder")->required();
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runReportCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
