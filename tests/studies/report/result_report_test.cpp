// report.html from result files alone: units read off the summary's names, numbers rounded for
// reading, every plot and motion embedded, the series and animation map each motion's cursor plot
// follows (a gait's stride, a march's stretches), the sweep's table linking its cases, the
// commands that write it and the input they refuse. The page in a real browser is tested by
// studies/report/report_viewer/test/browser/.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/simulation/trajectory_io.h"
#include "studies/common/result_folder.h"
#include "studies/common/time_series_plot.h"
#include "studies/report/report_html.h"
#include "studies/report/report_motions.h"
#include "studies/report/result_report.h"
#include "studies/report/summary_tables.h"
#include "tests/studies/study_test_support.h"

namespace {

using dhsim::test::freshDir;

namespace fs = std::filesystem;
using dhsim::studies::base64Encode;
using dhsim::studies::findReportMotions;
using dhsim::studies::numberForReading;
using dhsim::studies::resultReportHtml;
using dhsim::studies::unitOfName;

void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

std::string readText(const fs::path& file) {
  return dhsim::studies::readFileBytes(file.string());
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

/// A gait's ground reactions over one stride of `stride_s` starting at `t0_s`: a vertical force
/// that rises and falls once per foot, half a stride apart.
dhsim::engine::Trajectory strideReactions(double t0_s, double stride_s, int rows) {
  dhsim::engine::Trajectory t(
      {"foot_r/force_x_N", "foot_r/force_z_N", "foot_l/force_x_N", "foot_l/force_z_N"});
  for (int k = 0; k < rows; ++k) {
    const double phase = static_cast<double>(k) / (rows - 1);
    Eigen::VectorXd row(4);
    row << -50.0 * std::sin(2 * M_PI * phase), 800.0 * std::max(0.0, std::sin(2 * M_PI * phase)),
        50.0 * std::sin(2 * M_PI * phase), 800.0 * std::max(0.0, -std::sin(2 * M_PI * phase));
    t.append(t0_s + stride_s * phase, row);
  }
  return t;
}

/// A result folder as `dhsim gait` leaves it, with stand-ins for the solution: summary.json,
/// grf.sto, a motion.glb of arbitrary bytes, one plot as PNG and SVG, one as PNG only.
fs::path gaitFolder(const std::string& name) {
  const fs::path dir = freshDir(name);
  writeText(dir / "summary.json", R"({"status": "solved", "scenario": "walk", "speed_m_s": 1.34,
    "stride_time_s": 1.0836794004627798, "peak_vgrf_bw": [2.6535441336432783, 0.93],
    "peak_joint_torque_Nm": {"hip_flexion_r": 156.8021193200401},
    "verification": {"fell": false, "simulated_s": 3.25},
    "gaits": [{"speed_m_s": 1.2, "cadence_steps_min": 110.04}, {"speed_m_s": 1.4}]})");
  dhsim::engine::writeSto(strideReactions(0.25, 1.0836794004627798, 41), (dir / "grf.sto").string(),
                          {});
  writeText(dir / "motion.glb", std::string("glTF\x02\0\0\0 stands in for the motion", 32));
  const std::vector<double> x = {0.0, 0.5, 1.0};
  dhsim::studies::plotTimeSeries((dir / "joint_angles.png").string(), "Joint angles", "time (s)",
                                 "angle (deg)", x, {{0.0, 10.0, 5.0}}, {"hip_flexion_r"});
  fs::create_directories(dir / "plank");
  dhsim::studies::plotTimeSeries((dir / "plank" / "posture.png").string(), "Posture", "x (m)",
                                 "z (m)", x, {{1.0, 0.0, 1.0}});
  fs::remove(dir / "plank" / "posture.svg");
  return dir;
}

TEST(ResultReport, UnitsAreReadOffTheSummaryNames) {
  EXPECT_EQ(unitOfName("gait_speed_m_s"), "m/s");
  EXPECT_EQ(unitOfName("wall_s"), "s");
  EXPECT_EQ(unitOfName("cadence_steps_min"), "steps/min");
  EXPECT_EQ(unitOfName("duration_min"), "min");
  EXPECT_EQ(unitOfName("peak_core_temp_C"), "\u00b0C");
  EXPECT_EQ(unitOfName("metabolic_rate_W_kg"), "W/kg");
  EXPECT_EQ(unitOfName("metabolic_rate_W"), "W");
  EXPECT_EQ(unitOfName("cost_of_transport_J_kg_m"), "J/(kg m)");
  EXPECT_EQ(unitOfName("vo2max_ml_kg_min"), "mL/(kg min)");
  EXPECT_EQ(unitOfName("mean_vo2_L_min"), "L/min");  // not "min"
  EXPECT_EQ(unitOfName("sweat_L"), "L");
  EXPECT_EQ(unitOfName("stance_pct"), "%");
  EXPECT_EQ(unitOfName("peak_vgrf_bw"), "body weights");
  EXPECT_EQ(unitOfName("hip_flexion_r"), "");  // a joint's name ends in _r, no unit
  EXPECT_EQ(unitOfName("iterations"), "");
  EXPECT_EQ(unitOfName("_s"), "");  // a suffix alone is not a name
}

TEST(ResultReport, NumbersAreRoundedForReadingAndFilesEmbeddedExactly) {
  EXPECT_EQ(numberForReading(1.0836794004627798), "1.084");
  EXPECT_EQ(numberForReading(156.8021193200401), "156.8");
  EXPECT_EQ(numberForReading(-0.25), "-0.25");
  EXPECT_EQ(numberForReading(5.3123076213523746e-06), "5.312e-06");
  EXPECT_EQ(numberForReading(14400.0), "14400");
  EXPECT_EQ(numberForReading(0.0), "0");
  // RFC 4648, section 10.
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode(std::string("\0\xff\xfe", 3)), "AP/+");
  EXPECT_EQ(dhsim::studies::inlineSafe("a</script><\\/b"), "a<\\/script><\\/b");
}

