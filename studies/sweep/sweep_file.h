#pragma once
// A sweep file: a base study with its base scenario, and the axes varied over it (`dhsim sweep`).
//
//   name: cab-population
//   study: posture               # march | gait | fitness-test | lever | posture | reach |
//                                # grasp | simulate | physiology
//   scenario: cab                # a built-in scenario's name, or a file (relative to this one)
//   axes:
//     - {name: avatar, avatars: boundary}   # the 18 boundary cases (boundary_avatars.h), or a
//     list:
//                                           # [{sex: female, percentile: 5},
//                                           #  {sex: male, stature_m: 1.80, mass_kg: 90}]
//     - {name: button_z, path: targets.1.position.2, values: [0.80, 0.90]}
//   design: product              # every combination (default), or `list` with
//   cases:                       # one map per case, each axis' value by its name (axes then give
//     - {avatar: {sex: male, percentile: 50}, button_z: 0.85}   # only name and path / avatars)
//   metrics: {button_residual_m: /residual_m/index_tip_r}       # optional (JSON pointers)
//   plots:                       # optional: PNGs of a table column against an axis, one line per
//     - {metric: discomfort, against: button_z}   # value of the other axes
//
// A path names a node of the base scenario, keys separated by dots and sequence items by their
// index from 0; it must exist in the base scenario, and a value may be any YAML node (a number, a
// list, a whole section). An avatar replaces the sex and the body (percentile, or stature and mass)
// of the scenario's avatar (`avatar:` of gait, lever, posture, reach, grasp and simulate; `person:`
// of march, fitness-test and physiology, which takes a reference body as its stature and mass) and
// keeps its other fields. The case table holds summary.json's top-level numbers,
// booleans and strings of every case (its own status as study_status), and the named `metrics`.

#include <yaml-cpp/yaml.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "studies/sweep/boundary_avatars.h"

namespace dhsim::studies {

/// A malformed sweep file. what() names the file, the field and the value.
class SweepFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A study a sweep can run: its command, where its scenario keeps the avatar, and the names of the
/// body's fields there.
struct SweepStudy {
  const char* command;      ///< the dhsim subcommand
  const char* avatar_key;   ///< "avatar" or "person"
  const char* stature_key;  ///< "" when the study takes percentiles only
  const char* mass_key;
  bool takes_percentile;  ///< false: a reference body is written as its stature and mass
  bool has_quiet;         ///< the command takes --quiet
};

struct SweepAxis {
  std::string name;
  std::string path;                  ///< empty for an avatar axis
  std::vector<YAML::Node> values;    ///< a path axis' values (product design)
  std::vector<SweepAvatar> avatars;  ///< an avatar axis' avatars (product design)
  bool isAvatarAxis() const { return path.empty(); }
};

/// One case: a value per axis, and the scenario it makes.
struct SweepCase {
  std::string id;                   ///< "case-0001", in the order of the design
  std::vector<std::string> labels;  ///< per axis: the value as the table prints it
  /// Per axis: the value as a number for plots (an avatar's stature, m; a numeric field's value;
  /// NaN for any other value).
  std::vector<double> numbers;
  YAML::Node scenario;
};

/// A plot of a table column against an axis.
struct SweepPlot {
  std::string metric;   ///< a column of the table
  std::string against;  ///< an axis name
};

struct SweepFile {
  std::string source;  ///< the sweep file's path
  std::string name;
  std::string study;
  const SweepStudy* study_spec = nullptr;
  std::string scenario_path;  ///< the base scenario file
  YAML::Node base;            ///< the base scenario
  std::vector<SweepAxis> axes;
  std::vector<SweepCase> cases;
  std::map<std::string, std::string> metrics;  ///< column -> JSON pointer into summary.json
  std::vector<SweepPlot> plots;
};

/// The studies a sweep can run (every command that takes a scenario).
const std::vector<SweepStudy>& sweepStudies();

/// Reads and checks a sweep file and builds its cases. Throws SweepFileError naming the field: an
/// unknown study, a base scenario that cannot be read, a path the base scenario lacks, an empty
/// axis, an avatar the study cannot take (lever: percentiles only), two cases alike, a list case
/// missing an axis.
SweepFile readSweepFile(const std::string& path);

/// The value of a node for the case table: a scalar as written, anything else as flow YAML.
std::string sweepLabel(const YAML::Node& value);

}  // namespace dhsim::studies
