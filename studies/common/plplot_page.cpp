#include "studies/common/plplot_page.h"

#include <plplot.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

namespace dhsim::studies {
namespace {

std::mutex plplot_mutex;

/// True when PLplot has the file device `name` (pngcairo, svgcairo: package plplot-driver-cairo).
/// Without it plsdev() would list the devices on stdout and ask for one on stdin.
bool hasFileDevice(const std::string& name) {
  constexpr int kMaxDevices = 128;
  const char* menus[kMaxDevices];
  const char* names[kMaxDevices];
  const char** menus_p = menus;
  const char** names_p = names;
  int n = kMaxDevices;
  plgFileDevs(&menus_p, &names_p, &n);
  for (int i = 0; i < n; ++i) {
    if (names[i] && names[i] == name) return true;
  }
  return false;
}

}  // namespace

struct PlplotPage::Lock {
  std::lock_guard<std::mutex> guard{plplot_mutex};
};

PlplotPage::PlplotPage(const std::string& path, int width_px, int height_px,
                       const std::string& caller)
    : path_(path), caller_(caller) {
  // PLplot asks on stdin for another name and then exits the process when it cannot open the
  // file: make sure it can.
  if (!std::ofstream(path, std::ios::binary | std::ios::trunc)) {
    throw std::runtime_error(caller_ + ": cannot write " + path);
  }
  lock_ = std::make_unique<Lock>();
  const std::string device =
      std::filesystem::path(path).extension() == ".svg" ? "svgcairo" : "pngcairo";
  if (!hasFileDevice(device)) {
    throw std::runtime_error(caller_ + ": PLplot has no " + device +
                             " device (install plplot-driver-cairo)");
  }
  PLINT stream = 0;
  plmkstrm(&stream);
  if (stream < 0) throw std::runtime_error(caller_ + ": PLplot has no free stream");
  plsdev(device.c_str());
  plsfnam(path.c_str());
  plspage(0.0, 0.0, width_px, height_px, 0, 0);
  plscolbg(255, 255, 255);
  plscol0(1, 0, 0, 0);
  plinit();
  open_ = true;
  pladv(0);
}

PlplotPage::~PlplotPage() {
  if (open_) plend1();
}

void PlplotPage::finish() {
  plend1();
  open_ = false;
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec) || std::filesystem::file_size(path_, ec) == 0) {
    throw std::runtime_error(caller_ + ": PLplot did not write " + path_);
  }
}

std::string svgPathOf(const std::string& path_png) {
  std::filesystem::path p(path_png);
  return (p.extension() == ".png" ? p.replace_extension(".svg") : p += ".svg").string();
}

void drawPngAndSvg(const std::string& path_png, int width_px, int height_px,
                   const std::string& caller, const std::function<void()>& draw) {
  for (const std::string& path : {path_png, svgPathOf(path_png)}) {
    PlplotPage page(path, width_px, height_px, caller);
    draw();
    page.finish();
  }
}

std::string plplotText(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    escaped += c;
    if (c == '#') escaped += '#';
  }
  return escaped;
}

}  // namespace dhsim::studies
