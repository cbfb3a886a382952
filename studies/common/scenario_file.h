#pragma once
// A scenario file of any study: its errors, its top-level mapping, and the built-in scenarios
// (studies/scenarios/NAME.yaml) found by name.

#include <stdexcept>
#include <string>

namespace YAML {
class Node;
}

namespace dhsim::studies {

/// A malformed or non-physical scenario. what() names the file, the field and the value.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Path of a built-in scenario, or "" if `name` is none.
std::string builtinScenarioPath(const std::string& name);

/// The top-level mapping of a scenario file. Throws ScenarioError naming `path` when it cannot be
/// opened (the message lists `builtins`, the built-in scenario names), is not YAML or not a
/// mapping.
YAML::Node loadScenarioYaml(const std::string& path, const std::string& builtins);

}  // namespace dhsim::studies
