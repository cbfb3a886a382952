#include "studies/report/report_motions.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

#include "engine/simulation/trajectory_io.h"
#include "studies/report/report_html.h"

namespace dhsim::studies {
namespace {

namespace fs = std::filesystem;

std::vector<double> column(const engine::Trajectory& t, const std::string& name) {
  const int c = t.findColumn(name);
  std::vector<double> values;
  if (c < 0) return values;
  values.reserve(static_cast<size_t>(t.numRows()));
  for (int r = 0; r < t.numRows(); ++r) values.push_back(t.value(r, c));
  return values;
}

/// The panel of those of `names` that `t` has; empty when it has none.
CursorPanel panelOf(const engine::Trajectory& t, const std::string& y_label,
                    const std::vector<std::string>& names, double min_span = 0.0) {
  CursorPanel panel{y_label, {}, {}, min_span};
  for (const std::string& name : names) {
    std::vector<double> values = column(t, name);
    if (values.empty()) continue;
    panel.names.push_back(name);
    panel.values.push_back(std::move(values));
  }
  return panel;
}

std::vector<CursorPanel> nonEmpty(std::vector<CursorPanel> panels) {
  panels.erase(std::remove_if(panels.begin(), panels.end(),
                              [](const CursorPanel& p) { return p.names.empty(); }),
               panels.end());
  return panels;
}

/// The cursor follows the animation's clock: x = t0 + animation time, wrapped onto one period
/// when `periodic` (the series is one stride of a motion that repeats it).
nlohmann::json clockMap(const engine::Trajectory& t, bool periodic) {
  const double t0 = t.time_s().front();
  const double span = t.duration_s();
  return {{"period_s", periodic ? span : 0.0}, {"anim_s", {0.0, span}}, {"x", {t0, t0 + span}}};
}

/// The series in `file` when it is there with a line to draw (two rows or more).
std::optional<engine::Trajectory> plottableSeries(const fs::path& file) {
  if (!fs::is_regular_file(file)) return std::nullopt;
  engine::Trajectory series = engine::readSto(file.string(), {});
  if (series.numRows() < 2) return std::nullopt;
  return series;
}

bool gaitPlot(const fs::path& folder, ReportMotion& m) {
  const std::optional<engine::Trajectory> series = plottableSeries(folder / "grf.sto");
  if (!series) return false;
  const engine::Trajectory& grf = *series;
  const std::vector<CursorPanel> panels = nonEmpty({
      panelOf(grf, "vertical force (N)", {"foot_r/force_z_N", "foot_l/force_z_N"}),
      panelOf(grf, "fore-aft force (N)", {"foot_r/force_x_N", "foot_l/force_x_N"}),
  });
  if (panels.empty()) return false;
  m.plot = cursorPlotSpec("Ground reaction forces over the stride (grf.sto)", "time (s)",
                          grf.time_s(), panels);
  m.map = clockMap(grf, true);
  return true;
}

bool leverPlot(const fs::path& folder, ReportMotion& m) {
  const std::optional<engine::Trajectory> series = plottableSeries(folder / "hand_path.sto");
  if (!series) return false;
  const engine::Trajectory& path = *series;
  // Each axis spans at least 10 cm: the hand's distance from the handle within the solver's
  // tolerance (0.1 mm) is drawn as the flat line it is.
  constexpr double kLeastSpan_m = 0.10;
  const std::vector<CursorPanel> panels = nonEmpty({
      panelOf(path, "forward, x (m)", {"hand/x_m", "handle/x_m"}, kLeastSpan_m),
      panelOf(path, "up, z (m)", {"hand/z_m", "handle/z_m"}, kLeastSpan_m),
      panelOf(path, "left, y (m)", {"hand/y_m", "handle/y_m"}, kLeastSpan_m),
  });
  if (panels.empty()) return false;
  m.plot = cursorPlotSpec("The hand's path and the handle's, ground frame (hand_path.sto)",
                          "time (s)", path.time_s(), panels);
  m.map = clockMap(path, false);
  return true;
}

/// The JSON object in `file`; an empty one when it is absent, unreadable or not an object.
nlohmann::json jsonObjectOrEmpty(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nlohmann::json::object();
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() ? j : nlohmann::json::object();
}

bool marchPlot(const fs::path& folder, ReportMotion& m) {
  const std::optional<engine::Trajectory> series = plottableSeries(folder / "march.sto");
  if (!series) return false;
  const engine::Trajectory& march = *series;
  const nlohmann::json stretches =
      jsonObjectOrEmpty(folder / "summary.json").value("motion", nlohmann::json());
  const std::vector<double> distance_m = column(march, "distance_m");
  if (distance_m.empty() || !stretches.is_array() || stretches.empty()) return false;
  std::vector<double> distance_km;
  for (const double d : distance_m) distance_km.push_back(d / 1000.0);
  const std::vector<CursorPanel> panels = nonEmpty({
      panelOf(march, "core temperature (C)", {"core_temp_C"}),
      panelOf(march, "heart rate (bpm)", {"hr_bpm"}),
  });
  if (panels.empty()) return false;
  nlohmann::json anim = nlohmann::json::array(), x = nlohmann::json::array();
  for (const nlohmann::json& s : stretches) {
    const double start_s = s.at("animation_start_s").get<double>();
    const double end_s = s.at("animation_end_s").get<double>();
    const double start_km = s.at("start_km").get<double>(), end_km = s.at("end_km").get<double>();
    anim.push_back(start_s);
    x.push_back(start_km);
    anim.push_back(end_s);
    x.push_back(end_km);
    m.captions.push_back(
        {{"start_s", start_s},
         {"end_s", end_s},
         {"text", "km " + numberForReading(start_km) + " to " + numberForReading(end_km) +
                      ", walked with " + s.value("gait", std::string("its gait"))}});
  }
  m.plot = cursorPlotSpec("Core temperature and heart rate over the route (march.sto)",
                          "distance (km)", distance_km, panels);
  m.map = {{"period_s", 0.0}, {"anim_s", anim}, {"x", x}};
  m.title += ": each stretch of the route walked with its gait";
  return true;
}

bool simulationPlot(const fs::path& folder, ReportMotion& m) {
  const std::optional<engine::Trajectory> series = plottableSeries(folder / "forces.sto");
  if (!series) return false;
  const engine::Trajectory& forces = *series;
  std::vector<std::string> vertical;  // grf/<contact group>/z, N (engine/simulation/simulator.h)
  for (const std::string& c : forces.columns())
    if (c.rfind("grf/", 0) == 0 && c.size() > 6 && c.compare(c.size() - 2, 2, "/z") == 0)
      vertical.push_back(c);
  const std::vector<CursorPanel> panels =
      nonEmpty({panelOf(forces, "vertical ground reaction (N)", vertical)});
  if (panels.empty()) return false;
  m.plot =
      cursorPlotSpec("Ground reaction forces (forces.sto)", "time (s)", forces.time_s(), panels);
  m.map = clockMap(forces, false);
  return true;
}

std::string relativePath(const fs::path& file, const fs::path& root) {
  return fs::relative(file, root).generic_string();
}

}  // namespace

nlohmann::json cursorPlotSpec(const std::string& title, const std::string& x_label,
                              const std::vector<double>& x,
                              const std::vector<CursorPanel>& panels) {
  const size_t stride =
      x.size() > kMaxPlotPoints ? (x.size() + kMaxPlotPoints - 1) / kMaxPlotPoints : 1;
  std::vector<size_t> kept;
  for (size_t i = 0; i < x.size(); i += stride) kept.push_back(i);
  if (!x.empty() && kept.back() != x.size() - 1) kept.push_back(x.size() - 1);
  const auto pick = [&kept](const std::vector<double>& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const size_t i : kept) out.push_back(v[i]);
    return out;
  };
  nlohmann::json spec = {{"title", title}, {"x_label", x_label}, {"x", pick(x)}};
  spec["panels"] = nlohmann::json::array();
  for (const CursorPanel& p : panels) {
    nlohmann::json series = nlohmann::json::array();
    for (size_t k = 0; k < p.names.size(); ++k)
      series.push_back({{"name", p.names[k]}, {"y", pick(p.values[k])}});
    nlohmann::json panel = {{"y_label", p.y_label}, {"series", series}};
    if (p.min_span > 0.0) panel["min_span"] = p.min_span;
    spec["panels"].push_back(panel);
  }
  return spec;
}

