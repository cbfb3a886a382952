#pragma once
// Scoring of the Army fitness tests from their published point tables, kept as data files with
// their sources (studies/fitness_test/scoring/: aft-2025.yaml, the Army Fitness Test of 1 June
// 2025; acft-2020.yaml, the six-event gender- and age-neutral ACFT). Each table row is
// [points, raw result needed]; a result scores the best row it meets or beats, as the tables say
// (no interpolation), and 0 below the last row. A sex, age or event the tables lack is reported,
// never guessed.

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dhsim::studies {

/// A malformed scoring file; what() names the file, the field and the value.
class FitnessScoringError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The events by the names the tables and summaries use.
const std::vector<std::string>& fitnessEventNames();

struct ScoringScale {
  std::string sex;  ///< "male", "female" or "any"
  int min_age_years = 0, max_age_years = 0;
  std::string version;  ///< the scale's own version label, when it differs from the test's
  /// event -> rows [points, raw], best first.
  std::map<std::string, std::vector<std::pair<int, double>>> events;
};

struct ScoringStandard {
  int minimum_event_points = 60;
  int minimum_total_points = 0;
  /// Every person is scored on this sex's scale ("male" for the AFT's combat standard); empty:
  /// their own.
  std::string scale_sex;
};

struct ScoringTable {
  std::string test;  ///< "aft", "acft-2020"
  std::string title;
  std::string file;
  std::vector<std::string> sources;
  std::map<std::string, std::string> units;   ///< event -> unit of the raw result
  std::map<std::string, bool> higher_better;  ///< event -> higher raw results are better
  std::map<std::string, ScoringStandard> standards;
  std::vector<ScoringScale> scales;
  std::vector<std::string> missing;  ///< what the tables lack, as the file says
};

/// Reads and checks a scoring file: every row's points strictly falling and its raw results
/// moving the better way, units and directions for every event. Throws FitnessScoringError.
ScoringTable readScoringTable(const std::string& path);
/// A built-in table by test name ("aft", "acft-2020"); throws std::invalid_argument naming the
/// flag value for another name.
const ScoringTable& scoringTable(const std::string& test);

struct EventScore {
  std::string event;
  double raw = 0.0;  ///< in the table's unit
  int points = 0;
  /// The scale used ("male 17-21", "any 17-200 (ACFT 3.0 plank)").
  std::string scale;
};

/// The score of `raw` (the table's unit) in `event` for a person of `sex` and `age_years` under
/// `standard`. Throws std::invalid_argument naming the value when the test has no such event or
/// standard, or the tables have no scale for the sex and age.
EventScore scoreEvent(const ScoringTable& table, const std::string& standard,
                      const std::string& sex, double age_years, const std::string& event,
                      double raw);

/// Whether the scored events pass the standard: every event at its minimum and the total at
/// its, with every event of the test scored. `failed` names what did not.
struct TestOutcome {
  int total_points = 0;
  bool passed = false;
  std::vector<std::string> failed;
};
TestOutcome testOutcome(const ScoringTable& table, const std::string& standard,
                        const std::vector<EventScore>& scores);

/// The events of a test in the order they are run.
std::vector<std::string> testEvents(const ScoringTable& table);

}  // namespace dhsim::studies
