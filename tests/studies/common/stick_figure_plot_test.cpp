#include "studies/common/stick_figure_plot.h"
#include "tests/studies/study_test_support.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "models/avatar_description.h"
#include "models/avatar_scaling.h"

namespace {

namespace fs = std::filesystem;

/// Width and height from a PNG's IHDR chunk, pixels; {0, 0} for a file that is not a PNG.
std::pair<uint32_t, uint32_t> pngSize(const fs::path& file) {
  std::ifstream is(file, std::ios::binary);
  unsigned char header[24] = {};
  is.read(reinterpret_cast<char*>(header), sizeof header);
  if (!is || std::string(reinterpret_cast<char*>(header), 8) != "\x89PNG\r\n\x1a\n") return {0, 0};
  auto big_endian = [&](int at) {
    return uint32_t(header[at]) << 24 | uint32_t(header[at + 1]) << 16 |
           uint32_t(header[at + 2]) << 8 | uint32_t(header[at + 3]);
  };
  return {big_endian(16), big_endian(20)};
}

dhsim::models::AvatarModel model50() {
  return dhsim::models::scaleAvatar(
      dhsim::models::loadAvatarDescription(dhsim::models::builtinAvatarPath(false)),
      dhsim::models::presetBody(dhsim::models::Sex::Male, 50));
}

TEST(StickFigurePlot, KeepsEqualScalesSoAStandingBodyIsTallAndAWalkIsWide) {
  const fs::path dir = dhsim::test::freshDir("stick_figures");
  const dhsim::models::AvatarModel model = model50();
  const Eigen::VectorXd standing = model.neutralPosture();
  dhsim::studies::plotSagittalStickFigures((dir / "one.png").string(), "standing", model,
                                           {standing});
  const auto [w1, h1] = pngSize(dir / "one.png");
  EXPECT_EQ(w1, 1000u);
  EXPECT_GT(h1, w1) << "a 1.75 m body about 0.4 m deep, at equal scales, is taller than wide";

  // The same body at 9 places 1 m apart: an 8 m wide drawing, under 2 m tall.
  const int tx = model.dofIndex("pelvis_tx");
  ASSERT_GE(tx, 0);
  std::vector<Eigen::VectorXd> walk;
  for (int k = 0; k <= 8; ++k) {
    Eigen::VectorXd q = standing;
    q[tx] += 1.0 * k;
    walk.push_back(q);
  }
  dhsim::studies::plotSagittalStickFigures((dir / "walk.png").string(), "moved", model, walk);
  const auto [w2, h2] = pngSize(dir / "walk.png");
  EXPECT_EQ(w2, 1000u);
  EXPECT_LT(h2, w2 / 2);

  EXPECT_THROW(dhsim::studies::plotSagittalStickFigures((dir / "x.png").string(), "", model, {}),
               std::invalid_argument);
  EXPECT_THROW(dhsim::studies::plotSagittalStickFigures((dir / "x.png").string(), "", model,
                                                        {Eigen::VectorXd::Zero(3)}),
               std::invalid_argument);
  EXPECT_THROW(dhsim::studies::plotSagittalStickFigures((dir / "missing" / "x.png").string(), "",
                                                        model, {standing}),
               std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
