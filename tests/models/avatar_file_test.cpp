// Avatar files: every kind of bad input gets a message naming the file, the field and the value;
// a scaled model written out reads back unchanged.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "models/avatar_scaling.h"
#include "models/avatar_writer.h"

namespace dhsim::models {
namespace {

std::string tempPath(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "dhsim_avatar_file_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string writeYaml(const YAML::Node& node, const std::string& name) {
  const std::string path = tempPath(name);
  std::ofstream(path) << YAML::Dump(node) << "\n";
  return path;
}

/// The built-in 55-DOF description, edited by `edit`, saved under `name`.
std::string editedBuiltin(const std::string& name, const std::function<void(YAML::Node&)>& edit) {
  YAML::Node root = YAML::LoadFile(builtinAvatarPath(false));
  edit(root);
  return writeYaml(root, name);
}

/// The scaled 50th-percentile male written out, edited, saved under `name`.
std::string editedScaled(const std::string& name, const std::function<void(YAML::Node&)>& edit) {
  const AvatarModel m =
      scaleAvatar(loadAvatarDescription(builtinAvatarPath(false)), presetBody(Sex::Male, 50));
  const std::string plain = tempPath("scaled_" + name);
  writeAvatarFile(m, plain);
  YAML::Node root = YAML::LoadFile(plain);
  edit(root);
  return writeYaml(root, name);
}

/// Loads and scales `path` and returns the error message (empty if it loaded).
std::string errorOf(const std::string& path, bool generic = true) {
  try {
    const AvatarDescription d = loadAvatarDescription(path);
    scaleAvatar(d,
                generic ? std::optional<BodyDimensions>(presetBody(Sex::Male, 50)) : std::nullopt);
  } catch (const AvatarFileError& e) {
    return e.what();
  }
  return "";
}

void expectMentions(const std::string& message, std::initializer_list<std::string> parts) {
  EXPECT_FALSE(message.empty()) << "no error";
  for (const std::string& p : parts) EXPECT_NE(message.find(p), std::string::npos) << message;
}

TEST(AvatarFile, UnknownParent) {
  const std::string path =
      editedBuiltin("parent.yaml", [](YAML::Node& r) { r["branches"][1]["parent"] = "tail"; });
  expectMentions(errorOf(path), {path, "branches[1] (leg_r).parent", "unknown parent 'tail'"});
}

TEST(AvatarFile, UnknownJointType) {
  const std::string path = editedBuiltin(
      "type.yaml", [](YAML::Node& r) { r["branches"][1]["rows"][1]["type"] = "spherical"; });
  expectMentions(errorOf(path), {path, "hip_flexion_r", "type", "unknown joint type 'spherical'"});
}

TEST(AvatarFile, MissingField) {
  const std::string path = editedBuiltin(
      "missing.yaml", [](YAML::Node& r) { r["branches"][0]["rows"][3].remove("alpha"); });
  expectMentions(errorOf(path), {path, "pelvis_rotation", "alpha", "missing field"});
}

TEST(AvatarFile, MisspeltFieldIsNotIgnored) {
  const std::string path =
      editedBuiltin("typo.yaml", [](YAML::Node& r) { r["segments"][0]["shares"] = 0.5; });
  expectMentions(errorOf(path), {path, "segments[0] (pelvis).shares", "unknown field"});
}

TEST(AvatarFile, LowerLimitAboveUpper) {
  const std::string path = editedBuiltin("limits.yaml", [](YAML::Node& r) {
    r["branches"][1]["rows"][4]["lower"] = 40;
    r["branches"][1]["rows"][4]["upper"] = 30;
  });
  expectMentions(errorOf(path), {path, "knee_flexion_r", "lower", "40", "above upper limit 30"});
}

TEST(AvatarFile, DuplicateNames) {
  const std::string rows = editedBuiltin(
      "duprow.yaml", [](YAML::Node& r) { r["branches"][2]["rows"][1]["name"] = "hip_flexion_r"; });
  expectMentions(errorOf(rows), {rows, "duplicate row name 'hip_flexion_r'"});
  const std::string segs =
      editedBuiltin("dupseg.yaml", [](YAML::Node& r) { r["segments"][2]["name"] = "pelvis"; });
  expectMentions(errorOf(segs), {segs, "segments[2]", "duplicate name 'pelvis'"});
  const std::string pts =
      editedBuiltin("duppoint.yaml", [](YAML::Node& r) { r["points"][1]["name"] = "hip_point"; });
  expectMentions(errorOf(pts), {pts, "points[1]", "duplicate name 'hip_point'"});
}

TEST(AvatarFile, UnknownFrameAndSegmentType) {
  const std::string frame =
      editedBuiltin("frame.yaml", [](YAML::Node& r) { r["points"][0]["frame"] = "nowhere"; });
  expectMentions(errorOf(frame), {frame, "points[0] (hip_point).frame", "unknown frame 'nowhere'"});
  const std::string deleva =
      editedBuiltin("deleva.yaml", [](YAML::Node& r) { r["segments"][0]["deleva"] = "tail"; });
  expectMentions(errorOf(deleva),
                 {deleva, "segments[0] (pelvis).deleva", "unknown de Leva segment 'tail'"});
}

TEST(AvatarFile, NegativeOrNonFiniteMass) {
  const std::string neg =
      editedScaled("negmass.yaml", [](YAML::Node& r) { r["segments"][3]["mass"] = -2.5; });
  expectMentions(errorOf(neg, false),
                 {neg, "segments[3] (thorax).mass", "= -2.5: must lie in [1e-06, 300]"});
  const std::string nan =
      editedScaled("nanmass.yaml", [](YAML::Node& r) { r["segments"][3]["mass"] = ".nan"; });
  expectMentions(errorOf(nan, false),
                 {nan, "segments[3] (thorax).mass", "= nan: must be a number"});
  const std::string inf =
      editedScaled("infmass.yaml", [](YAML::Node& r) { r["segments"][3]["mass"] = ".inf"; });
  expectMentions(errorOf(inf, false), {inf, "segments[3] (thorax).mass", "= inf: must lie in"});
}

TEST(AvatarFile, StatureAndMassOutOfRange) {
  const AvatarDescription d = loadAvatarDescription(builtinAvatarPath(false));
  auto message = [&](double stature, double mass) {
    try {
      scaleAvatar(d, BodyDimensions{Sex::Male, stature, mass});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  expectMentions(message(2.5, 80), {"stature = 2.5 m", "[1, 2.3]"});
  expectMentions(message(0.9, 80), {"stature = 0.9 m"});
  expectMentions(message(1.8, 300), {"mass = 300 kg", "[20, 250]"});
  expectMentions(message(1.8, 10), {"mass = 10 kg"});
  expectMentions(message(std::nan(""), 80), {"stature = nan"});
  const std::string body =
      editedScaled("body.yaml", [](YAML::Node& r) { r["body"]["stature"] = 0.5; });
  expectMentions(errorOf(body, false), {body, "body.stature = 0.5: must lie in [1, 2.3] m"});
}

TEST(AvatarFile, NotYamlOrMissing) {
  const std::string path = tempPath("garbage.yaml");
  std::ofstream(path) << "branches: [ {name: x\n";
  expectMentions(errorOf(path), {path, "not valid YAML"});
  expectMentions(errorOf(tempPath("does_not_exist.yaml")), {"does_not_exist.yaml", "cannot open"});
}

/// Includes resolve beside the including file; a cycle and a chain deeper than 8 are refused with
/// the files named.
TEST(AvatarFile, IncludesResolveRelativelyAndCyclesAndDepthAreRefused) {
  const std::filesystem::path dir = std::filesystem::path(tempPath("includes"));
  std::filesystem::create_directories(dir / "sub");
  std::filesystem::copy_file(builtinAvatarPath(false), dir / "sub" / "base.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string units = "units: {length: stature, mass: body_mass, angle: deg}\n";
  const std::string branch =
      "branches:\n  - {name: extra, parent: ground, rows: [{name: extra_%s, type: fixed, theta: 0, "
      "d: 0, a: 0, alpha: 0}]}\n";
  auto write = [&](const std::filesystem::path& file, const std::string& include,
                   const std::string& tag) {
    char rows[512];
    std::snprintf(rows, sizeof rows, branch.c_str(), tag.c_str());
    std::ofstream(file) << units << "include: " << include << "\n" << rows;
  };
  // Relative to the including file, wherever the process runs.
  write(dir / "top.yaml", "sub/base.yaml", "top");
  EXPECT_EQ(loadAvatarDescription((dir / "top.yaml").string()).branches.size(),
            loadAvatarDescription(builtinAvatarPath(false)).branches.size() + 1);
  // a -> b -> a
  write(dir / "a.yaml", "b.yaml", "a");
  write(dir / "b.yaml", "a.yaml", "b");
  expectMentions(errorOf((dir / "a.yaml").string()), {"include: a cycle", "a.yaml", "b.yaml"});
  // A file including itself.
  write(dir / "self.yaml", "self.yaml", "self");
  expectMentions(errorOf((dir / "self.yaml").string()), {"self.yaml: include: a cycle"});
  // A chain of 10 distinct files.
  for (int k = 0; k < 10; ++k) {
    write(dir / ("chain" + std::to_string(k) + ".yaml"),
          k < 9 ? "chain" + std::to_string(k + 1) + ".yaml" : "sub/base.yaml",
          "chain" + std::to_string(k));
  }
  expectMentions(errorOf((dir / "chain0.yaml").string()),
                 {"include: more than 8 files nested in one another"});
}

TEST(AvatarFile, JointThatMovesNoMassIsRejected) {
  const std::string path = editedBuiltin("massless.yaml", [](YAML::Node& r) {
    YAML::Node kept(YAML::NodeType::Sequence);
    for (const auto& s : r["segments"]) {
      if (s["name"].as<std::string>() != "toes_r") kept.push_back(s);
    }
    r["segments"] = kept;
  });
  expectMentions(errorOf(path), {path, "mtp_extension_r", "moves no mass"});
}

TEST(AvatarFile, ScaledModelRoundTrips) {
  for (bool hands : {false, true}) {
    const AvatarModel a =
        scaleAvatar(loadAvatarDescription(builtinAvatarPath(hands)), presetBody(Sex::Female, 95));
    const std::string path = tempPath(hands ? "roundtrip_hands.yaml" : "roundtrip.yaml");
    writeAvatarFile(a, path);
    const AvatarModel b = scaleAvatar(loadAvatarDescription(path), std::nullopt);
    ASSERT_EQ(a.frames().size(), b.frames().size());
    EXPECT_EQ(b.body().sex, Sex::Female);
    EXPECT_EQ(b.body().stature_m, a.body().stature_m);
    for (size_t i = 0; i < a.frames().size(); ++i) {
      const DhFrame &x = a.frames()[i], &y = b.frames()[i];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.parent, y.parent);
      EXPECT_EQ(x.type, y.type);
      EXPECT_NEAR(x.theta_rad, y.theta_rad, 1e-15);
      EXPECT_EQ(x.d_m, y.d_m);
      EXPECT_EQ(x.a_m, y.a_m);
      EXPECT_NEAR(x.alpha_rad, y.alpha_rad, 1e-15);
      EXPECT_TRUE(x.lower == y.lower || std::abs(x.lower - y.lower) < 1e-15) << x.name;
      EXPECT_TRUE(x.upper == y.upper || std::abs(x.upper - y.upper) < 1e-15) << x.name;
    }
    ASSERT_EQ(a.segments().size(), b.segments().size());
    for (size_t s = 0; s < a.segments().size(); ++s) {
      EXPECT_EQ(a.segments()[s].mass_kg, b.segments()[s].mass_kg);
      EXPECT_EQ(a.segments()[s].com_m, b.segments()[s].com_m);
      EXPECT_LT((a.segments()[s].inertia_kg_m2 - b.segments()[s].inertia_kg_m2).norm(), 1e-18);
    }
    ASSERT_EQ(a.points().size(), b.points().size());
    for (size_t p = 0; p < a.points().size(); ++p)
      EXPECT_EQ(a.points()[p].position_m, b.points()[p].position_m);
  }
}

TEST(AvatarFile, ScaledFileTakesNoSecondBody) {
  const AvatarModel a =
      scaleAvatar(loadAvatarDescription(builtinAvatarPath(false)), presetBody(Sex::Male, 5));
  const std::string path = tempPath("scaled_once.yaml");
  writeAvatarFile(a, path);
  EXPECT_THROW(scaleAvatar(loadAvatarDescription(path), presetBody(Sex::Male, 95)),
               std::invalid_argument);
}

}  // namespace
}  // namespace dhsim::models
