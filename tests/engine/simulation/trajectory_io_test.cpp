// Trajectory .sto and CSV files: round trips (exact, or exact up to the degree conversion), the
// OpenSim header, files in the style OpenSim writes, line-numbered errors and atomic writes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/simulation/trajectory_io.h"
#include "models/avatar_scaling.h"

namespace dhsim::engine {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

/// A fresh folder per test, removed afterwards.
class TrajectoryIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("dhsim_trajectory_io_" + std::string(info->name()) + "_" +
                                        std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> filesInDir() const {
    std::vector<std::string> names;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir_)) {
      names.push_back(entry.path().filename().string());
    }
    return names;
  }

  fs::path dir_;
};

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

bool isAngularForTest(const std::string& column) {
  return column == "q/knee_flexion_r" || column == "u/knee_flexion_r" ||
         column == "udot/knee_flexion_r";
}

/// Mixed angular (q, u, udot of a revolute joint) and non-angular (m, N m, N) columns with
/// awkward values: thirds, tiny, huge, negative zero, a subnormal.
Trajectory mixedTrajectory() {
  Trajectory t({"q/knee_flexion_r", "u/knee_flexion_r", "udot/knee_flexion_r", "q/pelvis_tz",
                "tau/knee_flexion_r", "force/contact_heel_r_z"});
  for (int i = 0; i < 25; ++i) {
    const double time = 0.1 + i / 3.0;
    Eigen::VectorXd row(6);
    row << std::sin(time) * 2.1, 1.0 / (i + 3.0) - 0.2, -1e-9 * std::exp(time), 0.53 + 1e-17 * i,
        i == 0 ? -0.0 : 1e300 / (i * 7.0), i == 1 ? 4.9e-324 : -std::sqrt(2.0) * i;
    t.append(time, row);
  }
  return t;
}

/// Runs `read` and checks it throws a TrajectoryFileError naming `path`, `line` and each of
/// `words`.
void expectFileError(const std::function<void()>& read, const std::string& path, int line,
                     const std::vector<std::string>& words) {
  try {
    read();
    ADD_FAILURE() << "no error for " << path << " (expected one at line " << line << ")";
  } catch (const TrajectoryFileError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_EQ(e.line(), line) << message;
    if (line > 0) {
      EXPECT_NE(message.find("line " + std::to_string(line) + ":"), std::string::npos) << message;
    }
    for (const std::string& word : words) {
      EXPECT_NE(message.find(word), std::string::npos) << "'" << word << "' not in: " << message;
    }
  }
}

TEST_F(TrajectoryIo, StoRoundTripConvertsOnlyAngularColumns) {
  const Trajectory t = mixedTrajectory();
  const std::string path = file("mixed.sto");
  writeSto(t, path, isAngularForTest);

  // The file holds degrees for the angular columns, SI for the others.
  const std::vector<std::string> text = lines(readText(path));
  ASSERT_GT(text.size(), 9u);
  std::istringstream first_row(text[7]);
  double time = 0, q_deg = 0, u_deg = 0, udot_deg = 0, z = 0;
  first_row >> time >> q_deg >> u_deg >> udot_deg >> z;
  EXPECT_NEAR(q_deg, t.value(0, 0) * 180.0 / kPi, 1e-12 * std::abs(q_deg));
  EXPECT_NEAR(u_deg, t.value(0, 1) * 180.0 / kPi, 1e-12 * std::abs(u_deg));
  EXPECT_NEAR(udot_deg, t.value(0, 2) * 180.0 / kPi, 1e-12 * std::abs(udot_deg));
  EXPECT_EQ(z, t.value(0, 3));

  const Trajectory back = readSto(path, isAngularForTest);
  ASSERT_EQ(back.columns(), t.columns());
  ASSERT_EQ(back.numRows(), t.numRows());
  for (int r = 0; r < t.numRows(); ++r) {
    EXPECT_EQ(bits(back.time_s()[r]), bits(t.time_s()[r])) << r;
    for (int c = 0; c < t.numColumns(); ++c) {
      if (isAngularForTest(t.columns()[c])) {
        EXPECT_NEAR(back.value(r, c), t.value(r, c), 1e-12 * std::abs(t.value(r, c)))
            << r << " " << t.columns()[c];
      } else {
        EXPECT_EQ(bits(back.value(r, c)), bits(t.value(r, c))) << r << " " << t.columns()[c];
      }
    }
  }
  // Read without the predicate, the angular columns stay in degrees.
  const Trajectory raw = readSto(path, nullptr);
  EXPECT_NEAR(raw.value(3, 0), t.value(3, 0) * 180.0 / kPi, 1e-12 * std::abs(raw.value(3, 0)));
}

