// Sweeps: the cases a sweep file makes (product and list designs, avatars in each study's section,
// the boundary set), bad sweep files named by field, and `dhsim sweep` run serially, on two local
// workers and on two MPI ranks, with a failing case and a resumed sweep.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "models/body_dimensions.h"
#include "studies/sweep/boundary_avatars.h"
#include "studies/sweep/sweep_file.h"
#include "tests/studies/study_test_support.h"

namespace {

using dhsim::test::freshDir;

namespace fs = std::filesystem;
using dhsim::studies::readSweepFile;
using dhsim::studies::SweepFile;
using dhsim::studies::SweepFileError;
using dhsim::test::CommandRun;
using dhsim::test::runDhsim;
using dhsim::test::runDhsimOnMpi;

fs::path writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The message of the SweepFileError a sweep file raises ("" if it raises none).
std::string sweepError(const std::string& text) {
  const fs::path file = writeFile(freshDir("bad") / "sweep.yaml", text);
  try {
    readSweepFile(file.string());
  } catch (const SweepFileError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepFile, TheProductOfTheAxesVariesTheLastFastest) {
  const fs::path file = writeFile(freshDir("product") / "sweep.yaml", R"(
study: posture
scenario: cab
axes:
  - {name: avatar, avatars: [{sex: female, percentile: 5}, {sex: male, stature_m: 1.8, mass_kg: 90}]}
  - {name: button_z, path: targets.1.position.2, values: [0.8, 0.9, 1.0]}
)");
  const SweepFile sweep = readSweepFile(file.string());
  ASSERT_EQ(sweep.cases.size(), 6u);
  EXPECT_EQ(sweep.cases[0].id, "case-0001");
  EXPECT_EQ(sweep.cases[0].labels, (std::vector<std::string>{"female p5", "0.8"}));
  EXPECT_EQ(sweep.cases[2].labels, (std::vector<std::string>{"female p5", "1.0"}));
  EXPECT_EQ(sweep.cases[3].labels, (std::vector<std::string>{"male 1.80 m 90.0 kg", "0.8"}));
  for (size_t c = 0; c < 6; ++c) {
    const YAML::Node& s = sweep.cases[c].scenario;
    EXPECT_DOUBLE_EQ(s["targets"][1]["position"][2].as<double>(), 0.8 + 0.1 * (c % 3));
    EXPECT_DOUBLE_EQ(s["targets"][1]["position"][0].as<double>(), 0.60);  // the rest kept
    EXPECT_TRUE(s["avatar"]["hands"].as<bool>());
    if (c < 3) {
      EXPECT_EQ(s["avatar"]["sex"].as<std::string>(), "female");
      EXPECT_EQ(s["avatar"]["percentile"].as<int>(), 5);
    } else {
      EXPECT_FALSE(s["avatar"]["percentile"]);
      EXPECT_DOUBLE_EQ(s["avatar"]["stature"].as<double>(), 1.8);
      EXPECT_DOUBLE_EQ(s["avatar"]["mass"].as<double>(), 90.0);
    }
  }
  // The base scenario itself is untouched.
  EXPECT_DOUBLE_EQ(sweep.base["targets"][1]["position"][2].as<double>(), 0.85);
  EXPECT_EQ(sweep.base["avatar"]["percentile"].as<int>(), 95);
}

TEST(SweepFile, AListedDesignAndThePersonOfAMarch) {
  const fs::path file = writeFile(freshDir("list") / "sweep.yaml", R"(
study: march
scenario: hot-march
axes:
  - {name: who, avatars: listed}
  - {name: load_kg, path: load.mass}
  - {name: air, path: environment}
design: list
cases:
  - {who: {sex: female, stature_m: 1.62, mass_kg: 61}, load_kg: 20, air: {air_temp_C: 20}}
  - {who: {sex: male, percentile: 95}, load_kg: 35, air: {air_temp_C: 35, wind_m_s: 2}}
)");
  const SweepFile sweep = readSweepFile(file.string());
  ASSERT_EQ(sweep.cases.size(), 2u);
  const YAML::Node& woman = sweep.cases[0].scenario["person"];
  EXPECT_EQ(woman["sex"].as<std::string>(), "female");
  EXPECT_DOUBLE_EQ(woman["stature_m"].as<double>(), 1.62);
  EXPECT_DOUBLE_EQ(woman["mass_kg"].as<double>(), 61.0);
  EXPECT_FALSE(woman["percentile"]);
  EXPECT_EQ(woman["age_years"].as<int>(), 25);  // the person's other fields kept
  EXPECT_EQ(sweep.cases[1].scenario["person"]["percentile"].as<int>(), 95);
  EXPECT_DOUBLE_EQ(sweep.cases[1].scenario["load"]["mass"].as<double>(), 35.0);
  EXPECT_EQ(sweep.cases[1].scenario["load"]["placement"].as<std::string>(), "backpack");
  // A whole section replaced: only the fields the case gives.
  const YAML::Node& air = sweep.cases[1].scenario["environment"];
  EXPECT_EQ(air.size(), 2u);
  EXPECT_DOUBLE_EQ(air["air_temp_C"].as<double>(), 35.0);
  EXPECT_DOUBLE_EQ(air["wind_m_s"].as<double>(), 2.0);
  EXPECT_EQ(sweep.cases[0].labels[2], "{air_temp_C: 20}");
}

TEST(SweepFile, APhysiologyPersonTakesAReferenceBodyAsItsStatureAndMass) {
  const fs::path dir = freshDir("physiology");
  writeFile(dir / "base.yaml", "person: {sex: male, age_years: 30}\nduration_s: 60\n");
  const fs::path file = writeFile(dir / "sweep.yaml", R"(
study: physiology
scenario: base.yaml
axes:
  - {name: who, avatars: [{sex: female, percentile: 95}]}
)");
  const SweepFile sweep = readSweepFile(file.string());
  ASSERT_EQ(sweep.cases.size(), 1u);
  const YAML::Node& person = sweep.cases[0].scenario["person"];
  const auto body = dhsim::models::presetBody(dhsim::models::Sex::Female, 95);
  EXPECT_EQ(person["sex"].as<std::string>(), "female");
  EXPECT_FALSE(person["percentile"]);
  EXPECT_DOUBLE_EQ(person["stature_m"].as<double>(), body.stature_m);
  EXPECT_DOUBLE_EQ(person["mass_kg"].as<double>(), body.mass_kg);
  EXPECT_EQ(person["age_years"].as<int>(), 30);
  EXPECT_EQ(sweep.cases[0].labels[0], "female p95");
}

TEST(SweepFile, TheBoundaryAvatarsSitAtTheWhoCutPoints) {
  const auto avatars = dhsim::studies::boundaryAvatars();
  ASSERT_EQ(avatars.size(), 18u);
  size_t i = 0;
  for (auto sex : {dhsim::models::Sex::Male, dhsim::models::Sex::Female}) {
    for (int percentile : {5, 50, 95}) {
      for (double bmi : {18.5, 25.0, 30.0}) {
        const auto& a = avatars[i++];
        EXPECT_EQ(a.body.sex, sex);
        EXPECT_DOUBLE_EQ(a.body.stature_m, dhsim::models::presetBody(sex, percentile).stature_m);
        EXPECT_NEAR(a.body.mass_kg / (a.body.stature_m * a.body.stature_m), bmi, 1e-12);
        EXPECT_NO_THROW(dhsim::models::validateBodyDimensions(a.body));
      }
    }
  }
}

TEST(SweepFile, BadSweepFilesNameTheField) {
  const std::string head = "study: posture\nscenario: cab\n";
  auto expectError = [&](const std::string& text, std::initializer_list<const char*> parts) {
    const std::string message = sweepError(text);
    ASSERT_FALSE(message.empty()) << text;
    for (const char* part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
  };
  expectError(head + "axes:\n  - {name: h, path: targets.1.height, values: [1]}\n",
              {"axes[0].path", "targets.1.height"});
  expectError(head + "axes:\n  - {name: h, path: targets.7.position, values: [1]}\n",
              {"axes[0].path", "targets.7", "2 items"});
  expectError(head + "axes:\n  - {name: h, path: measure, values: []}\n",
              {"axes[0].values", "non-empty"});
  expectError(head + "axes: []\n", {"axes", "non-empty"});
  expectError(
      head + "axes:\n  - {name: h, path: measure, values: [effort, displacement, effort]}\n",
      {"duplicate case"});
  expectError("study: sprint\nscenario: cab\naxes:\n  - {name: h, path: measure, values: [a]}\n",
              {"study", "'sprint'"});
  expectError(
      "study: posture\nscenario: no-such-scenario\naxes:\n  - {name: h, path: a, values: [1]}\n",
      {"scenario", "no-such-scenario"});
  expectError(
      "study: lever\nscenario: lever\naxes:\n"
      "  - {name: a, avatars: [{sex: male, stature_m: 1.8, mass_kg: 80}]}\n",
      {"axes[0].avatars[0]", "sex and a percentile only"});
  expectError(head + "axes:\n  - {name: a, avatars: [{sex: male, percentile: 40}]}\n",
              {"axes[0].avatars[0]", "40"});
  expectError(head + "axes:\n  - {name: h, path: measure}\ndesign: list\ncases:\n  - {g: 1}\n",
              {"cases[0].g", "no axis"});
  expectError(head +
                  "axes:\n  - {name: h, path: measure}\n  - {name: a, avatars: listed}\n"
                  "design: list\ncases:\n  - {h: effort}\n",
              {"cases[0]", "axis 'a'"});
  expectError(head + "axes:\n  - {name: h, path: measure, values: [effort]}\nmetrics: {x: y}\n",
              {"metrics.x", "JSON pointer"});
  expectError(head +
                  "axes:\n  - {name: h, path: measure, values: [effort]}\n"
                  "plots:\n  - {metric: effort, against: height}\n",
              {"plots[0].against", "'height' is not an axis"});
}

/// The sweep file of the command tests: the cab's operator, three bodies x two button heights,
/// and a third height on a measure the posture study does not know (a case that fails).
fs::path cabSweep(const fs::path& dir, bool with_failure) {
  std::string text = R"(
name: cab-test
study: posture
scenario: cab
axes:
  - name: avatar
    avatars: [{sex: male, percentile: 5}, {sex: female, percentile: 50}, {sex: male, percentile: 95}]
)";
  text += with_failure
              ? "  - {name: measure, path: measure, values: [discomfort, effort, comfort]}\n"
              : "  - {name: measure, path: measure, values: [discomfort, effort]}\n";
  text += "metrics: {button_residual_m: /residual_m/index_tip_r}\n";
  text +=
      "plots:\n  - {metric: discomfort, against: avatar}\n"
      "  - {metric: joint_displacement, against: measure}\n"
      "  - {metric: no_such_column, against: measure}\n";
  return writeFile(dir / "sweep.yaml", text);
}

TEST(SweepCommand, TwoWorkersGiveTheSerialTableAndEveryCaseItsOwnResult) {
  const fs::path dir = freshDir("workers");
  const fs::path file = cabSweep(dir, false);
  const CommandRun serial = runDhsim("sweep --scenario " + file.string() + " --out " +
                                     (dir / "one").string() + " --jobs 1");
  ASSERT_EQ(serial.exit_code, 0) << serial.output;
  EXPECT_NE(serial.output.find("6/6 cases done, 0 failed"), std::string::npos) << serial.output;
  const CommandRun pool = runDhsim("sweep --scenario " + file.string() + " --out " +
                                   (dir / "two").string() + " --jobs 2 --quiet");
  ASSERT_EQ(pool.exit_code, 0) << pool.output;
  EXPECT_EQ(pool.output.find("cases done"), std::string::npos) << pool.output;
  EXPECT_EQ(readText(dir / "one" / "sweep.csv"), readText(dir / "two" / "sweep.csv"));

  // Each row holds what the study says when the case is run alone.
  const nlohmann::json rows = nlohmann::json::parse(readText(dir / "two" / "sweep.json"))["rows"];
  ASSERT_EQ(rows.size(), 6u);
  for (const nlohmann::json& row : rows) {
    const std::string id = row["id"];
    const CommandRun alone = runDhsim(
        "posture --json --scenario " + (dir / "two" / "scenarios" / (id + ".yaml")).string(),
        "2>/dev/null");
    ASSERT_EQ(alone.exit_code, 0) << alone.output;
    const nlohmann::json j = nlohmann::json::parse(alone.output);
    EXPECT_EQ(row["status"], "ok");
    EXPECT_EQ(row["values"]["study_status"], j["status"]) << id;
    EXPECT_DOUBLE_EQ(row["values"]["stature_m"].get<double>(), j["stature_m"].get<double>());
    EXPECT_DOUBLE_EQ(row["values"]["button_residual_m"].get<double>(),
                     j["residual_m"]["index_tip_r"].get<double>());
    EXPECT_NEAR(row["values"]["discomfort"].get<double>(), j["discomfort"].get<double>(),
                1e-9 * (1 + std::abs(j["discomfort"].get<double>())));
  }
  // The plots: a column against each axis; one that no case has is said, not drawn.
  const nlohmann::json table = nlohmann::json::parse(readText(dir / "two" / "sweep.json"));
  EXPECT_EQ(table["plots"], nlohmann::json({"plots/discomfort_vs_avatar.png",
                                            "plots/joint_displacement_vs_measure.png"}));
  for (const std::string png : table["plots"]) {
    const std::string bytes = readText(dir / "two" / png);
    ASSERT_GT(bytes.size(), 1000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
  ASSERT_EQ(table["plots_skipped"].size(), 1u);
  EXPECT_NE(table["plots_skipped"][0].get<std::string>().find("no_such_column"), std::string::npos);
  EXPECT_NE(serial.output.find("no plot of no_such_column"), std::string::npos) << serial.output;
  EXPECT_EQ(rows[0]["axes"]["avatar"], "male p5");
  EXPECT_EQ(rows[1]["axes"]["measure"], "effort");
  EXPECT_DOUBLE_EQ(rows[0]["values"]["stature_m"].get<double>(), 1.55);
  EXPECT_DOUBLE_EQ(rows[5]["values"]["stature_m"].get<double>(), 1.88);
}

TEST(SweepCommand, TwoMpiRanksShareTheCasesAndGiveTheSerialTable) {
  const fs::path dir = freshDir("mpi");
  const fs::path file = cabSweep(dir, true);
  const CommandRun serial = runDhsim("sweep --quiet --jobs 1 --scenario " + file.string() +
                                     " --out " + (dir / "serial").string());
  ASSERT_EQ(serial.exit_code, 0) << serial.output;
  const CommandRun mpi =
      runDhsimOnMpi(2, "sweep --scenario " + file.string() + " --out " + (dir / "mpi").string());
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  EXPECT_NE(mpi.output.find("2 MPI ranks"), std::string::npos) << mpi.output;
  EXPECT_NE(mpi.output.find("9/9 cases done, 3 failed"), std::string::npos) << mpi.output;
  EXPECT_EQ(readText(dir / "mpi" / "sweep.csv"), readText(dir / "serial" / "sweep.csv"));
  std::set<std::string> ranks;
  const nlohmann::json table = nlohmann::json::parse(readText(dir / "mpi" / "sweep.json"));
  for (const nlohmann::json& row : table["rows"]) {
    const std::string worker = row["worker"];
    ranks.insert(worker.substr(0, worker.find(" on ")));
  }
  EXPECT_EQ(ranks, (std::set<std::string>{"rank 0", "rank 1"}));

  // One rank alone, resuming after two cases were lost.
  for (const char* id : {"case-0003", "case-0008"}) {
    fs::remove(dir / "mpi" / "records" / (std::string(id) + ".json"));
    fs::remove_all(dir / "mpi" / "cases" / id);
  }
  const CommandRun one = runDhsimOnMpi(
      1, "sweep --resume --scenario " + file.string() + " --out " + (dir / "mpi").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_NE(one.output.find("(7 complete, resumed), 1 MPI ranks"), std::string::npos) << one.output;
  EXPECT_EQ(readText(dir / "mpi" / "sweep.csv"), readText(dir / "serial" / "sweep.csv"));

  const CommandRun jobs = runDhsimOnMpi(
      1, "sweep --jobs 2 --scenario " + file.string() + " --out " + (dir / "mpi").string());
  EXPECT_EQ(jobs.exit_code, 2) << jobs.output;
  EXPECT_NE(jobs.output.find("--jobs 2: not with mpirun"), std::string::npos) << jobs.output;
}

TEST(SweepCommand, AFailedCaseIsARowWithItsReasonAndAResumeRunsOnlyWhatIsMissing) {
  const fs::path dir = freshDir("resume");
  const fs::path file = cabSweep(dir, true);
  const fs::path out = dir / "out";
  const CommandRun first =
      runDhsim("sweep --scenario " + file.string() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("9 cases, 3 failed"), std::string::npos) << first.output;
  const nlohmann::json rows = nlohmann::json::parse(readText(out / "sweep.json"))["rows"];
  ASSERT_EQ(rows.size(), 9u);
  for (const nlohmann::json& row : rows) {
    const bool bad = row["axes"]["measure"] == "comfort";
    EXPECT_EQ(row["status"], bad ? "failed" : "ok") << row.dump();
    if (bad) {
      EXPECT_EQ(row["exit_code"], 2);
      EXPECT_NE(row["reason"].get<std::string>().find("comfort"), std::string::npos) << row;
    }
  }

  // A sweep killed after some cases: two records and their folders gone.
  const std::string table = readText(out / "sweep.csv");
  for (const char* id : {"case-0002", "case-0006"}) {
    fs::remove(out / "records" / (std::string(id) + ".json"));
    fs::remove_all(out / "cases" / id);
  }
  fs::remove(out / "sweep.csv");
  const auto untouched = fs::last_write_time(out / "records" / "case-0001.json");
  const CommandRun resumed =
      runDhsim("sweep --scenario " + file.string() + " --out " + out.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("(7 complete, resumed)"), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find("9/9 cases done"), std::string::npos) << resumed.output;
  EXPECT_EQ(resumed.output.find("7/9 cases done"), std::string::npos) << resumed.output;
  EXPECT_EQ(fs::last_write_time(out / "records" / "case-0001.json"), untouched);
  EXPECT_TRUE(fs::exists(out / "cases" / "case-0002" / "summary.json"));
  EXPECT_EQ(readText(out / "sweep.csv"), table);
}

TEST(SweepCommand, AKilledSweepResumesWhereItStopped) {
  const fs::path dir = freshDir("killed");
  const fs::path file = cabSweep(dir, true);
  const CommandRun whole = runDhsim("sweep --quiet --jobs 2 --scenario " + file.string() +
                                    " --out " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  // Killed (SIGKILL: no clean-up) part of the way, once its first case has its record;
  // whatever it finished has its record.
  const fs::path out = dir / "killed";
  const std::string sweep_cmd = std::string(DHSIM_BINARY_DIR) +
                                "/bin/dhsim sweep --quiet --jobs 1 --scenario " + file.string() +
                                " --out " + out.string();
  FILE* started = popen((sweep_cmd + " > /dev/null 2>&1 & echo $!").c_str(), "r");
  ASSERT_NE(started, nullptr);
  long pid = 0;
  ASSERT_EQ(std::fscanf(started, "%ld", &pid), 1);
  pclose(started);
  auto records = [&] {
    size_t n = 0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(out / "records", ec))
      n += entry.path().extension() == ".json";
    return n;
  };
  for (int i = 0; i < 1200 && records() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(::kill(static_cast<pid_t>(pid), SIGKILL), 0) << "the sweep ended before it was killed";
  // The case it was running when killed carries on alone; let it end.
  for (int i = 0; i < 600; ++i) {
    // "[c]ases" matches the case's --out, not this shell's own command line.
    if (std::system(("pgrep -f '" + out.string() + "/[c]ases' > /dev/null").c_str()) != 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const size_t complete = records();
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
  EXPECT_LT(complete, 9u) << "the sweep ended before it was killed";
  const CommandRun resumed =
      runDhsim("sweep --resume --scenario " + file.string() + " --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  if (complete > 0) {
    EXPECT_NE(resumed.output.find("(" + std::to_string(complete) + " complete, resumed)"),
              std::string::npos)
        << resumed.output;
  }
  EXPECT_EQ(readText(out / "sweep.csv"), readText(dir / "whole" / "sweep.csv"));
}

TEST(SweepCommand, TheBuiltInExampleRunsByItsName) {
  const fs::path dir = freshDir("example");
  const CommandRun run = runDhsim("sweep --quiet --scenario cab-sweep --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("12 cases, 0 failed"), std::string::npos) << run.output;
  const nlohmann::json table = nlohmann::json::parse(readText(dir / "sweep.json"));
  EXPECT_EQ(table["plots"].size(), 2u);
  // A taller operator reaches the same button with less joint displacement (the plot's story).
  double smallest = 0, tallest = 0;
  for (const nlohmann::json& row : table["rows"]) {
    if (row["axes"]["button_z_m"] != "1.00") continue;
    if (row["axes"]["avatar"] == "female p5")
      smallest = row["values"]["joint_displacement"].get<double>();
    if (row["axes"]["avatar"] == "male p95")
      tallest = row["values"]["joint_displacement"].get<double>();
  }
  EXPECT_GT(smallest, tallest);
  // The sweep's report and every case's.
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  for (const nlohmann::json& row : table["rows"])
    EXPECT_TRUE(fs::exists(dir / "cases" / row["id"].get<std::string>() / "report.html"))
        << row["id"];

  // --no-report: none, for the sweep or its cases.
  const fs::path bare = freshDir("example_without_reports");
  const CommandRun quiet =
      runDhsim("sweep --quiet --no-report --scenario cab-sweep --out " + bare.string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_FALSE(fs::exists(bare / "report.html"));
  size_t reports = 0;
  for (const auto& e : fs::recursive_directory_iterator(bare))
    reports += e.path().filename() == "report.html";
  EXPECT_EQ(reports, 0u);
  EXPECT_EQ(readText(bare / "sweep.csv"), readText(dir / "sweep.csv"));
}

TEST(SweepCommand, BadInputIsNamedWithExitTwo) {
  const fs::path dir = freshDir("bad_input");
  const fs::path file = writeFile(
      dir / "sweep.yaml",
      "study: posture\nscenario: cab\naxes:\n  - {name: h, path: targets.1.size, values: [1]}\n");
  const CommandRun run =
      runDhsim("sweep --scenario " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("axes[0].path"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "sweep.csv"));

  fs::create_directories(dir / "papers");
  writeFile(dir / "papers" / "stranger.txt", "not a sweep");
  writeFile(dir / "papers" / "sweep.yaml", "a file of the same name as the sweep's copy");
  const CommandRun refused = runDhsim("sweep --scenario " + cabSweep(dir, false).string() +
                                      " --out " + (dir / "papers").string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("neither empty nor a dhsim sweep"), std::string::npos)
      << refused.output;

  const CommandRun jobs = runDhsim("sweep --scenario " + file.string() + " --out " +
                                   (dir / "out").string() + " --jobs 0");
  EXPECT_EQ(jobs.exit_code, 2);
  EXPECT_NE(jobs.output.find("--jobs"), std::string::npos) << jobs.output;
}

}  // namespace
