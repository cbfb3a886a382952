#include "studies/cli/command_line.h"

#include <CLI/CLI.hpp>

#include <vector>

#include "studies/avatar/avatar_command.h"
#include "studies/cli/input_ranges.h"
#include "studies/common/subcommand.h"
#include "studies/ergonomics/grasp_command.h"
#include "studies/ergonomics/posture_command.h"
#include "studies/ergonomics/reach_command.h"
#include "studies/fitness_test/fitness_test_command.h"
#include "studies/gait/gait_command.h"
#include "studies/lever/lever_command.h"
#include "studies/lever/verify_command.h"
#include "studies/march/march_command.h"
#include "studies/report/report_command.h"
#include "studies/simulate/simulate_command.h"
#include "studies/sweep/sweep_command.h"
#include "studies/timeline/endurance_command.h"
#include "studies/timeline/physiology_command.h"

namespace dhsim::studies {
namespace {

/// `dhsim ranges`: prints every table of documented ranges.
Subcommand addRangesCommand(CLI::App& dhsim) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* command = dhsim.add_subcommand(
      "ranges", "Print the documented range of every number dhsim reads (files and flags)");
  command->add_flag("--markdown", *markdown,
                    "one Markdown document (the content of docs/input-ranges.md)");
  return {command, [markdown](std::ostream& out, std::ostream&) {
            if (*markdown) {
              out << inputRangesMarkdown();
              return 0;
            }
            for (const models::FieldRanges* table : allInputRanges()) {
              out << table->format() << "\n";
              for (const models::FieldRange& r : table->ranges())
                out << "  " << r.field << "  [" << models::numberText(r.min) << ", "
                    << models::numberText(r.max) << "] " << r.unit << "\n";
            }
            return 0;
          }};
}

}  // namespace

struct CommandLine::Impl {
  std::unique_ptr<CLI::App> app;
  std::vector<Subcommand> subcommands;
};

CommandLine::CommandLine() : impl_(std::make_unique<Impl>()) {
  impl_->app.reset(new CLI::App(
      "dhsim: predicts how a particular person performs a physical task and what it costs "
      "them (DH digital human, Simbody, Ipopt, CVODE)"));
  CLI::App& dhsim = *impl_->app;
  dhsim.require_subcommand(1);
  for (auto add : {addAvatarCommand, addSimulateCommand, addPhysiologyCommand, addEnduranceCommand,
                   addLeverCommand, addVerifyCommand, addPostureCommand, addReachCommand,
                   addGraspCommand, addGaitCommand, addMarchCommand, addFitnessTestCommand,
                   addSweepCommand, addReportCommand, addRangesCommand})
    impl_->subcommands.push_back(add(dhsim));
}

CommandLine::~CommandLine() = default;

int CommandLine::parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    impl_->app->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return impl_->app->exit(e, out, err) == 0 ? 0 : 2;
  }
  return -1;
}

int CommandLine::run(std::ostream& out, std::ostream& err) {
  for (const Subcommand& command : impl_->subcommands) {
    if (*command.app) return command.run(out, err);
  }
  return 2;
}

}  // namespace dhsim::studies
