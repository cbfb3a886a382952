#include "studies/common/time_series_plot.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "studies/common/plplot_page.h"

namespace dhsim::studies {
namespace {

void checkSeries(const std::string& path, const std::vector<double>& x,
                 const std::vector<std::vector<double>>& ys,
                 const std::vector<std::string>& legend) {
  const std::string where = "plotTimeSeries(" + path + "): ";
  if (x.size() < 2) throw std::invalid_argument(where + "x has fewer than 2 values");
  if (ys.empty()) throw std::invalid_argument(where + "no series to plot");
  for (size_t i = 0; i < ys.size(); ++i) {
    if (ys[i].size() != x.size()) {
      throw std::invalid_argument(where + "series " + std::to_string(i) + " has " +
                                  std::to_string(ys[i].size()) + " values, x has " +
                                  std::to_string(x.size()));
    }
  }
  if (!legend.empty() && legend.size() != ys.size()) {
    throw std::invalid_argument(where + std::to_string(legend.size()) + " legend entries for " +
                                std::to_string(ys.size()) + " series");
  }
}

/// [lo, hi] of the finite values, widened by 5 % (or +-1 around a constant).
std::pair<double, double> range(const std::vector<std::vector<double>>& ys) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& y : ys) {
    for (double v : y) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  const double span = hi - lo;
  const double pad =
      span > 1e-12 * std::max(1.0, std::abs(hi)) ? 0.05 * span : std::max(1.0, 0.05 * std::abs(hi));
  return {lo - pad, hi + pad};
}

/// Text height of the legend's entries, as a fraction of the default character height.
constexpr double kLegendTextScale = 0.7;

/// The plot area's right edge (normalized page units) that leaves room for the legend beside it:
/// 0.76 of the page, or less for long entries. An entry's width is estimated from its characters:
/// the sans-serif font averages 0.64 of the character height per character (measured on the
/// PNGs), taken at 0.67 to spare a margin.
double plotRightEdgeForLegend(const std::vector<std::string>& legend) {
  PLFLT default_height_mm = 0.0, height_mm = 0.0, x0_mm = 0.0, x1_mm = 0.0, y0_mm = 0.0,
        y1_mm = 0.0;
  plgchr(&default_height_mm, &height_mm);
  plgspa(&x0_mm, &x1_mm, &y0_mm, &y1_mm);
  size_t longest = 0;
  for (const std::string& entry : legend) longest = std::max(longest, entry.size());
  const double char_width = 0.67 * kLegendTextScale * height_mm / (x1_mm - x0_mm);
  // The legend's offset from the plot (0.01), its line samples (0.06), the text's offset and the
  // box's margins (about three characters), the text, and 0.01 of page to spare.
  const double legend_width = 0.01 + 0.06 + (3.0 + static_cast<double>(longest)) * char_width;
  return std::min(0.76, 0.99 - legend_width);
}

}  // namespace

void plotTimeSeries(const std::string& path_png, const std::string& title,
                    const std::string& x_label, const std::string& y_label,
                    const std::vector<double>& x, const std::vector<std::vector<double>>& ys,
                    const std::vector<std::string>& legend) {
  checkSeries(path_png, x, ys, legend);
  const std::pair<double, double> y_range = range(ys);
  const double y_lo = y_range.first, y_hi = y_range.second;
  const double x_lo = *std::min_element(x.begin(), x.end());
  const double x_hi = *std::max_element(x.begin(), x.end());
  drawPngAndSvg(path_png, 800, 500, "plotTimeSeries", [&] {
    if (legend.empty()) {
      plvsta();
    } else {
      plvpor(0.10, plotRightEdgeForLegend(legend), 0.12, 0.90);
    }
    plwind(x_lo, x_hi, y_lo, y_hi);
    plcol0(1);
    plbox("bcnstg", 0.0, 0, "bcnstvg", 0.0, 0);
    pllab(plplotText(x_label).c_str(), plplotText(y_label).c_str(), plplotText(title).c_str());

    static const PLINT kColors[] = {9, 3, 10, 8, 12, 13, 14, 4, 11, 7};
    const size_t n_colors = sizeof kColors / sizeof kColors[0];
    std::vector<PLINT> colors(ys.size());
    for (size_t i = 0; i < ys.size(); ++i) {
      colors[i] = kColors[i % n_colors];
      plcol0(colors[i]);
      plwidth(2.0);
      // Runs of finite values as lines, a lone finite value as a circle; the rest left out.
      for (size_t begin = 0; begin < x.size();) {
        if (!std::isfinite(ys[i][begin])) {
          ++begin;
          continue;
        }
        size_t end = begin;
        while (end < x.size() && std::isfinite(ys[i][end])) ++end;
        const PLINT n = static_cast<PLINT>(end - begin);
        if (n == 1) {
          plpoin(1, &x[begin], &ys[i][begin], 4);
        } else {
          plline(n, &x[begin], &ys[i][begin]);
        }
        begin = end;
      }
    }
    plwidth(1.0);

    if (!legend.empty()) {
      const PLINT n = static_cast<PLINT>(legend.size());
      std::vector<std::string> texts;
      for (const auto& entry : legend) texts.push_back(plplotText(entry));
      std::vector<const char*> text_ptrs;
      for (const auto& t : texts) text_ptrs.push_back(t.c_str());
      std::vector<PLINT> opts(n, PL_LEGEND_LINE), styles(n, 1), zeros(n, 0);
      std::vector<PLFLT> widths(n, 2.0), scales(n, 1.0);
      std::vector<const char*> symbols(n, "");
      PLFLT legend_w = 0.0, legend_h = 0.0;
      plcol0(1);
      pllegend(&legend_w, &legend_h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
               PL_POSITION_OUTSIDE | PL_POSITION_RIGHT, 0.01, 0.0, 0.06, 0, 1, 1, 0, 0, n,
               opts.data(), 1.0, kLegendTextScale, 2.0, 0.0, colors.data(), text_ptrs.data(),
               nullptr, nullptr, nullptr, nullptr, colors.data(), styles.data(), widths.data(),
               zeros.data(), scales.data(), zeros.data(), symbols.data());
    }
  });
}

}  // namespace dhsim::studies