TEST_F(TrajectoryIo, StoHeaderHasTheOpenSimFieldsInOrder) {
  const Trajectory t = mixedTrajectory();
  const std::string path = file("header.sto");
  writeSto(t, path, isAngularForTest, "knee_motion", {{"DataType", "double"}, {"model", "m55"}});
  const std::vector<std::string> text = lines(readText(path));
  ASSERT_EQ(text.size(), 9u + t.numRows());
  EXPECT_EQ(text[0], "knee_motion");
  EXPECT_EQ(text[1], "version=1");
  EXPECT_EQ(text[2], "nRows=25");
  EXPECT_EQ(text[3], "nColumns=7");
  EXPECT_EQ(text[4], "inDegrees=yes");
  EXPECT_EQ(text[5], "DataType=double");
  EXPECT_EQ(text[6], "model=m55");
  EXPECT_EQ(text[7], "endheader");
  EXPECT_EQ(text[8],
            "time\tq/knee_flexion_r\tu/knee_flexion_r\tudot/knee_flexion_r\tq/pelvis_tz\t"
            "tau/knee_flexion_r\tforce/contact_heel_r_z");
  for (size_t i = 9; i < text.size(); ++i) {
    EXPECT_EQ(std::count(text[i].begin(), text[i].end(), '\t'), 6) << text[i];
  }
  EXPECT_EQ(readSto(path, isAngularForTest).numRows(), 25);
}

TEST_F(TrajectoryIo, StoInDegreesIsHonored) {
  const std::string body =
      "endheader\n"
      "time\tq/knee_flexion_r\tq/pelvis_tz\n"
      "0\t90\t0.5\n"
      "0.5\t-45\t0.25\n";
  const std::string radians = file("radians.sto");
  writeText(radians, "hand\nversion=1\nnRows=2\nnColumns=3\ninDegrees=no\n" + body);
  const Trajectory r = readSto(radians, isAngularForTest);
  EXPECT_EQ(r.value(0, 0), 90.0);
  EXPECT_EQ(r.value(1, 0), -45.0);
  EXPECT_EQ(r.value(0, 1), 0.5);

  const std::string degrees = file("degrees.sto");
  writeText(degrees, "hand\ninDegrees=YES\nversion=1\n" + body);
  const Trajectory d = readSto(degrees, isAngularForTest);
  EXPECT_NEAR(d.value(0, 0), kPi / 2, 1e-15);
  EXPECT_NEAR(d.value(1, 0), -kPi / 4, 1e-15);
  EXPECT_EQ(d.value(0, 1), 0.5);
  EXPECT_EQ(d.value(1, 1), 0.25);
}

