// The line plots' files: a PNG whose legend of long entries stays inside the image, and the same
// plot as SVG beside it.

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "studies/common/time_series_plot.h"
#include "tests/studies/study_test_support.h"

namespace {

namespace fs = std::filesystem;

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  bool white(int x, int y) const {
    const unsigned char* p = &rgb[3 * (static_cast<size_t>(y) * width + x)];
    return p[0] == 255 && p[1] == 255 && p[2] == 255;
  }
};

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Image readPng(const fs::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&image, file.c_str())) return out;
  image.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) out = Image{};
  return out;
}

/// Columns from the right edge inward that are white from top to bottom.
int whiteColumnsAtTheRight(const Image& image) {
  int columns = 0;
  for (int x = image.width - 1; x >= 0; --x, ++columns) {
    for (int y = 0; y < image.height; ++y) {
      if (!image.white(x, y)) return columns;
    }
  }
  return columns;
}

TEST(TimeSeriesPlot, ALegendOfLongNamesStaysInsideTheImageAndAnSvgComesBeside) {
  const fs::path dir = dhsim::test::freshDir("time_series_plot");
  std::vector<double> t;
  for (int i = 0; i <= 50; ++i) t.push_back(0.04 * i);
  for (const std::vector<std::string>& legend :
       {std::vector<std::string>{"clavicle_elevation_r", "clavicle_protraction_r",
                                 "shoulder_abduction_r"},
        std::vector<std::string>{"a", "an entry of forty characters, and more"}}) {
    std::vector<std::vector<double>> ys;
    for (size_t k = 0; k < legend.size(); ++k) {
      ys.emplace_back();
      for (double x : t) ys.back().push_back(std::sin(x + static_cast<double>(k)));
    }
    const fs::path png = dir / ("legend_" + std::to_string(legend.back().size()) + ".png");
    dhsim::studies::plotTimeSeries(png.string(), "Joint torques", "time (s)", "torque (N m)", t, ys,
                                   legend);
    const Image image = readPng(png);
    ASSERT_EQ(image.width, 800) << png;
    ASSERT_EQ(image.height, 500);
    // The legend's box ends inside the image, with a white margin beyond it.
    const int margin = whiteColumnsAtTheRight(image);
    EXPECT_GE(margin, 3) << legend.back();
    EXPECT_LT(margin, 60) << "the legend is not drawn, or leaves the page half empty";

    const std::string svg = readText(fs::path(png).replace_extension(".svg"));
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("viewBox=\"0 0 800 500\""), std::string::npos);
    EXPECT_GT(svg.size(), 10000u);  // the lines, axes and glyphs are there
  }
}

}  // namespace
