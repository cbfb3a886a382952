#include "studies/timeline/physiology_results.h"

#include <string>
#include <vector>

#include "studies/common/time_series_plot.h"

namespace dhsim::studies {

std::vector<std::string> physiologyTimelineColumns() {
  std::vector<std::string> columns = {"vo2_L_min",
                                      "vo2_demand_L_min",
                                      "hr_bpm",
                                      "core_temp_C",
                                      "skin_temp_C",
                                      "sweat_rate_L_h",
                                      "respiratory_water_rate_L_h",
                                      "water_deficit_L",
                                      "body_mass_loss_pct",
                                      "energy_kJ",
                                      "metabolic_rate_W",
                                      "demand_metabolic_rate_W",
                                      "psi"};
  for (physiology::JointGroup g : physiology::kAllJointGroups)
    columns.push_back(std::string("residual_capacity_") + physiology::toString(g));
  return columns;
}

engine::Trajectory physiologyTimeline(const std::vector<physiology::TimelineSample>& samples) {
  engine::Trajectory t(physiologyTimelineColumns());
  for (const physiology::TimelineSample& s : samples) {
    if (t.numRows() > 0 && s.t_s <= t.time_s().back()) continue;
    Eigen::VectorXd row(t.numColumns());
    row << s.vo2_L_min, s.vo2_demand_L_min, s.hr_bpm, s.core_temp_C, s.skin_temp_C,
        s.sweat_rate_L_h, s.respiratory_water_rate_L_h, s.water_deficit_L, s.body_mass_loss_pct,
        s.energy_kJ, s.metabolic_rate_W, s.demand_metabolic_rate_W, s.psi, 1.0 - s.fatigued[0],
        1.0 - s.fatigued[1], 1.0 - s.fatigued[2], 1.0 - s.fatigued[3], 1.0 - s.fatigued[4],
        1.0 - s.fatigued[5], 1.0 - s.fatigued[6];
    t.append(s.t_s, row);
  }
  return t;
}

std::vector<double> timelineColumn(const engine::Trajectory& t, const std::string& name) {
  const int c = t.findColumn(name);
  std::vector<double> values(static_cast<size_t>(t.numRows()));
  for (int r = 0; r < t.numRows(); ++r) values[static_cast<size_t>(r)] = t.value(r, c);
  return values;
}

void writePhysiologyPlots(const engine::Trajectory& t, ResultFolder& folder,
                          const std::string& prefix) {
  const double duration_s = t.duration_s();
  double scale = 1.0;
  std::string x_label = "time (s)";
  if (duration_s >= 7200.0) {
    scale = 1.0 / 3600.0;
    x_label = "time (h)";
  } else if (duration_s >= 600.0) {
    scale = 1.0 / 60.0;
    x_label = "time (min)";
  }
  std::vector<double> x = t.time_s();
  for (double& v : x) v *= scale;

  struct Plot {
    const char* file;
    const char* title;
    const char* y_label;
    std::vector<std::string> columns;
    std::vector<std::string> legend;
  };
  std::vector<std::string> residual_columns, residual_legend;
  for (physiology::JointGroup g : physiology::kAllJointGroups) {
    residual_columns.push_back(std::string("residual_capacity_") + physiology::toString(g));
    residual_legend.push_back(physiology::toString(g));
  }
  const std::vector<Plot> plots = {
      {"vo2.png",
       "Oxygen uptake",
       "VO2 (L/min)",
       {"vo2_L_min", "vo2_demand_L_min"},
       {"VO2", "demand"}},
      {"heart_rate.png", "Heart rate", "heart rate (bpm)", {"hr_bpm"}, {}},
      {"temperature.png",
       "Core and skin temperature",
       "temperature (C)",
       {"core_temp_C", "skin_temp_C"},
       {"core", "skin"}},
      {"sweat_rate.png", "Sweat rate", "sweat rate (L/h)", {"sweat_rate_L_h"}, {}},
      {"water_deficit.png", "Body water deficit", "water deficit (L)", {"water_deficit_L"}, {}},
      {"energy.png", "Energy expenditure", "energy (kJ)", {"energy_kJ"}, {}},
      {"psi.png", "Physiological Strain Index", "PSI (0-10)", {"psi"}, {}},
      {"residual_capacity.png", "Residual capacity per joint group",
       "residual capacity (fraction of max)", residual_columns, residual_legend},
  };
  for (const Plot& p : plots) {
    std::vector<std::vector<double>> ys;
    for (const std::string& c : p.columns) ys.push_back(timelineColumn(t, c));
    plotTimeSeries(folder.path(prefix + p.file), p.title, x_label, p.y_label, x, ys, p.legend);
  }
}

}  // namespace dhsim::studies