TEST_F(TrajectoryIo, ReadsFilesInTheStyleOpenSimWrites) {
  // An analysis result as OpenSim's Storage writes it (free text in the header, a trailing tab),
  // with extra key=value lines and Windows line ends.
  const std::string analysis = file("ik.mot");
  writeText(analysis,
            "Coordinates\r\n"
            "version=1\r\n"
            "nRows=3\r\n"
            "nColumns=4\r\n"
            "inDegrees=yes\r\n"
            "DataType=double\r\n"
            "OpenSimVersion=4.4-2022-07-23-0e9fedc\r\n"
            "\r\n"
            "Units are S.I. units (second, meters, Newtons, ...)\r\n"
            "If the header above contains a line with 'inDegrees', this indicates whether "
            "rotational values are in degrees (yes) or radians (no).\r\n"
            "\r\n"
            "endheader\r\n"
            "time\tpelvis_tilt\tknee_angle_r\tpelvis_ty\t\r\n"
            "      0.00000000\t     -2.50000000\t     30.00000000\t      0.93000000\t\r\n"
            "      0.01000000\t     -2.40000000\t     31.50000000\t      0.93100000\r\n"
            "\r\n"
            "      0.02000000  -2.30000000     +3.3e1  9.32e-1\r\n");
  const auto opensim_angular = [](const std::string& c) { return c != "pelvis_ty"; };
  const Trajectory t = readSto(analysis, opensim_angular);
  ASSERT_EQ(t.columns(), (std::vector<std::string>{"pelvis_tilt", "knee_angle_r", "pelvis_ty"}));
  ASSERT_EQ(t.numRows(), 3);
  EXPECT_EQ(t.time_s()[2], 0.02);
  EXPECT_NEAR(t.value(0, 0), -2.5 * kPi / 180, 1e-15);
  EXPECT_NEAR(t.value(2, 1), 33.0 * kPi / 180, 1e-15);
  EXPECT_EQ(t.value(1, 2), 0.931);

  // A TimeSeriesTable file (version 3, no name line, no nRows), keys in another order.
  const std::string table = file("states.sto");
  writeText(table,
            "DataType=double\n"
            "inDegrees=no\n"
            "OpenSimVersion=4.4\n"
            "version=3\n"
            "endheader\n"
            "time /jointset/knee_r/knee_angle_r/value /jointset/knee_r/knee_angle_r/speed\n"
            "0 0.5 -1\n"
            "1 0.75 -2\n");
  const Trajectory s = readSto(table, [](const std::string&) { return true; });
  ASSERT_EQ(s.numColumns(), 2);
  EXPECT_EQ(s.columns()[1], "/jointset/knee_r/knee_angle_r/speed");
  EXPECT_EQ(s.value(1, 0), 0.75);
  EXPECT_EQ(s.value(1, 1), -2.0);
}

TEST_F(TrajectoryIo, CsvRoundTripIsBitExact) {
  // Random bit patterns cover every exponent, subnormals and negative zero.
  std::mt19937_64 rng(20240607);
  std::vector<std::string> names;
  for (int c = 0; c < 8; ++c) names.push_back("x/column_" + std::to_string(c));
  Trajectory t(names);
  int added = 0;
  for (int r = 0; added < 200; ++r) {
    Eigen::VectorXd row(8);
    for (int c = 0; c < 8; ++c) {
      double v = 0;
      do {
        const std::uint64_t b = rng();
        std::memcpy(&v, &b, sizeof v);
      } while (!std::isfinite(v));
      row[c] = v;
    }
    if (r == 0) row[0] = -0.0;
    t.append(r * 0.1 + 1.0 / 3.0, row);
    ++added;
  }
  const std::string path = file("bits.csv");
  writeCsv(t, path);
  EXPECT_EQ(lines(readText(path))[0],
            "time,x/column_0,x/column_1,x/column_2,x/column_3,x/column_4,x/column_5,x/column_6,"
            "x/column_7");
  const Trajectory back = readCsv(path);
  ASSERT_EQ(back.columns(), t.columns());
  ASSERT_EQ(back.numRows(), t.numRows());
  for (int r = 0; r < t.numRows(); ++r) {
    ASSERT_EQ(bits(back.time_s()[r]), bits(t.time_s()[r])) << r;
    for (int c = 0; c < t.numColumns(); ++c) {
      ASSERT_EQ(bits(back.value(r, c)), bits(t.value(r, c))) << r << " " << c;
    }
  }
  // The CSV keeps radians: an angle is not converted.
  const Trajectory m = mixedTrajectory();
  writeCsv(m, path);
  EXPECT_EQ(bits(readCsv(path).value(4, 0)), bits(m.value(4, 0)));
}

