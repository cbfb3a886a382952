#include "studies/common/scenario_file.h"

#include <filesystem>

#include "models/yaml_reader.h"

namespace dhsim::studies {

std::string builtinScenarioPath(const std::string& name) {
  if (name.find('/') != std::string::npos) return "";
  const std::filesystem::path path = std::filesystem::path(DHSIM_SCENARIOS_DIR) / (name + ".yaml");
  std::error_code ec;  // a name too long for a file name is no built-in scenario either
  return std::filesystem::is_regular_file(path, ec) ? path.string() : "";
}

YAML::Node loadScenarioYaml(const std::string& path, const std::string& builtins) {
  YAML::Node root;
  try {
    root = models::loadYamlFile(path);
  } catch (const YAML::BadFile&) {
    throw ScenarioError(path + ": cannot open the file (built-in scenarios: " + builtins + ")");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap())
    models::YamlReader<ScenarioError>(path).fail("(top level)", "expected a mapping");
  return root;
}

}  // namespace dhsim::studies
