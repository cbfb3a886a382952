#pragma once
// One PNG or SVG page drawn with PLplot's cairo driver (no display needed). PLplot keeps global
// state, so a page holds a process-wide lock from construction to finish(): one page at a time.

#include <functional>
#include <memory>
#include <string>

namespace dhsim::studies {

class PlplotPage {
 public:
  /// Opens `path` (width x height pixels, white background, colour 1 black) and selects it as
  /// PLplot's current stream: an SVG (svgcairo) for a name ending in .svg, else a PNG
  /// (pngcairo). `caller` names the plot in error messages. Throws std::runtime_error when the
  /// file cannot be written or PLplot has no such device.
  PlplotPage(const std::string& path, int width_px, int height_px, const std::string& caller);
  /// Ends the stream if finish() was not reached (an exception while drawing).
  ~PlplotPage();
  PlplotPage(const PlplotPage&) = delete;
  PlplotPage& operator=(const PlplotPage&) = delete;

  /// Writes the file and checks it is there. Throws std::runtime_error otherwise.
  void finish();

 private:
  struct Lock;
  std::unique_ptr<Lock> lock_;
  std::string path_, caller_;
  bool open_ = false;
};

/// Draws one plot twice with `draw` (the PLplot calls after the page is open): as `path_png` and
/// as the SVG beside it (the same name ending in .svg instead of .png). Throws as PlplotPage.
void drawPngAndSvg(const std::string& path_png, int width_px, int height_px,
                   const std::string& caller, const std::function<void()>& draw);

/// The SVG beside a PNG: `path_png` with .svg for its .png (or .svg added).
std::string svgPathOf(const std::string& path_png);

/// `text` with PLplot's escape character ('#') doubled, to be drawn as written.
std::string plplotText(const std::string& text);

}  // namespace dhsim::studies