TEST_F(TrajectoryIo, CsvAcceptsSpacesQuotesBomAndCrlf) {
  const std::string path = file("excel.csv");
  writeText(path,
            "\xEF\xBB\xBF\"time\", \"q/a\" ,tau/b\r\n"
            " 0 , 1.5 ,2\r\n"
            "\r\n"
            "0.25,-1e-3, 3\r\n");
  const Trajectory t = readCsv(path);
  ASSERT_EQ(t.columns(), (std::vector<std::string>{"q/a", "tau/b"}));
  ASSERT_EQ(t.numRows(), 2);
  EXPECT_EQ(t.value(1, 0), -1e-3);
  EXPECT_EQ(t.value(1, 1), 3.0);
}

TEST_F(TrajectoryIo, EmptyTrajectoryRoundTrips) {
  const Trajectory t({"q/knee_flexion_r", "tau/knee_flexion_r"});
  writeSto(t, file("empty.sto"), isAngularForTest);
  writeCsv(t, file("empty.csv"));
  const Trajectory s = readSto(file("empty.sto"), isAngularForTest);
  const Trajectory c = readCsv(file("empty.csv"));
  EXPECT_EQ(s.numRows(), 0);
  EXPECT_EQ(c.numRows(), 0);
  EXPECT_EQ(s.columns(), t.columns());
  EXPECT_EQ(c.columns(), t.columns());
}

struct BadFile {
  std::string name;
  std::string text;
  int line;
  std::vector<std::string> words;
};

TEST_F(TrajectoryIo, MalformedStoErrorsNameTheLine) {
  const std::string head =
      "bad\nversion=1\ninDegrees=yes\nendheader\ntime\tq/knee_flexion_r\tx/m\n";
  const std::vector<BadFile> cases = {
      {"no_endheader", "bad\nversion=1\ninDegrees=yes\ntime\tq/a\n0\t1\n", 5, {"endheader"}},
      {"no_time", "bad\ninDegrees=no\nendheader\nt\tq/a\n0\t1\n", 4, {"time", "\"t\""}},
      {"no_header_line", "bad\ninDegrees=no\nendheader\n\n", 4, {"column header"}},
      {"few_values",
       head + "0\t1\t2\n0.1\t1\t2\n0.2\t1\t2\n0.3\t1\n",
       9,
       {"expected 3", "found 2"}},
      {"many_values", head + "0\t1\t2\t3\n", 6, {"expected 3", "found 4"}},
      {"not_a_number", head + "0\t1\t2\n0.1\t1\t2x\n", 7, {"\"x/m\"", "\"2x\"", "not a number"}},
      {"bad_time", head + "zero\t1\t2\n", 6, {"\"time\"", "not a number"}},
      {"nan", head + "0\t1\t2\n0.1\tnan\t2\n", 7, {"\"q/knee_flexion_r\"", "not finite"}},
      {"inf", head + "0\t1\t-inf\n", 6, {"\"x/m\"", "not finite"}},
      {"huge", head + "0\t1\t1e999\n", 6, {"\"x/m\"", "out of the range"}},
      {"time_back", head + "0\t1\t2\n0.2\t1\t2\n0.1\t1\t2\n", 8, {"strictly", "line 7"}},
      {"time_same", head + "0\t1\t2\n0\t1\t2\n", 7, {"strictly"}},
      {"nrows",
       "bad\nversion=1\nnRows=5\ninDegrees=yes\nendheader\ntime\tx/m\n0\t1\n1\t2\n",
       3,
       {"nRows=5", "2 data rows"}},
      {"ncolumns",
       "bad\nnColumns=2\ninDegrees=yes\nendheader\ntime\tx/m\tx/n\n0\t1\t2\n",
       2,
       {"nColumns=2", "3 columns"}},
      {"nrows_text", "bad\nnRows=many\nendheader\ntime\tx/m\n", 2, {"nRows=many", "integer"}},
      {"in_degrees", "bad\ninDegrees=maybe\nendheader\ntime\tx/m\n", 2, {"\"maybe\""}},
      {"twice",
       "bad\ninDegrees=no\nversion=1\ninDegrees=yes\nendheader\ntime\tx/m\n",
       4,
       {"twice", "line 2"}},
      {"data_type", "bad\nDataType=Quaternion\nendheader\ntime\tx/m\n", 2, {"Quaternion"}},
      {"no_in_degrees",
       "bad\nversion=1\nendheader\ntime\tq/knee_flexion_r\n0\t1\n",
       3,
       {"inDegrees", "\"q/knee_flexion_r\""}},
      {"duplicate", "bad\ninDegrees=no\nendheader\ntime\tx/m\tx/m\n", 4, {"\"x/m\"", "twice"}},
  };
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.name);
    const std::string path = file(bad.name + ".sto");
    writeText(path, bad.text);
    expectFileError([&] { readSto(path, isAngularForTest); }, path, bad.line, bad.words);
  }
  const std::string empty = file("empty.sto");
  writeText(empty, "");
  expectFileError([&] { readSto(empty, isAngularForTest); }, empty, 0, {"empty file"});
  writeText(empty, "\n  \r\n");
  expectFileError([&] { readSto(empty, isAngularForTest); }, empty, 0, {"empty file"});
  const std::string missing = file("missing.sto");
  expectFileError([&] { readSto(missing, isAngularForTest); }, missing, 0, {"cannot open"});
  expectFileError([&] { readSto(dir_.string(), isAngularForTest); }, dir_.string(), 0, {"folder"});
}