std::vector<ReportMotion> findReportMotions(const std::string& dir) {
  const fs::path root(dir);
  std::vector<fs::path> folders{root};
  std::vector<fs::path> subfolders;
  for (const fs::directory_entry& e : fs::directory_iterator(root))
    if (e.is_directory() && e.path().filename().string().front() != '.')
      subfolders.push_back(e.path());
  std::sort(subfolders.begin(), subfolders.end());
  folders.insert(folders.end(), subfolders.begin(), subfolders.end());

  std::vector<ReportMotion> motions;
  for (const fs::path& folder : folders) {
    const fs::path glb = folder / "motion.glb";
    if (!fs::is_regular_file(glb)) continue;
    ReportMotion m;
    m.glb_file = relativePath(glb, root);
    m.title = folder == root ? "The motion" : "The motion of " + relativePath(folder, root);
    gaitPlot(folder, m) || leverPlot(folder, m) || marchPlot(folder, m) ||
        simulationPlot(folder, m);
    motions.push_back(std::move(m));
  }
  if (motions.empty()) {
    for (const char* pose : {"posture.glb", "avatar.glb"}) {
      if (!fs::is_regular_file(root / pose)) continue;
      ReportMotion still;
      still.glb_file = pose;
      still.title = std::string("The ") + (pose[0] == 'p' ? "posture" : "avatar");
      motions.push_back(std::move(still));
      break;
    }
  }
  return motions;
}

}  // namespace dhsim::studies
