#include "studies/gait/gait_plots.h"

#include <cmath>
#include <stdexcept>

#include "engine/multibody/avatar_system.h"
#include "studies/common/stick_figure_plot.h"
#include "studies/common/time_series_plot.h"

namespace dhsim::studies {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<double> column(const engine::Trajectory& t, const std::string& name, double scale) {
  const int c = t.findColumn(name);
  if (c < 0) throw std::invalid_argument("no column " + name);
  std::vector<double> out;
  for (int i = 0; i < t.numRows(); ++i) out.push_back(scale * t.value(i, c));
  return out;
}

}  // namespace

void writeGaitPlots(ResultFolder& folder, const std::string& prefix, const GaitSetup& setup,
                    const engine::Trajectory& stride, const engine::Trajectory& reactions) {
  std::vector<double> cycle;
  for (double t : stride.time_s()) cycle.push_back(100.0 * t / stride.duration_s());
  const std::string x_label = "gait cycle (%)";
  std::vector<std::string> joints;
  for (const char* j : {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"}) {
    for (const char* side : {"_r", "_l"}) {
      const std::string name = std::string(j) + side;
      if (stride.findColumn("q/" + name) >= 0) joints.push_back(name);
    }
  }
  std::vector<std::vector<double>> angles, moments, powers;
  for (const std::string& j : joints) {
    angles.push_back(column(stride, "q/" + j, kRadToDeg));
    moments.push_back(column(stride, "tau/" + j, 1.0 / setup.body_mass_kg));
    const std::vector<double> tau = column(stride, "tau/" + j, 1.0),
                              u = column(stride, "u/" + j, 1.0);
    std::vector<double> p(tau.size());
    for (size_t i = 0; i < p.size(); ++i) p[i] = tau[i] * u[i] / setup.body_mass_kg;
    powers.push_back(p);
  }
  plotTimeSeries(folder.path(prefix + "joint_angles.png"), "Joint angles", x_label, "angle (deg)",
                 cycle, angles, joints);
  plotTimeSeries(folder.path(prefix + "joint_moments.png"), "Joint moments", x_label,
                 "moment (N m/kg body mass)", cycle, moments, joints);
  plotTimeSeries(folder.path(prefix + "joint_powers.png"), "Joint powers", x_label, "power (W/kg)",
                 cycle, powers, joints);
  const double bw = setup.body_mass_kg * engine::kStandardGravity_m_s2;
  std::vector<std::vector<double>> grf;
  std::vector<std::string> grf_names;
  for (const char* foot : {"foot_r", "foot_l"}) {
    for (const char* axis : {"x", "z"}) {
      grf.push_back(column(reactions, std::string(foot) + "/force_" + axis + "_N", 1.0 / bw));
      grf_names.push_back(std::string(foot) + (axis[0] == 'x' ? " fore-aft" : " vertical"));
    }
  }
  plotTimeSeries(folder.path(prefix + "ground_reactions.png"), "Ground reaction forces", x_label,
                 "force (body weights)", cycle, grf, grf_names);

  const engine::Trajectory postures = fullPostures(setup, stride);
  constexpr int kFigures = 11;
  std::vector<Eigen::VectorXd> figures;
  for (int k = 0; k < kFigures; ++k) {
    const double t = stride.time_s().front() + stride.duration_s() * k / (kFigures - 1);
    Eigen::VectorXd q(postures.numColumns());
    for (int c = 0; c < postures.numColumns(); ++c) q[c] = postures.valueAt(c, t);
    figures.push_back(q);
  }
  plotSagittalStickFigures(folder.path(prefix + "stick_figures.png"),
                           "One stride, every 10% of the gait cycle (right side red)",
                           setup.avatar->model(), figures);
}

}  // namespace dhsim::studies