TEST_F(TrajectoryIo, MalformedCsvErrorsNameTheLine) {
  const std::vector<BadFile> cases = {
      {"no_time", "t,a\n0,1\n", 1, {"time", "\"t\""}},
      {"few_values", "time,a,b\n0,1,2\n\n1,2\n", 4, {"expected 3", "found 2"}},
      {"trailing_comma", "time,a\n0,1,\n", 2, {"expected 2", "found 3"}},
      {"empty_value", "time,a,b\n0,,2\n", 2, {"\"a\"", "empty value"}},
      {"not_a_number", "time,a,b\n0,1,2\n1,one,2\n", 3, {"\"a\"", "\"one\"", "not a number"}},
      {"nan", "time,a\n0,NaN\n", 2, {"\"a\"", "not finite"}},
      {"time_back", "time,a\n0,1\n1,1\n2,1\n3,1\n4,1\n5,1\n6,1\n5.5,1\n", 9, {"strictly"}},
      {"no_name", "time,,b\n", 1, {"column 2 has no name"}},
      {"duplicate", "time,a,a\n", 1, {"\"a\"", "twice"}},
  };
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.name);
    const std::string path = file(bad.name + ".csv");
    writeText(path, bad.text);
    expectFileError([&] { readCsv(path); }, path, bad.line, bad.words);
  }
  const std::string empty = file("empty.csv");
  writeText(empty, "");
  expectFileError([&] { readCsv(empty); }, empty, 0, {"empty file"});
}

