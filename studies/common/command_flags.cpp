#include "studies/common/command_flags.h"

#include <cstdlib>

namespace dhsim::studies {

CLI::Validator documentedRange(const models::FieldRanges& ranges, const std::string& name) {
  const models::FieldRange& range = ranges.of(name);
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size())
          return "'" + text + "' is not a number";
        const std::string violation = models::rangeViolation(range, value);
        const size_t range_at = violation.find("must lie in ");
        if (violation.empty() || range_at == std::string::npos) return violation;
        return text + " is outside " + violation.substr(range_at + 12);
      },
      "in [" + models::numberText(range.min) + ", " + models::numberText(range.max) + "]");
}

void addBodyFlags(CLI::App* command, BodyFlags& body, const models::FieldRanges& ranges) {
  const std::string name = command->get_name();
  command->add_option("--sex", body.sex, "male or female (with --percentile, or alone)");
  command
      ->add_option("--percentile", body.percentile,
                   "reference body: 5, 50 or 95 (male ISO 3411, female ANSUR II)")
      ->check(documentedRange(ranges, name + " --percentile"));
  command->add_option("--stature", body.stature_m, "stature, m (with --mass)")
      ->check(documentedRange(ranges, name + " --stature"));
  command->add_option("--mass", body.mass_kg, "body mass, kg (with --stature)")
      ->check(documentedRange(ranges, name + " --mass"));
}

void addQuietFlag(CLI::App* command, bool& quiet) {
  command->add_flag("--quiet", quiet, "no progress lines on stderr");
}

void addNoReportFlag(CLI::App* command, bool& report) {
  command->add_flag("!--no-report", report,
                    "do not write report.html, the result as a page for a browser (dhsim report "
                    "DIR writes it later)");
}

}  // namespace dhsim::studies
