#include "studies/sweep/sweep_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "studies/common/time_series_plot.h"

namespace dhsim::studies {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double valueOf(const SweepCaseResult& r, const std::string& metric) {
  if (r.status != "ok" || !r.metrics.contains(metric)) return kNaN;
  const nlohmann::json& v = r.metrics[metric];
  if (v.is_number()) return v.get<double>();
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  return kNaN;
}

std::string fileName(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

}  // namespace

std::vector<std::string> writeSweepPlots(const SweepFile& sweep,
                                         const std::vector<SweepCaseResult>& results,
                                         const std::string& dir,
                                         std::vector<std::string>& skipped) {
  std::vector<std::string> written;
  for (const SweepPlot& plot : sweep.plots) {
    size_t axis = 0;
    while (sweep.axes[axis].name != plot.against) ++axis;
    // The axis' distinct values in the design's order, and whether all are numbers.
    std::vector<std::string> values;
    std::map<std::string, double> number_of;
    bool numeric = true;
    for (const SweepCase& c : sweep.cases) {
      const std::string& label = c.labels[axis];
      if (number_of.count(label)) continue;
      values.push_back(label);
      number_of[label] = c.numbers[axis];
      numeric = numeric && std::isfinite(c.numbers[axis]);
    }
    std::set<double> distinct;
    for (const auto& [label, x] : number_of) distinct.insert(x);
    numeric = numeric && distinct.size() == values.size();  // e.g. avatars of one stature
    std::string x_label = plot.against;
    if (sweep.axes[axis].isAvatarAxis() && numeric) x_label += ": stature (m)";
    if (!numeric) {
      x_label += " (";
      for (size_t i = 0; i < values.size(); ++i)
        x_label += (i ? ", " : "") + std::to_string(i + 1) + " = " + values[i];
      x_label += ")";
      for (size_t i = 0; i < values.size(); ++i) number_of[values[i]] = static_cast<double>(i + 1);
    }
    // One line per combination of the other axes.
    std::vector<double> x;
    std::map<std::string, size_t> column;
    for (const std::string& v : values) {
      column[v] = x.size();
      x.push_back(number_of[v]);
    }
    std::vector<std::string> legend;
    std::map<std::string, size_t> line_of;
    std::vector<std::vector<double>> ys;
    bool any = false;
    for (size_t i = 0; i < sweep.cases.size(); ++i) {
      std::string line;
      for (size_t k = 0; k < sweep.axes.size(); ++k) {
        if (k == axis) continue;
        line += (line.empty() ? "" : ", ") + sweep.axes[k].name + " " + sweep.cases[i].labels[k];
      }
      if (!line_of.count(line)) {
        line_of[line] = ys.size();
        ys.emplace_back(x.size(), kNaN);
        legend.push_back(line);
      }
      const double y = valueOf(results[i], plot.metric);
      any = any || std::isfinite(y);
      ys[line_of[line]][column[sweep.cases[i].labels[axis]]] = y;
    }
    if (!any) {
      skipped.push_back(plot.metric + " against " + plot.against +
                        ": no case has a number in that column");
      continue;
    }
    // Numeric x in increasing order for the lines.
    std::vector<size_t> order(x.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
    std::vector<double> xs;
    for (size_t i : order) xs.push_back(x[i]);
    for (std::vector<double>& y : ys) {
      std::vector<double> sorted;
      for (size_t i : order) sorted.push_back(y[i]);
      y = sorted;
    }
    if (legend.size() == 1 && legend[0].empty()) legend.clear();
    const std::string name =
        "plots/" + fileName(plot.metric) + "_vs_" + fileName(plot.against) + ".png";
    std::filesystem::create_directories(std::filesystem::path(dir) / "plots");
    plotTimeSeries((std::filesystem::path(dir) / name).string(),
                   sweep.name + ": " + plot.metric + " against " + plot.against, x_label,
                   plot.metric, xs, ys, legend);
    written.push_back(name);
  }
  return written;
}

}  // namespace dhsim::studies