TEST(ResultReport, TheSummaryIsTabledByNameWithUnitsAndFullValuesForSorting) {
  const nlohmann::json summary = nlohmann::json::parse(R"({"status": "solved",
    "stride_time_s": 1.0836794004627798, "peak_vgrf_bw": [2.6535441336432783, 0.93],
    "peak_joint_torque_Nm": {"hip_flexion_r": 156.8021193200401},
    "verification": {"fell": false, "replay": {"simulated_s": 3.25}},
    "gaits": [{"speed_m_s": 1.2, "cadence_steps_min": 110.04}, {"speed_m_s": 1.4}]})");
  const std::string html = dhsim::studies::summaryTablesHtml(summary);
  // Rounded for reading; the whole value, to the last bit, kept for sorting.
  std::smatch stride;
  ASSERT_TRUE(std::regex_search(
      html, stride,
      std::regex("<td>stride_time_s</td><td class=\"number\" data-sort=\"([^\"]+)\">1.084</td>"
                 "<td class=\"unit\">s</td>")))
      << html;
  EXPECT_EQ(std::stod(stride[1].str()), 1.0836794004627798);
  EXPECT_NE(html.find("<td>2.654, 0.93</td><td class=\"unit\">body weights</td>"),
            std::string::npos);
  // A nested object is a table of its own under its name; deeper ones under their dotted path.
  EXPECT_NE(html.find("<h3>peak_joint_torque_Nm</h3>"), std::string::npos);
  EXPECT_NE(html.find("<td>hip_flexion_r</td><td class=\"number\" data-sort=\""),
            std::string::npos);
  EXPECT_NE(html.find("<h3>verification.replay</h3>"), std::string::npos);
  // An array of objects: one row per element, a column per name with its unit in the header.
  EXPECT_NE(html.find("<h3>gaits</h3>"), std::string::npos);
  EXPECT_NE(html.find("<th>cadence_steps_min <span class=\"unit\">(steps/min)</span></th>"),
            std::string::npos);
  EXPECT_EQ(count(html, "<tr><td class=\"number\" data-sort=\"0\">0</td>"), 1u);
  EXPECT_EQ(count(html, "<tr><td class=\"number\" data-sort=\"1\">1</td>"), 1u);
  // Text is escaped.
  EXPECT_NE(dhsim::studies::summaryTablesHtml({{"message", "a < b & c"}}).find("a &lt; b &amp; c"),
            std::string::npos);
}

