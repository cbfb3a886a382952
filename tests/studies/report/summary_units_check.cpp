// Every name a dhsim result writes has its unit read whole: the report's unit table
// (studies/report/summary_tables.h: unitOfName) against a second reading of the name's suffix, a
// grammar of unit words, over the names of the summary.json, verification.json and sweep.json
// files of one result folder of every study (made by the ctest fixtures; DHSIM_STUDY_RESULTS).
//
// The grammar: a name's unit is its longest trailing run of words that reads as one numerator
// unit followed by denominator units ("cost_of_transport_J_kg_m": J per kg per m), shown as
// "J/(kg m)"; "steps" is a unit only over a time ("cadence_steps_min"), not alone
// ("physiology_steps" counts them).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "studies/report/summary_tables.h"

namespace {

namespace fs = std::filesystem;

/// Unit words and how a page shows them.
const std::map<std::string, std::string>& numerators() {
  static const std::map<std::string, std::string> words = {{"m", "m"},
                                                           {"s", "s"},
                                                           {"kg", "kg"},
                                                           {"N", "N"},
                                                           {"W", "W"},
                                                           {"J", "J"},
                                                           {"L", "L"},
                                                           {"h", "h"},
                                                           {"min", "min"},
                                                           {"ml", "mL"},
                                                           {"C", "\u00b0C"},
                                                           {"pct", "%"},
                                                           {"deg", "deg"},
                                                           {"rad", "rad"},
                                                           {"Nm", "N m"},
                                                           {"Ns", "N s"},
                                                           {"bpm", "bpm"},
                                                           {"kcal", "kcal"},
                                                           {"kJ", "kJ"},
                                                           {"km", "km"},
                                                           {"mm", "mm"},
                                                           {"cm", "cm"},
                                                           {"ms", "ms"},
                                                           {"m2", "m\u00b2"},
                                                           {"bw", "body weights"},
                                                           {"fraction", "fraction"},
                                                           {"steps", "steps"}};
  return words;
}
const std::set<std::string> kDenominators = {"s", "min", "h", "kg", "m", "m2", "km"};

std::vector<std::string> words(const std::string& name) {
  std::vector<std::string> out;
  std::stringstream ss(name);
  for (std::string w; std::getline(ss, w, '_');) out.push_back(w);
  return out;
}

/// The unit the grammar reads off `name`, "" for none.
std::string grammarUnit(const std::string& name) {
  const std::vector<std::string> w = words(name);
  std::string unit;
  // Longest valid run first: w[i] a numerator, w[i+1..] denominators; the first word is the
  // name's own (a name is never a bare unit).
  for (size_t i = 1; i < w.size(); ++i) {
    const auto num = numerators().find(w[i]);
    if (num == numerators().end()) continue;
    bool valid = true;
    for (size_t k = i + 1; k < w.size(); ++k) valid = valid && kDenominators.count(w[k]) > 0;
    if (!valid) continue;
    if (w[i] == "steps" && i + 1 == w.size()) continue;
    if (i + 1 == w.size()) return num->second;
    std::string below;
    for (size_t k = i + 1; k < w.size(); ++k)
      below += (below.empty() ? "" : " ") + numerators().at(w[k]);
    return num->second + "/" + (i + 2 == w.size() ? below : "(" + below + ")");
  }
  return unit;
}

void collectNames(const nlohmann::json& value, std::set<std::string>& names) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      names.insert(it.key());
      collectNames(*it, names);
    }
  } else if (value.is_array()) {
    for (const nlohmann::json& v : value) collectNames(v, names);
  }
}

fs::path resultsRoot() {
  const char* root = std::getenv("DHSIM_STUDY_RESULTS");
  return root ? fs::path(root) : fs::path();
}

TEST(SummaryUnits, TheGrammarReadsCompoundUnitsWhole) {
  EXPECT_EQ(grammarUnit("mean_vo2_L_min"), "L/min");
  EXPECT_EQ(grammarUnit("cost_of_transport_J_kg_m"), "J/(kg m)");
  EXPECT_EQ(grammarUnit("cadence_steps_min"), "steps/min");
  EXPECT_EQ(grammarUnit("physiology_steps"), "");
  EXPECT_EQ(grammarUnit("hip_flexion_r"), "");
  EXPECT_EQ(grammarUnit("peak_core_temp_C"), "\u00b0C");
}

TEST(SummaryUnits, EveryNameOfEveryStudysResultHasItsWholeUnit) {
  const fs::path root = resultsRoot();
  ASSERT_FALSE(root.empty()) << "DHSIM_STUDY_RESULTS names no folder (run through ctest)";
  // One result of every study that writes a result folder.
  for (const char* study : {"avatar", "simulate", "physiology", "lever", "posture", "reach",
                            "grasp", "gait", "march", "fitness_test", "sweep"})
    EXPECT_TRUE(fs::exists(root / study / "summary.json") ||
                fs::exists(root / study / "sweep.json"))
        << study << ": no result in " << root;
  std::set<std::string> names;
  int files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    const std::string file = e.path().filename().string();
    if (file != "summary.json" && file != "verification.json" && file != "sweep.json") continue;
    std::ifstream is(e.path());
    collectNames(nlohmann::json::parse(is), names);
    ++files;
  }
  EXPECT_GT(files, 10);
  for (const std::string& name : names)
    EXPECT_EQ(dhsim::studies::unitOfName(name), grammarUnit(name)) << name;
  // The names the report once read wrongly are among them.
  for (const char* name : {"mean_vo2_L_min", "metabolic_rate_W_kg", "cadence_steps_min"})
    EXPECT_EQ(names.count(name), 1u) << name;
}

}  // namespace
