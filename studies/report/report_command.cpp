#include "studies/report/report_command.h"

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

}  // namespace dhsim::studies