TEST(ResultReport, AGaitsCursorGoesRoundTheStrideOncePerStrideOfTheAnimation) {
  const fs::path dir = gaitFolder("gait_motion");
  const auto motions = findReportMotions(dir.string());
  ASSERT_EQ(motions.size(), 1u);
  const auto& m = motions.front();
  EXPECT_EQ(m.glb_file, "motion.glb");
  ASSERT_TRUE(m.plot.is_object());
  ASSERT_EQ(m.plot["panels"].size(), 2u);
  EXPECT_EQ(m.plot["panels"][0]["series"][0]["name"], "foot_r/force_z_N");
  EXPECT_EQ(m.plot["panels"][0]["series"][1]["name"], "foot_l/force_z_N");
  EXPECT_EQ(m.plot["panels"][1]["series"][0]["name"], "foot_r/force_x_N");
  const dhsim::engine::Trajectory grf = dhsim::engine::readSto((dir / "grf.sto").string(), {});
  ASSERT_EQ(m.plot["x"].size(), static_cast<size_t>(grf.numRows()));
  EXPECT_EQ(m.plot["x"][7].get<double>(), grf.time_s()[7]);
  EXPECT_EQ(m.plot["panels"][0]["series"][0]["y"][7].get<double>(), grf.value(7, 1));
  // The animation starts at the stride's start and repeats it: one period of the stride's length.
  EXPECT_NEAR(m.map["period_s"].get<double>(), 1.0836794004627798, 1e-12);
  EXPECT_EQ(m.map["anim_s"][0].get<double>(), 0.0);
  EXPECT_NEAR(m.map["x"][0].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(m.map["x"][1].get<double>() - m.map["x"][0].get<double>(),
              m.map["anim_s"][1].get<double>(), 1e-12);
}

TEST(ResultReport, AMarchsCursorCrossesEachStretchWhileItsGaitIsShown) {
  const fs::path dir = freshDir("march_motion");
  dhsim::engine::Trajectory march({"distance_m", "core_temp_C", "hr_bpm"});
  for (int minute = 0; minute <= 20; ++minute)
    march.append(60.0 * minute,
                 Eigen::Vector3d(78.0 * minute, 37.0 + 0.05 * minute, 90.0 + 2.0 * minute));
  dhsim::engine::writeSto(march, (dir / "march.sto").string(), {});
  writeText(dir / "motion.glb", "glTF");
  writeText(dir / "summary.json", R"({"status": "simulated", "motion": [
    {"gait": "gaits/00", "start_km": 0.0, "end_km": 0.39, "animation_start_s": 0.0,
     "animation_end_s": 2.2},
    {"gait": "gaits/01", "start_km": 0.39, "end_km": 1.56, "animation_start_s": 2.201,
     "animation_end_s": 4.3}]})");
  const auto motions = findReportMotions(dir.string());
  ASSERT_EQ(motions.size(), 1u);
  const auto& m = motions.front();
  ASSERT_TRUE(m.plot.is_object());
  EXPECT_EQ(m.plot["x_label"], "distance (km)");
  EXPECT_NEAR(m.plot["x"].back().get<double>(), 1.56, 1e-12);
  ASSERT_EQ(m.plot["panels"].size(), 2u);
  EXPECT_EQ(m.plot["panels"][0]["series"][0]["name"], "core_temp_C");
  EXPECT_EQ(m.plot["panels"][1]["series"][0]["name"], "hr_bpm");
  EXPECT_EQ(m.map["period_s"].get<double>(), 0.0);
  EXPECT_EQ(m.map["anim_s"], nlohmann::json({0.0, 2.2, 2.201, 4.3}));
  EXPECT_EQ(m.map["x"], nlohmann::json({0.0, 0.39, 0.39, 1.56}));
  // Under the viewer, which stretch is playing.
  ASSERT_EQ(m.captions.size(), 2u);
  EXPECT_EQ(m.captions[1]["start_s"].get<double>(), 2.201);
  EXPECT_EQ(m.captions[1]["end_s"].get<double>(), 4.3);
  EXPECT_EQ(m.captions[1]["text"], "km 0.39 to 1.56, walked with gaits/01");

  // A march folder from before the stretches were recorded: the motion without a plot.
  writeText(dir / "summary.json", R"({"status": "simulated"})");
  const auto old = findReportMotions(dir.string());
  ASSERT_EQ(old.size(), 1u);
  EXPECT_TRUE(old.front().plot.is_null());
  // Nor with a summary that is not an object.
  writeText(dir / "summary.json", "[1, 2]");
  const auto odd = findReportMotions(dir.string());
  ASSERT_EQ(odd.size(), 1u);
  EXPECT_TRUE(odd.front().plot.is_null());
}

