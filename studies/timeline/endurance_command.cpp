#include "studies/timeline/endurance_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "physiology/endurance.h"
#include "physiology/joint_group.h"

namespace dhsim::studies {
namespace {

struct WorkRest {
  double work_s = 0.0;
  double rest_s = 0.0;
};

double parseSeconds(const std::string& text, const std::string& whole, const char* what) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    throw std::invalid_argument("--rest = '" + whole + "': " + what + " '" + text +
                                "' is not a number (expected WORK_S,REST_S, e.g. 10,5)");
  }
  return value;
}

WorkRest parseWorkRest(const std::string& text) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw std::invalid_argument("--rest = '" + text +
                                "': expected two numbers WORK_S,REST_S (e.g. 10,5)");
  }
  WorkRest wr;
  wr.work_s = parseSeconds(text.substr(0, comma), text, "WORK_S");
  wr.rest_s = parseSeconds(text.substr(comma + 1), text, "REST_S");
  for (const auto& [name, value] : {std::pair{"work", wr.work_s}, std::pair{"rest", wr.rest_s}}) {
    const std::string violation =
        enduranceFlagRanges().violation(std::string("endurance --rest ") + name, value);
    if (!violation.empty()) {
      throw std::invalid_argument("--rest = '" + text +
                                  "': " + (std::string(name) == "work" ? "WORK_S " : "REST_S ") +
                                  violation);
    }
  }
  return wr;
}

std::string formatNumber(double value) {
  std::ostringstream os;
  os.precision(6);
  os << value;
  return os.str();
}

}  // namespace

int runEnduranceCommand(const EnduranceCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const physiology::JointGroup group = physiology::parseJointGroup(o.joint.c_str(), "--joint");
    if (!(o.load > 0.0 && o.load <= 1.0)) {
      throw std::invalid_argument("--load = " + formatNumber(o.load) +
                                  ": must be a fraction of maximum strength in (0, 1]");
    }
    std::optional<WorkRest> cycle;
    if (o.rest) cycle = parseWorkRest(*o.rest);
    const double endurance_s =
        cycle ? physiology::intermittentEnduranceTime_s(group, o.load, cycle->work_s, cycle->rest_s)
              : physiology::intermittentEnduranceTime_s(group, o.load, 1.0, 0.0);
    const bool sustainable = !std::isfinite(endurance_s);

    if (o.json) {
      nlohmann::json j;
      j["joint"] = physiology::toString(group);
      j["load"] = o.load;
      j["endurance_s"] = sustainable ? nlohmann::json(nullptr) : nlohmann::json(endurance_s);
      j["sustainable"] = sustainable;
      if (cycle) {
        j["work_s"] = cycle->work_s;
        j["rest_s"] = cycle->rest_s;
      }
      out << j.dump(2) << "\n";
      return 0;
    }
    const std::string task = std::string(physiology::toString(group)) + " at " +
                             formatNumber(100.0 * o.load) + "% of maximum" +
                             (cycle ? ", " + formatNumber(cycle->work_s) + " s on / " +
                                          formatNumber(cycle->rest_s) + " s off"
                                    : " (sustained)");
    if (sustainable) {
      out << task << ": no task failure within 1e6 s (the load can be held indefinitely)\n";
    } else {
      out << task << ": endurance " << formatNumber(endurance_s) << " s\n";
    }
    return 0;
  } catch (const std::invalid_argument& e) {
    err << "dhsim endurance: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim endurance: failed: " << e.what() << "\n";
    return 1;
  }
}

const models::FieldRanges& enduranceFlagRanges() {
  static const models::FieldRanges ranges(
      "dhsim endurance flags",
      {
          {"endurance --load", "1", 1e-6, 1.0, "target load, fraction of strength"},
          {"endurance --rest work", "s", 0.1, 86400.0, "hold time of an intermittent task"},
          {"endurance --rest rest", "s", 0.0, 86400.0, "rest time of an intermittent task"},
      });
  return ranges;
}

Subcommand addEnduranceCommand(CLI::App& dhsim) {
  auto o = std::make_shared<EnduranceCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "endurance",
      "Predicted endurance time, s, of an isometric hold (three-compartment fatigue model)");
  command
      ->add_option("--joint", o->joint,
                   "joint group: ankle, knee, hip, trunk, shoulder, elbow or hand")
      ->required();
  command->add_option("--load", o->load, "target load, fraction of maximum strength, (0, 1]")
      ->required()
      ->check(documentedRange(enduranceFlagRanges(), "endurance --load"));
  command->add_option(
      "--rest", o->rest,
      "WORK_S,REST_S: intermittent task, hold WORK_S seconds then rest REST_S seconds");
  command->add_flag("--json", o->json, "print one JSON object");
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runEnduranceCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
