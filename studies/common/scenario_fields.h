#pragma once
// Reading the optional fields of one mapping of a scenario file: each setter checks the value
// (and its documented range, when the reader has the format's table) and names "section.key" in
// its errors.

#include <Eigen/Core>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "engine/optimal_control/collocation.h"
#include "models/field_range.h"
#include "models/yaml_reader.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

using ScenarioReader = models::YamlReader<ScenarioError>;

class ScenarioFields {
 public:
  /// Refuses keys of `node` outside `allowed`.
  ScenarioFields(const ScenarioReader& r, YAML::Node node, std::string name,
                 std::initializer_list<const char*> allowed)
      : r_(r), node_(std::move(node)), name_(std::move(name)) {
    r_.checkKeys(node_, name_, allowed);
  }
  YAML::Node get(const char* key, bool required = false) const {
    return r_.child(node_, name_, key, required);
  }
  std::string field(const char* key) const { return ScenarioReader::join(name_, key); }
  void positive(const char* key, double& out) const {
    if (YAML::Node n = get(key)) out = r_.positive(n, field(key));
  }
  void number(const char* key, double& out) const {
    if (YAML::Node n = get(key)) out = r_.number(n, field(key));
  }
  void nonNegative(const char* key, double& out) const {
    if (YAML::Node n = get(key)) {
      out = r_.number(n, field(key));
      if (out < 0.0)
        r_.fail(field(key), "= " + ScenarioReader::format(out) + ": must not be negative");
    }
  }
  void positiveInt(const char* key, int& out) const {
    if (YAML::Node n = get(key)) {
      out = r_.integer(n, field(key));
      if (out < 1) r_.fail(field(key), "= " + std::to_string(out) + ": must be at least 1");
    }
  }
  void text(const char* key, std::string& out) const {
    if (YAML::Node n = get(key)) out = r_.text(n, field(key));
  }
  void flag(const char* key, bool& out) const {
    if (YAML::Node n = get(key)) out = r_.boolean(n, field(key));
  }
  void vector3(const char* key, Eigen::Vector3d& out, bool required = false) const {
    if (YAML::Node n = get(key, required)) out = r_.vector3(n, field(key));
  }
  const ScenarioReader& reader() const { return r_; }

 private:
  const ScenarioReader& r_;
  YAML::Node node_;
  std::string name_;
};

/// The `ipopt:` mapping of a solver section into `options` (name -> value as text), each numeric
/// value checked against the range of "<field>.*".
inline void readIpoptOptions(const ScenarioReader& r, const YAML::Node& ipopt,
                             const std::string& field,
                             std::map<std::string, std::string>& options) {
  if (!ipopt.IsMap()) r.fail(field, "expected a mapping option: value");
  options.clear();
  for (const auto& item : ipopt) {
    const std::string key = r.key(item.first, field);
    double number = 0.0;
    if (YAML::convert<double>::decode(item.second, number))
      r.number(item.second, field + "." + key, false, field + ".*");
    options[key] = r.text(item.second, field + "." + key);
  }
}

/// `rows` and the rows of the `solver:` section the optimal-control scenarios share
/// (ScenarioSolver, studies/common/scenario_fields.h).
std::vector<models::FieldRange> withSolverSection(std::vector<models::FieldRange> rows);

/// The settings every optimal-control scenario's `solver:` section has.
struct ScenarioSolver {
  int max_iterations = 1000;
  double tolerance = 1e-6;             ///< Ipopt tol
  double constraint_tolerance = 1e-6;  ///< Ipopt constr_viol_tol
  double max_wall_s = 0.0;             ///< 0: none
  int threads = 1;                     ///< collocation worker threads; 0: one per core
  std::map<std::string, std::string> ipopt_options;  ///< further Ipopt options, as text
  bool exact_hessian = false;  ///< hessian: exact (CollocationOptions::exact_hessian)

  /// Collocation options with these settings, the others at their defaults.
  engine::CollocationOptions collocationOptions() const {
    engine::CollocationOptions options;
    options.ipopt.max_iterations = max_iterations;
    options.ipopt.tolerance = tolerance;
    options.ipopt.constraint_tolerance = constraint_tolerance;
    options.ipopt.max_wall_s = max_wall_s;
    options.ipopt.extra = ipopt_options;
    options.threads = threads;
    options.exact_hessian = exact_hessian;
    return options;
  }
};

/// Reads the ScenarioSolver keys of a solver section (max_iterations, tolerance,
/// constraint_tolerance, max_wall_s, threads, hessian, ipopt); the section's own keys are the
/// caller's.
inline void readScenarioSolver(const ScenarioFields& solver, ScenarioSolver& out) {
  const ScenarioReader& r = solver.reader();
  solver.positiveInt("max_iterations", out.max_iterations);
  solver.positive("tolerance", out.tolerance);
  solver.positive("constraint_tolerance", out.constraint_tolerance);
  solver.nonNegative("max_wall_s", out.max_wall_s);
  if (YAML::Node n = solver.get("threads")) {
    out.threads = r.integer(n, solver.field("threads"));
    if (out.threads < 0)
      r.fail(solver.field("threads"), "= " + std::to_string(out.threads) + ": must be >= 0");
  }
  if (YAML::Node n = solver.get("hessian")) {
    const std::string hessian = r.text(n, solver.field("hessian"));
    if (hessian != "exact" && hessian != "limited-memory")
      r.fail(solver.field("hessian"), "= '" + hessian + "': expected exact or limited-memory");
    out.exact_hessian = hessian == "exact";
  }
  if (YAML::Node ipopt = solver.get("ipopt"))
    readIpoptOptions(r, ipopt, solver.field("ipopt"), out.ipopt_options);
}

/// root[key], or an empty mapping when the file has no such section.
inline YAML::Node mapOrEmpty(const YAML::Node& root, const char* key) {
  return root[key] ? root[key] : YAML::Node(YAML::NodeType::Map);
}

}  // namespace dhsim::studies