TEST(ResultReport, ASimulationsCursorFollowsItsClockOverTheGroundReactions) {
  const fs::path dir = freshDir("simulation_motion");
  dhsim::engine::Trajectory forces(
      {"tau/hip_flexion_r", "grf/foot_r/x", "grf/foot_r/z", "grf/foot_l/z", "com/z"});
  for (int k = 0; k <= 10; ++k) {
    Eigen::VectorXd row(5);
    row << 1.0, 2.0, 300.0 + k, 400.0 - k, 0.9;
    forces.append(0.5 + 0.1 * k, row);
  }
  dhsim::engine::writeSto(forces, (dir / "forces.sto").string(), {});
  writeText(dir / "motion.glb", "glTF");
  writeText(dir / "summary.json", R"({"status": "duration"})");
  const auto motions = findReportMotions(dir.string());
  ASSERT_EQ(motions.size(), 1u);
  const auto& m = motions.front();
  ASSERT_TRUE(m.plot.is_object());
  ASSERT_EQ(m.plot["panels"].size(), 1u);
  ASSERT_EQ(m.plot["panels"][0]["series"].size(), 2u);
  EXPECT_EQ(m.plot["panels"][0]["series"][0]["name"], "grf/foot_r/z");
  EXPECT_EQ(m.plot["panels"][0]["series"][1]["name"], "grf/foot_l/z");
  EXPECT_EQ(m.map["period_s"].get<double>(), 0.0);  // played once, not a cycle
  EXPECT_NEAR(m.map["x"][0].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(m.map["anim_s"][1].get<double>(), 1.0, 1e-12);
}

TEST(ResultReport, TheLeversHandPathIsPlottedOnAxesOfAtLeastTenCentimetres) {
  const fs::path dir = freshDir("lever_motion");
  dhsim::engine::Trajectory path(
      {"hand/x_m", "hand/y_m", "hand/z_m", "handle/x_m", "handle/y_m", "handle/z_m"});
  for (int k = 0; k <= 12; ++k) {
    Eigen::VectorXd row(6);
    const double z = 1.04 - 0.4 * k / 12.0;
    row << 0.1 + 1e-5 * (k % 2), -0.3, z, 0.1, -0.3, z;
    path.append(2.0 * k / 12.0, row);
  }
  dhsim::engine::writeSto(path, (dir / "hand_path.sto").string(), {});
  writeText(dir / "motion.glb", "glTF");
  writeText(dir / "summary.json", R"({"status": "solved"})");
  const auto motions = findReportMotions(dir.string());
  ASSERT_EQ(motions.size(), 1u);
  const nlohmann::json& plot = motions.front().plot;
  ASSERT_EQ(plot["panels"].size(), 3u);
  for (const nlohmann::json& panel : plot["panels"]) {
    EXPECT_EQ(panel["min_span"].get<double>(), 0.10) << panel["y_label"];
    ASSERT_EQ(panel["series"].size(), 2u);
    EXPECT_EQ(panel["series"][0]["name"].get<std::string>().rfind("hand/", 0), 0u);
    EXPECT_EQ(panel["series"][1]["name"].get<std::string>().rfind("handle/", 0), 0u);
  }
  EXPECT_EQ(motions.front().map["period_s"].get<double>(), 0.0);
  EXPECT_EQ(motions.front().map["x"], nlohmann::json({0.0, 2.0}));
}

TEST(ResultReport, AVeryLongSeriesIsThinnedKeepingBothEnds) {
  std::vector<double> x(10001), y(10001);
  for (size_t i = 0; i < x.size(); ++i) x[i] = y[i] = static_cast<double>(i);
  const nlohmann::json spec = dhsim::studies::cursorPlotSpec("t", "x", x, {{"y", {"y"}, {y}}});
  ASSERT_LE(spec["x"].size(), dhsim::studies::kMaxPlotPoints + 1);
  EXPECT_EQ(spec["x"].front().get<double>(), 0.0);
  EXPECT_EQ(spec["x"].back().get<double>(), 10000.0);
  EXPECT_EQ(spec["x"], spec["panels"][0]["series"][0]["y"]);
}

TEST(ResultReport, ThePageEmbedsEveryPlotAndTheMotionAndReachesNoNetwork) {
  const fs::path dir = gaitFolder("gait_page");
  const std::string html = resultReportHtml(dir.string());
  // The SVG where there is one, the PNG otherwise, each embedded byte for byte.
  EXPECT_NE(html.find("<figure data-file=\"joint_angles.svg\"><img alt=\"joint_angles.svg\" "
                      "src=\"data:image/svg+xml;base64," +
                      base64Encode(readText(dir / "joint_angles.svg")) + "\""),
            std::string::npos);
  EXPECT_EQ(html.find("data-file=\"joint_angles.png\""), std::string::npos);
  EXPECT_NE(html.find("<figure data-file=\"plank/posture.png\"><img alt=\"plank/posture.png\" "
                      "src=\"data:image/png;base64," +
                      base64Encode(readText(dir / "plank" / "posture.png")) + "\""),
            std::string::npos);
  EXPECT_NE(html.find("<h3>plank/</h3>"), std::string::npos);
  EXPECT_NE(html.find(">" + base64Encode(readText(dir / "motion.glb")) + "</script>"),
            std::string::npos);
  // The viewer's script and style are inline, and nothing is fetched from anywhere.
  EXPECT_EQ(count(html, "<script"), count(html, "</script>"));
  EXPECT_EQ(count(html, "<script>"), 1u);
  EXPECT_NE(html.find("<style>"), std::string::npos);
  const std::regex remote(R"re((src|href)\s*=\s*["']?\s*(https?:|//))re", std::regex::icase);
  EXPECT_FALSE(std::regex_search(html, remote));
  EXPECT_NE(html.find("<h1>gait_page</h1>"), std::string::npos);
  EXPECT_NE(html.find("status-ok\">solved"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"grf.sto\">grf.sto</a>"), std::string::npos);
}

TEST(ResultReport, ASweepPageTablesItsCasesAndLinksEachCaseReport) {
  const fs::path dir = freshDir("sweep_page");
  writeText(dir / ".dhsim-sweep", "dhsim sweep s\n");
  writeText(dir / "sweep.json", R"({"name": "cab-sweep", "cases": 2, "failed": 1,
    "axes": [{"name": "button_z_m", "path": "targets.1.position.2"}],
    "rows": [
      {"id": "case-0001", "axes": {"button_z_m": "0.85"}, "status": "ok", "reason": "",
       "exit_code": 0, "wall_s": 0.1, "values": {"discomfort": 1.5191392334270226e-07,
       "dof": 105, "mass_kg": 76.5}},
      {"id": "case-0002", "axes": {"button_z_m": "1.00"}, "status": "failed",
       "reason": "out of <reach>", "exit_code": 1, "wall_s": 0.2,
       "values": {"dof": 105, "mass_kg": 76.5}}]})");
  writeText(dir / "cases" / "case-0001" / "report.html", "<!DOCTYPE html>");
  writeText(dir / "cases" / "case-0001" / "summary.json", "{}");
  const std::string html = resultReportHtml(dir.string());
  EXPECT_NE(html.find("<table class=\"sortable sweep\">"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"cases/case-0001/report.html\">case-0001</a>"), std::string::npos);
  EXPECT_EQ(html.find("cases/case-0002/report.html"), std::string::npos);  // it has none
  EXPECT_NE(html.find("data-sort=\"1.5191392334270226e-07\">1.519e-07</td>"), std::string::npos);
  EXPECT_NE(html.find("out of &lt;reach&gt;"), std::string::npos);
  // What every case has alike is said once, not given a column.
  EXPECT_NE(html.find("The same in every case: dof 105, mass_kg 76.5 kg"), std::string::npos);
  EXPECT_EQ(html.find("<th>dof"), std::string::npos);
  EXPECT_NE(html.find("<th>discomfort</th>"), std::string::npos);
  EXPECT_NE(html.find("1 failed"), std::string::npos);
  // The cases' own files are theirs: the sweep page lists its own.
  EXPECT_EQ(html.find("href=\"cases/case-0001/summary.json\""), std::string::npos);
}

TEST(ResultReport, AFailedRunsReportSaysWhy) {
  const fs::path dir = freshDir("failed") / "result";
  std::ostringstream warnings;
  {
    dhsim::studies::ResultFolder folder(dir.string());
    writeReportOnCommit(folder, warnings);
    folder.writeJson("partial.json", {{"not", "kept"}});
    folder.commitFailure({{"status", "failed"}, {"message", "Ipopt: Maximum_Iterations_Exceeded"}});
  }
  EXPECT_EQ(warnings.str(), "");
  const std::string html = readText(dir / "report.html");
  EXPECT_NE(html.find("status-failed\">failed"), std::string::npos);
  EXPECT_NE(html.find("<p class=\"problem\">Ipopt: Maximum_Iterations_Exceeded</p>"),
            std::string::npos);
  EXPECT_EQ(html.find("partial.json"), std::string::npos);
}

TEST(ReportCommand, EveryStudyWritesItUnlessAskedAndAnOldFolderGivesTheSamePage) {
  const fs::path dir = freshDir("command");
  const auto run = dhsim::test::runDhsim("avatar --out " + (dir / "avatar").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_TRUE(fs::exists(dir / "avatar" / "report.html"));
  const std::string written = readText(dir / "avatar" / "report.html");
  EXPECT_NE(written.find("<section class=\"motion\" id=\"motion-0\" data-file=\"avatar.glb\">"),
            std::string::npos);
  fs::remove(dir / "avatar" / "report.html");
  const auto again = dhsim::test::runDhsim("report " + (dir / "avatar").string(), "2>/dev/null");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output, (dir / "avatar" / "report.html").string() + "\n");
  EXPECT_EQ(readText(dir / "avatar" / "report.html"), written);

  const auto quiet = dhsim::test::runDhsim("avatar --no-report --out " + (dir / "bare").string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_TRUE(fs::exists(dir / "bare" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "bare" / "report.html"));
}

TEST(ReportCommand, AFolderThatIsNoResultIsRefusedAndABrokenSummaryNamed) {
  const fs::path dir = freshDir("refused");
  writeText(dir / "notes.txt", "not a result");
  const auto none = dhsim::test::runDhsim("report " + dir.string());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("is not a dhsim result folder (it has no summary.json)"),
            std::string::npos)
      << none.output;
  const auto missing = dhsim::test::runDhsim("report " + (dir / "absent").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("is not a folder"), std::string::npos) << missing.output;
  writeText(dir / "summary.json", "{\"status\": ");
  const auto broken = dhsim::test::runDhsim("report " + dir.string());
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.output.find((dir / "summary.json").string() + ": not JSON"), std::string::npos)
      << broken.output;
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  writeText(dir / "summary.json", "[1, 2]");
  const auto list = dhsim::test::runDhsim("report " + dir.string());
  EXPECT_EQ(list.exit_code, 1);
  EXPECT_NE(list.output.find((dir / "summary.json").string() + ": not a JSON object"),
            std::string::npos)
      << list.output;
  // A sweep table of the wrong shape is named, not a crash.
  const fs::path sweep = freshDir("refused_sweep");
  writeText(sweep / ".dhsim-sweep", "dhsim sweep s\n");
  writeText(sweep / "sweep.json", R"({"name": "s", "axes": [3], "rows": []})");
  const auto shape = dhsim::test::runDhsim("report " + sweep.string());
  EXPECT_EQ(shape.exit_code, 1);
  EXPECT_NE(shape.output.find((sweep / "sweep.json").string() + ": not a sweep table"),
            std::string::npos)
      << shape.output;
}

}  // namespace