TEST_F(TrajectoryIo, FailedWritesLeaveNoFile) {
  const Trajectory t = mixedTrajectory();

  // Into a folder that does not exist: an error naming the path, and nothing created.
  const std::string nowhere = (dir_ / "no_such_folder" / "out.sto").string();
  expectFileError([&] { writeSto(t, nowhere, isAngularForTest); }, nowhere, 0, {"cannot create"});
  expectFileError([&] { writeCsv(t, nowhere); }, nowhere, 0, {"cannot create"});
  EXPECT_FALSE(fs::exists(dir_ / "no_such_folder"));
  EXPECT_TRUE(filesInDir().empty());

  // Onto a folder: the rename fails and the temporary file is removed.
  fs::create_directory(dir_ / "occupied.csv");
  const std::string occupied = file("occupied.csv");
  expectFileError([&] { writeCsv(t, occupied); }, occupied, 0, {"into place"});
  EXPECT_EQ(filesInDir(), std::vector<std::string>{"occupied.csv"});
  fs::remove(dir_ / "occupied.csv");

  // A value that would not read back: the old file stays as it was.
  const std::string path = file("kept.sto");
  writeSto(t, path, isAngularForTest);
  const std::string before = readText(path);
  Trajectory bad(t.columns());
  Eigen::VectorXd row = Eigen::VectorXd::Zero(t.numColumns());
  row[4] = std::numeric_limits<double>::quiet_NaN();
  bad.append(0.0, row);
  expectFileError([&] { writeSto(bad, path, isAngularForTest); }, path, 0,
                  {"\"tau/knee_flexion_r\"", "not finite"});
  expectFileError([&] { writeCsv(bad, path); }, path, 0, {"not finite"});
  EXPECT_EQ(readText(path), before);
  EXPECT_EQ(filesInDir(), std::vector<std::string>{"kept.sto"});
}

TEST_F(TrajectoryIo, WritersRejectNamesThatWouldNotReadBack) {
  const std::string sto = file("names.sto");
  const std::string csv = file("names.csv");
  expectFileError([&] { writeSto(Trajectory({"q/a b"}), sto, nullptr); }, sto, 0, {"\"q/a b\""});
  expectFileError([&] { writeCsv(Trajectory({"q/a,b"}), csv); }, csv, 0, {"\"q/a,b\""});
  expectFileError([&] { writeCsv(Trajectory({"time"}), csv); }, csv, 0, {"reserved"});
  expectFileError([&] { writeSto(Trajectory({"x/a", "x/a"}), sto, nullptr); }, sto, 0, {"twice"});
  expectFileError([&] { writeSto(Trajectory({"x/a"}), sto, nullptr, "a=b"); }, sto, 0, {"name"});
  expectFileError(
      [&] {
        writeSto(Trajectory({"x/a"}), sto, nullptr, "dhsim", {{"nRows", "3"}});
      },
      sto, 0, {"metadata"});
  EXPECT_TRUE(filesInDir().empty());
}

TEST(TrajectoryAngularColumns, AreQUAndUdotOfRevoluteDofs) {
  const models::AvatarModel model =
      models::scaleAvatar(models::loadAvatarDescription(models::builtinAvatarPath(false)),
                          models::presetBody(models::Sex::Male, 50));
  const ColumnPredicate angular = angularColumns(model);
  EXPECT_TRUE(angular("q/knee_flexion_r"));
  EXPECT_TRUE(angular("u/knee_flexion_r"));
  EXPECT_TRUE(angular("udot/knee_flexion_r"));
  EXPECT_FALSE(angular("tau/knee_flexion_r"));
  EXPECT_FALSE(angular("q/pelvis_tz"));  // prismatic
  EXPECT_FALSE(angular("u/pelvis_tz"));
  EXPECT_FALSE(angular("q/no_such_dof"));
  EXPECT_FALSE(angular("knee_flexion_r"));
  EXPECT_FALSE(angular("q/knee_flexion"));
  int revolute = 0;
  for (int k = 0; k < model.numDofs(); ++k) {
    const bool is_revolute = model.dof(k).type == models::JointType::Revolute;
    revolute += is_revolute;
    EXPECT_EQ(angular("q/" + model.dof(k).name), is_revolute) << model.dof(k).name;
  }
  EXPECT_GT(revolute, 40);
  for (const models::DhFrame& frame : model.frames()) {
    if (frame.dof < 0) {
      EXPECT_FALSE(angular("q/" + frame.name)) << frame.name;
    }
  }

  // The predicate outlives the model and drives the .sto conversion.
  ColumnPredicate copy;
  {
    const models::AvatarModel scoped = model;
    copy = angularColumns(scoped);
  }
  EXPECT_TRUE(copy("q/knee_flexion_r"));
}

}  // namespace
}  // namespace dhsim::engine
